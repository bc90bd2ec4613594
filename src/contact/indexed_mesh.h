// A triangle mesh as shared vertices plus index triples: what the STL reader and the shape
// generators produce and what TriangleMesh consumes.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace wiresim {

// Triangles are counter-clockwise seen from outside the solid (right-hand normal points out).
struct IndexedMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

// Builds an indexed mesh from a triangle soup (corners[3k..3k+2] is triangle k), merging corners
// closer than tolerance so that neighbouring triangles share edges and vertices. tolerance == 0
// merges bit-identical coordinates only (what exporters write for a shared vertex). Vertices keep
// the order of first appearance; triangles that collapse (two corners merged) are dropped.
// Throws std::invalid_argument if corners.size() is not a multiple of 3, tolerance < 0, or
// tolerance is so small against the coordinates that the hashing grid would overflow.
[[nodiscard]] IndexedMesh weld_vertices(const std::vector<Eigen::Vector3d>& corners,
                                        double tolerance = 0.0);

}  // namespace wiresim
