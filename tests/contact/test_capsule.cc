#include <stdexcept>

#include <gtest/gtest.h>

#include "contact/capsule.h"
#include "projection_checks.h"

namespace wiresim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Axis along z from 0 to 2, radius 0.5.
Capsule link() {
  return Capsule(Vector3d::Zero(), Vector3d(0.0, 0.0, 2.0), 0.5);
}

TEST(Capsule, LateralRegionIsACylinder) {
  const SurfaceProjection s = link().project(Vector3d(0.0, 2.0, 1.5));
  EXPECT_NEAR(s.signed_distance, 1.5, 1e-15);
  EXPECT_TRUE(s.point_W.isApprox(Vector3d(0.0, 0.5, 1.5)));
  EXPECT_TRUE(s.normal_W.isApprox(Vector3d::UnitY()));
  // Only the hoop direction x curves, 1/rho with rho = 2.
  Matrix3d expected = Matrix3d::Zero();
  expected(0, 0) = 0.5;
  EXPECT_TRUE(s.dnormal_dp_W.isApprox(expected));
}

TEST(Capsule, EndRegionIsASphere) {
  // Beyond P1 = (0,0,2) by (0, 0.3, 0.4): distance 0.5 from the end centre, 0 from the surface.
  const SurfaceProjection s = link().project(Vector3d(0.0, 0.6, 2.8));
  EXPECT_NEAR(s.signed_distance, 0.5, 1e-15);
  EXPECT_TRUE(s.normal_W.isApprox(Vector3d(0.0, 0.6, 0.8)));
  EXPECT_TRUE(s.point_W.isApprox(Vector3d(0.0, 0.3, 2.4)));
}

TEST(Capsule, InsideAndOnTheAxis) {
  const SurfaceProjection inside = link().project(Vector3d(-0.2, 0.0, 1.0));
  EXPECT_NEAR(inside.signed_distance, -0.3, 1e-15);
  EXPECT_TRUE(inside.normal_W.isApprox(-Vector3d::UnitX()));
  const Vector3d on_axis(0.0, 0.0, 0.7);
  const SurfaceProjection s = link().project(on_axis);
  testing::expect_invariants(s, on_axis);
  EXPECT_NEAR(s.signed_distance, -0.5, 1e-15);
  EXPECT_NEAR(s.normal_W.z(), 0.0, 1e-15);  // a perpendicular of the axis
  EXPECT_TRUE(s.dnormal_dp_W.isZero());
}

TEST(Capsule, CoincidentEndsAreASphere) {
  const Capsule ball(Vector3d(1.0, 1.0, 1.0), Vector3d(1.0, 1.0, 1.0), 0.25);
  const SurfaceProjection s = ball.project(Vector3d(1.0, 2.0, 1.0));
  EXPECT_NEAR(s.signed_distance, 0.75, 1e-15);
  EXPECT_TRUE(s.normal_W.isApprox(Vector3d::UnitY()));
  testing::expect_invariants(ball.project(Vector3d(1.0, 1.0, 1.0)), Vector3d(1.0, 1.0, 1.0));
}

TEST(Capsule, DerivativesUnderPose) {
  Capsule c(Vector3d(0.1, -0.2, 0.0), Vector3d(0.4, 0.3, 0.6), 0.15);
  const Eigen::Isometry3d X_WB = testing::skew_pose();
  c.set_pose(X_WB);
  for (const Vector3d& p_B : {Vector3d(0.5, 0.1, 0.2),     // lateral, outside
                              Vector3d(0.25, 0.05, 0.35),  // lateral, inside
                              Vector3d(-0.1, -0.4, -0.2),  // P0 end
                              Vector3d(0.6, 0.5, 0.8)}) {  // P1 end
    testing::expect_consistent_derivatives(c, X_WB * p_B);
  }
}

TEST(Capsule, BoundsKindAndBadInput) {
  const Aabb b = link().bounds_W();
  EXPECT_TRUE(b.lo.isApprox(Vector3d(-0.5, -0.5, -0.5)));
  EXPECT_TRUE(b.hi.isApprox(Vector3d(0.5, 0.5, 2.5)));
  EXPECT_EQ(link().kind(), "capsule");
  EXPECT_EQ(link().feature_size(), 0.5);
  EXPECT_THROW(Capsule(Vector3d::Zero(), Vector3d::UnitX(), -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim
