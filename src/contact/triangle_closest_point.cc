#include "contact/triangle_closest_point.h"

#include <algorithm>
#include <array>

#include <Eigen/Geometry>

namespace wiresim {
namespace {

using Eigen::Vector3d;

// Closest point of segment a-b (possibly a == b) and which end, if any, it is.
TriangleClosestPoint closest_on_segment(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                                        TriangleFeature edge, TriangleFeature at_a,
                                        TriangleFeature at_b) {
  const Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  if (t <= 0.0) return {a, at_a};
  if (t >= 1.0) return {b, at_b};
  return {a + t * ab, edge};
}

TriangleClosestPoint closest_on_degenerate(const Vector3d& p, const Vector3d& v0,
                                           const Vector3d& v1, const Vector3d& v2) {
  using F = TriangleFeature;
  const std::array<TriangleClosestPoint, 3> candidates = {
      closest_on_segment(p, v0, v1, F::kEdge01, F::kVertex0, F::kVertex1),
      closest_on_segment(p, v1, v2, F::kEdge12, F::kVertex1, F::kVertex2),
      closest_on_segment(p, v2, v0, F::kEdge20, F::kVertex2, F::kVertex0)};
  const auto* best = &candidates[0];
  for (const auto& c : candidates) {
    if ((c.point - p).squaredNorm() < (best->point - p).squaredNorm()) best = &c;
  }
  return *best;
}

}  // namespace

TriangleClosestPoint closest_point_on_triangle(const Vector3d& p, const Vector3d& v0,
                                               const Vector3d& v1, const Vector3d& v2) {
  using F = TriangleFeature;
  const Vector3d ab = v1 - v0;
  const Vector3d ac = v2 - v0;
  // Ericson's divisions are by |ab|^2, |ac|^2, |bc|^2 and |ab x ac|^2 in exact arithmetic; only
  // a triangle of positive area makes them safe, and rounding can still cancel them for slivers,
  // so every division is guarded.
  if (!(ab.cross(ac).squaredNorm() > 0.0)) return closest_on_degenerate(p, v0, v1, v2);

  const Vector3d ap = p - v0;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {v0, F::kVertex0};

  const Vector3d bp = p - v1;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {v1, F::kVertex1};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    if (!(d1 - d3 > 0.0)) return closest_on_degenerate(p, v0, v1, v2);
    return {v0 + (d1 / (d1 - d3)) * ab, F::kEdge01};
  }

  const Vector3d cp = p - v2;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {v2, F::kVertex2};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    if (!(d2 - d6 > 0.0)) return closest_on_degenerate(p, v0, v1, v2);
    return {v0 + (d2 / (d2 - d6)) * ac, F::kEdge20};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    if (!(den > 0.0)) return closest_on_degenerate(p, v0, v1, v2);
    return {v1 + ((d4 - d3) / den) * (v2 - v1), F::kEdge12};
  }

  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return closest_on_degenerate(p, v0, v1, v2);
  return {v0 + (vb / sum) * ab + (vc / sum) * ac, F::kFace};
}

}  // namespace wiresim
