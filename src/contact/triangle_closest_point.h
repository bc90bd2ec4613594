// Closest point of a triangle to a point, with the feature (face, edge, vertex) it lies on: the
// feature decides which pseudo-normal gives the sign and which curvature the distance has.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace wiresim {

// Edge k joins vertex k and vertex (k + 1) % 3.
enum class TriangleFeature : std::uint8_t {
  kFace,
  kEdge01,
  kEdge12,
  kEdge20,
  kVertex0,
  kVertex1,
  kVertex2,
};

struct TriangleClosestPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  TriangleFeature feature = TriangleFeature::kFace;
};

[[nodiscard]] inline bool is_edge(TriangleFeature f) {
  return f == TriangleFeature::kEdge01 || f == TriangleFeature::kEdge12 ||
         f == TriangleFeature::kEdge20;
}
[[nodiscard]] inline bool is_vertex(TriangleFeature f) {
  return f == TriangleFeature::kVertex0 || f == TriangleFeature::kVertex1 ||
         f == TriangleFeature::kVertex2;
}
// The index k of edge k or vertex k; 0 for the face.
[[nodiscard]] inline int feature_index(TriangleFeature f) {
  switch (f) {
    case TriangleFeature::kEdge12:
    case TriangleFeature::kVertex1:
      return 1;
    case TriangleFeature::kEdge20:
    case TriangleFeature::kVertex2:
      return 2;
    default:
      return 0;
  }
}

// The point of triangle (v0, v1, v2) closest to p and its Voronoi region (Ericson, Real-Time
// Collision Detection, 5.1.5). Points on a region boundary get the lower-dimensional feature.
// Zero-area triangles (coincident or collinear vertices) give the closest point of their edges,
// never NaN.
[[nodiscard]] TriangleClosestPoint closest_point_on_triangle(const Eigen::Vector3d& p,
                                                             const Eigen::Vector3d& v0,
                                                             const Eigen::Vector3d& v1,
                                                             const Eigen::Vector3d& v2);

}  // namespace wiresim
