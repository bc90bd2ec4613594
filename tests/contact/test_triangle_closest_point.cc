#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "contact/triangle_closest_point.h"

namespace wiresim {
namespace {

using Eigen::Vector3d;
using F = TriangleFeature;

const Vector3d kV0(0.0, 0.0, 0.0);
const Vector3d kV1(1.0, 0.0, 0.0);
const Vector3d kV2(0.0, 1.0, 0.0);

void expect_closest(const Vector3d& p, const Vector3d& expected, F feature) {
  const TriangleClosestPoint c = closest_point_on_triangle(p, kV0, kV1, kV2);
  EXPECT_TRUE(c.point.isApprox(expected, 1e-15) || (c.point - expected).norm() < 1e-15)
      << "p = " << p.transpose() << " got " << c.point.transpose();
  EXPECT_EQ(c.feature, feature) << "p = " << p.transpose();
}

TEST(TriangleClosestPoint, EveryVoronoiRegion) {
  expect_closest(Vector3d(0.25, 0.25, 1.0), Vector3d(0.25, 0.25, 0.0), F::kFace);
  expect_closest(Vector3d(0.5, -1.0, 0.5), Vector3d(0.5, 0.0, 0.0), F::kEdge01);
  expect_closest(Vector3d(1.0, 1.0, -0.3), Vector3d(0.5, 0.5, 0.0), F::kEdge12);
  expect_closest(Vector3d(-1.0, 0.5, 0.0), Vector3d(0.0, 0.5, 0.0), F::kEdge20);
  expect_closest(Vector3d(-1.0, -1.0, 0.2), kV0, F::kVertex0);
  expect_closest(Vector3d(2.0, -0.5, 0.0), kV1, F::kVertex1);
  expect_closest(Vector3d(-0.5, 2.0, 1.0), kV2, F::kVertex2);
}

TEST(TriangleClosestPoint, NoPointOfTheTriangleIsCloser) {
  // Against a dense barycentric sampling: the answer is never farther than the best sample and
  // at most the sampling spacing nearer.
  const Vector3d a(0.1, -0.3, 0.2), b(1.2, 0.4, -0.1), c(-0.2, 0.9, 0.5);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  constexpr int kSteps = 200;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector3d p(u(rng), u(rng), u(rng));
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kSteps; ++i) {
      for (int j = 0; i + j <= kSteps; ++j) {
        const Vector3d q = a + (b - a) * i / kSteps + (c - a) * j / kSteps;
        best = std::min(best, (p - q).norm());
      }
    }
    const double d = (p - closest_point_on_triangle(p, a, b, c).point).norm();
    EXPECT_LE(d, best + 1e-12);
    EXPECT_GE(d, best - 0.02);
  }
}

TEST(TriangleClosestPoint, ZeroAreaTrianglesGiveFiniteAnswers) {
  // Collinear: the closest point of the segment hull.
  const TriangleClosestPoint line = closest_point_on_triangle(
      Vector3d(1.5, 1.0, 0.0), Vector3d::Zero(), Vector3d(1.0, 0.0, 0.0), Vector3d(2.0, 0.0, 0.0));
  EXPECT_TRUE(line.point.isApprox(Vector3d(1.5, 0.0, 0.0)));
  EXPECT_EQ(line.feature, F::kEdge12);
  // All three corners coincide.
  const Vector3d v(1.0, 1.0, 1.0);
  const TriangleClosestPoint dot = closest_point_on_triangle(Vector3d(3.0, 0.0, 1.0), v, v, v);
  EXPECT_TRUE(dot.point.isApprox(v));
  EXPECT_TRUE(is_vertex(dot.feature));
  // Two coincide (the case that makes Ericson's unguarded code divide 0 by 0).
  const TriangleClosestPoint two = closest_point_on_triangle(
      Vector3d(0.0, 0.5, 0.0), Vector3d::Zero(), Vector3d::Zero(), Vector3d(0.0, 0.0, 1.0));
  EXPECT_TRUE(two.point.allFinite());
  EXPECT_NEAR(two.point.norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace wiresim
