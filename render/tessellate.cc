#include "render/tessellate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "render/colormap.h"

namespace wiresim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint8_t to_byte(float c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

void add_triangle(TriMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

// Rings of (slices + 1) vertices (the seam is duplicated so a ring is a simple strip), ring i
// above ring i + 1 along -z; joins consecutive rings with outward-facing quads.
void stitch_rings(TriMesh& m, std::uint32_t first, int rings, int slices) {
  const auto stride = static_cast<std::uint32_t>(slices + 1);
  for (int i = 0; i + 1 < rings; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a =
          first + static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(j);
      const std::uint32_t b = a + stride;
      add_triangle(m, a, b, a + 1);
      add_triangle(m, a + 1, b, b + 1);
    }
  }
}

// One latitude ring of a sphere of `radius` at polar angle theta, shifted by z_offset.
void add_ring(TriMesh& m, double radius, double theta, double z_offset, int slices) {
  const double st = std::sin(theta);
  const double ct = std::cos(theta);
  for (int j = 0; j <= slices; ++j) {
    const double phi = 2.0 * kPi * j / slices;
    const Eigen::Vector3d n(st * std::cos(phi), st * std::sin(phi), ct);
    m.add_vertex(radius * n + Eigen::Vector3d(0.0, 0.0, z_offset), n);
  }
}

void add_disc(TriMesh& m, double radius, double z, bool facing_up, int slices) {
  const Eigen::Vector3d n(0.0, 0.0, facing_up ? 1.0 : -1.0);
  const std::uint32_t centre = m.add_vertex(Eigen::Vector3d(0.0, 0.0, z), n);
  for (int j = 0; j < slices; ++j) {
    const double phi = 2.0 * kPi * j / slices;
    m.add_vertex(Eigen::Vector3d(radius * std::cos(phi), radius * std::sin(phi), z), n);
  }
  for (int j = 0; j < slices; ++j) {
    const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(j);
    const std::uint32_t b = centre + 1 + static_cast<std::uint32_t>((j + 1) % slices);
    if (facing_up) {
      add_triangle(m, centre, a, b);
    } else {
      add_triangle(m, centre, b, a);
    }
  }
}

void check_counts(int slices, int stacks) {
  if (slices < 3 || stacks < 2) {
    throw std::invalid_argument("tessellate: need slices >= 3 and stacks >= 2");
  }
}

Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& t) {
  const Eigen::Vector3d axis =
      std::abs(t.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return t.cross(axis).normalized();
}

}  // namespace

std::uint32_t TriMesh::add_vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  const auto index = static_cast<std::uint32_t>(vertex_count());
  for (int k = 0; k < 3; ++k) {
    positions.push_back(static_cast<float>(p[k]));
    normals.push_back(static_cast<float>(n[k]));
  }
  return index;
}

TriMesh tessellate_sphere(double radius, int slices, int stacks) {
  check_counts(slices, stacks);
  TriMesh m;
  for (int i = 0; i <= stacks; ++i) add_ring(m, radius, kPi * i / stacks, 0.0, slices);
  stitch_rings(m, 0, stacks + 1, slices);
  return m;
}

TriMesh tessellate_capsule(double radius, double length, int slices, int stacks) {
  check_counts(slices, stacks);
  // Two hemispheres whose equators are joined by one band: the cylindrical part.
  const int half = std::max(1, stacks / 2);
  TriMesh m;
  for (int i = 0; i <= half; ++i) add_ring(m, radius, 0.5 * kPi * i / half, 0.5 * length, slices);
  for (int i = 0; i <= half; ++i) {
    add_ring(m, radius, 0.5 * kPi * (1.0 + static_cast<double>(i) / half), -0.5 * length, slices);
  }
  stitch_rings(m, 0, 2 * (half + 1), slices);
  return m;
}

TriMesh tessellate_cylinder(double radius, double length, int slices) {
  check_counts(slices, 2);
  TriMesh m;
  add_ring(m, radius, 0.5 * kPi, 0.5 * length, slices);
  add_ring(m, radius, 0.5 * kPi, -0.5 * length, slices);
  stitch_rings(m, 0, 2, slices);
  add_disc(m, radius, 0.5 * length, true, slices);
  add_disc(m, radius, -0.5 * length, false, slices);
  return m;
}

TriMesh tessellate_box(const Eigen::Vector3d& half_extents) {
  TriMesh m;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      // u x v = n makes the corner order below counter-clockwise seen from outside.
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      u[(axis + 1) % 3] = 1.0;
      const Eigen::Vector3d v = n.cross(u);
      const Eigen::Vector3d c = n.cwiseProduct(half_extents);
      const Eigen::Vector3d du = u.cwiseProduct(half_extents);
      const Eigen::Vector3d dv = v.cwiseProduct(half_extents);
      const std::uint32_t first = m.add_vertex(c - du - dv, n);
      m.add_vertex(c + du - dv, n);
      m.add_vertex(c + du + dv, n);
      m.add_vertex(c - du + dv, n);
      add_triangle(m, first, first + 1, first + 2);
      add_triangle(m, first, first + 2, first + 3);
    }
  }
  return m;
}

TriMesh tessellate_plane(double half_size) {
  TriMesh m;
  const double h = half_size;
  for (const double sign : {1.0, -1.0}) {
    const Eigen::Vector3d n(0.0, 0.0, sign);
    const std::uint32_t first = m.add_vertex({-h, -h, 0.0}, n);
    m.add_vertex({h, -h, 0.0}, n);
    m.add_vertex({h, h, 0.0}, n);
    m.add_vertex({-h, h, 0.0}, n);
    if (sign > 0) {
      add_triangle(m, first, first + 1, first + 2);
      add_triangle(m, first, first + 2, first + 3);
    } else {
      add_triangle(m, first, first + 2, first + 1);
      add_triangle(m, first, first + 3, first + 2);
    }
  }
  return m;
}

TriMesh tessellate_mesh(const RenderMesh& mesh) {
  TriMesh m;
  const auto count = static_cast<int>(mesh.vertices_B.size());
  for (const auto& tri : mesh.triangles) {
    for (const int k : tri) {
      if (k < 0 || k >= count) throw std::invalid_argument("tessellate: mesh index out of range");
    }
    const Eigen::Vector3d& a = mesh.vertices_B[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3d& b = mesh.vertices_B[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3d& c = mesh.vertices_B[static_cast<std::size_t>(tri[2])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(n.norm() > 0.0)) continue;
    const Eigen::Vector3d unit = n.normalized();
    const std::uint32_t first = m.add_vertex(a, unit);
    m.add_vertex(b, unit);
    m.add_vertex(c, unit);
    add_triangle(m, first, first + 1, first + 2);
  }
  return m;
}

TriMesh tessellate_body(const RenderBody& body, int slices) {
  const int stacks = std::max(2, slices / 2);
  switch (body.kind) {
    case BodyKind::kSphere:
      return tessellate_sphere(body.radius_m, slices, stacks);
    case BodyKind::kCylinder:
      return tessellate_cylinder(body.radius_m, body.length_m, slices);
    case BodyKind::kCapsule:
      return tessellate_capsule(body.radius_m, body.length_m, slices, stacks);
    case BodyKind::kBox:
      return tessellate_box(body.half_extents_m);
    case BodyKind::kPlane:
      return tessellate_plane(body.plane_half_size_m);
    case BodyKind::kMesh:
      return body.mesh ? tessellate_mesh(*body.mesh) : TriMesh{};
  }
  return {};
}

TriMesh tessellate_tube(const RenderCable& cable, double field_lo, double field_hi, int sides,
                        double field_limit) {
  const std::vector<Eigen::Vector3d>& p = cable.centreline_W;
  const std::size_t n = p.size();
  if (sides < 3) throw std::invalid_argument("tessellate: a tube needs at least 3 sides");
  if (!cable.field.empty() && cable.field.size() != n) {
    throw std::invalid_argument("tessellate: cable field needs one value per centreline point");
  }
  if (!cable.tangents_W.empty() && cable.tangents_W.size() != n) {
    throw std::invalid_argument("tessellate: cable tangents need one per centreline point");
  }
  TriMesh m;
  if (n < 2) return m;

  std::vector<Eigen::Vector3d> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d ti = cable.tangents_W.empty() ? Eigen::Vector3d::Zero() : cable.tangents_W[i];
    if (!(ti.norm() > 1e-12)) ti = p[std::min(i + 1, n - 1)] - p[i > 0 ? i - 1 : 0];
    t[i] = ti.norm() > 1e-12 ? ti.normalized() : (i > 0 ? t[i - 1] : Eigen::Vector3d::UnitX());
  }
  std::vector<std::array<std::uint8_t, 4>> ring_colour(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Colour c = cable.field.empty()
                         ? cable.solid_colour
                         : field_colour(cable.field[i], field_lo, field_hi, field_limit);
    ring_colour[i] = {to_byte(c.r), to_byte(c.g), to_byte(c.b), 255};
  }
  auto add_coloured = [&](const Eigen::Vector3d& pos, const Eigen::Vector3d& normal,
                          std::size_t ring) {
    m.colours.insert(m.colours.end(), ring_colour[ring].begin(), ring_colour[ring].end());
    return m.add_vertex(pos, normal);
  };

  // Parallel transport: project the previous normal onto the new normal plane. Dense sampling
  // keeps consecutive tangents close, so this equals the minimal rotation to first order.
  Eigen::Vector3d normal = any_perpendicular(t[0]);
  const auto s = static_cast<std::uint32_t>(sides);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d projected = normal - normal.dot(t[i]) * t[i];
    normal = projected.norm() > 1e-6 ? projected.normalized() : any_perpendicular(t[i]);
    const Eigen::Vector3d binormal = t[i].cross(normal);
    for (int j = 0; j < sides; ++j) {
      const double phi = 2.0 * kPi * j / sides;
      const Eigen::Vector3d dir = std::cos(phi) * normal + std::sin(phi) * binormal;
      add_coloured(p[i] + cable.radius_m * dir, dir, i);
    }
  }
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
    for (std::uint32_t j = 0; j < s; ++j) {
      const std::uint32_t a = i * s + j;
      const std::uint32_t b = i * s + (j + 1) % s;
      add_triangle(m, a, b, a + s);
      add_triangle(m, b, b + s, a + s);
    }
  }
  // End caps reuse the ring positions with the axial normal, so shading stays flat on the face.
  for (const bool at_end : {false, true}) {
    const std::size_t ring = at_end ? n - 1 : 0;
    const Eigen::Vector3d axial = at_end ? t[ring] : Eigen::Vector3d(-t[ring]);
    const std::uint32_t centre = add_coloured(p[ring], axial, ring);
    for (std::uint32_t j = 0; j < s; ++j) {
      const std::size_t v = ring * s + j;
      const Eigen::Vector3d pos(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
      add_coloured(pos, axial, ring);
    }
    for (std::uint32_t j = 0; j < s; ++j) {
      const std::uint32_t a = centre + 1 + j;
      const std::uint32_t b = centre + 1 + (j + 1) % s;
      if (at_end) {
        add_triangle(m, centre, a, b);
      } else {
        add_triangle(m, centre, b, a);
      }
    }
  }
  return m;
}

}  // namespace wiresim::render
