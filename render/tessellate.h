// Triangle meshes for everything the renderer draws, as flat float arrays that OpenGL vertex
// arrays take without conversion. Bodies are tessellated in their own frame (cached by the
// renderer, only the pose changes per frame); the cable tube is built in the world frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "render/scene.h"

namespace wiresim::render {

struct TriMesh {
  std::vector<float> positions;        // x, y, z per vertex
  std::vector<float> normals;          // unit outward normal per vertex
  std::vector<std::uint8_t> colours;   // r, g, b, a per vertex, or empty: one colour for all
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside

  [[nodiscard]] std::size_t vertex_count() const { return positions.size() / 3; }
  [[nodiscard]] std::size_t triangle_count() const { return indices.size() / 3; }
  // Appends a vertex and returns its index.
  std::uint32_t add_vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n);
};

// Closed primitives about the origin, axes as documented for RenderBody. slices counts the
// segments around the axis (>= 3), stacks the segments from pole to pole (>= 2).
[[nodiscard]] TriMesh tessellate_sphere(double radius, int slices, int stacks);
[[nodiscard]] TriMesh tessellate_cylinder(double radius, double length, int slices);
[[nodiscard]] TriMesh tessellate_capsule(double radius, double length, int slices, int stacks);
[[nodiscard]] TriMesh tessellate_box(const Eigen::Vector3d& half_extents);
// A square in z = 0 with both faces emitted, so it needs no two-sided lighting.
[[nodiscard]] TriMesh tessellate_plane(double half_size);
// Flat-shaded copy of a triangle soup (one normal per face). Throws std::invalid_argument for an
// index out of range; degenerate triangles are dropped.
[[nodiscard]] TriMesh tessellate_mesh(const RenderMesh& mesh);
// Any body kind, in its body frame, with slices segments around curved surfaces.
[[nodiscard]] TriMesh tessellate_body(const RenderBody& body, int slices);

// The cable as a tube of `sides` segments around its centreline, framed by parallel transport
// (no twist artefacts where the curve bends), capped at both ends, coloured per centreline point
// by field_colour over [field_lo, field_hi] (with field_limit: its over-limit colour above it) or
// in solid_colour without a field. A cable with
// fewer than two points gives an empty mesh; field, when given, must have one value per point
// and tangents_W, when given, one per point (throws std::invalid_argument otherwise).
[[nodiscard]] TriMesh tessellate_tube(const RenderCable& cable, double field_lo, double field_hi,
                                      int sides,
                                      double field_limit = std::numeric_limits<double>::infinity());

}  // namespace wiresim::render
