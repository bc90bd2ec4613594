#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "contact/body_frame.h"
#include "contact/cylinder.h"
#include "projection_checks.h"

namespace wiresim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Axis along z from 0 to 2, radius 0.5.
Cylinder post() {
  return Cylinder(Vector3d::Zero(), Vector3d(0.0, 0.0, 2.0), 0.5);
}

TEST(Cylinder, LateralSurface) {
  const SurfaceProjection s = post().project(Vector3d(0.0, 2.0, 1.5));
  EXPECT_NEAR(s.signed_distance, 1.5, 1e-15);
  EXPECT_TRUE(s.point_W.isApprox(Vector3d(0.0, 0.5, 1.5)));
  EXPECT_TRUE(s.normal_W.isApprox(Vector3d::UnitY()));
  Matrix3d expected = Matrix3d::Zero();
  expected(0, 0) = 0.5;  // hoop curvature 1/rho, rho = 2; none along the axis
  EXPECT_TRUE(s.dnormal_dp_W.isApprox(expected));
}

TEST(Cylinder, CapDisc) {
  const SurfaceProjection top = post().project(Vector3d(0.2, 0.1, 2.5));
  EXPECT_NEAR(top.signed_distance, 0.5, 1e-15);
  EXPECT_TRUE(top.point_W.isApprox(Vector3d(0.2, 0.1, 2.0)));
  EXPECT_TRUE(top.normal_W.isApprox(Vector3d::UnitZ()));
  EXPECT_TRUE(top.dnormal_dp_W.isZero());
  const SurfaceProjection bottom = post().project(Vector3d(0.0, 0.0, -0.75));  // on the axis
  EXPECT_NEAR(bottom.signed_distance, 0.75, 1e-15);
  EXPECT_TRUE(bottom.normal_W.isApprox(-Vector3d::UnitZ()));
}

TEST(Cylinder, RimEdgeHasTorusCurvature) {
  // Below the bottom rim: rho = 1.5, closest circle point (0, 0.5, 0), d = (0, 1, -1).
  const SurfaceProjection s = post().project(Vector3d(0.0, 1.5, -1.0));
  const double r = std::sqrt(2.0);
  EXPECT_NEAR(s.signed_distance, r, 1e-15);
  EXPECT_TRUE(s.point_W.isApprox(Vector3d(0.0, 0.5, 0.0)));
  EXPECT_TRUE(s.normal_W.isApprox(Vector3d(0.0, 1.0, -1.0) / r));
  // In the (y, z) plane the rim is a point: curvature 1/r across it. Along the hoop x the
  // curvature is reduced by (rho - R)/rho = 2/3, not the point's 1/r.
  const Vector3d across = Vector3d(0.0, 1.0, 1.0) / r;
  const Matrix3d expected = across * across.transpose() / r +
                            Vector3d::UnitX() * Vector3d::UnitX().transpose() * (2.0 / 3.0) / r;
  EXPECT_TRUE(s.dnormal_dp_W.isApprox(expected, 1e-14));
}

TEST(Cylinder, InsidePushesOutThroughTheNearestSurface) {
  const SurfaceProjection near_cap = post().project(Vector3d(0.1, 0.0, 1.9));
  EXPECT_NEAR(near_cap.signed_distance, -0.1, 1e-15);
  EXPECT_TRUE(near_cap.normal_W.isApprox(Vector3d::UnitZ()));
  EXPECT_TRUE(near_cap.point_W.isApprox(Vector3d(0.1, 0.0, 2.0)));
  const SurfaceProjection near_side = post().project(Vector3d(0.4, 0.0, 1.0));
  EXPECT_NEAR(near_side.signed_distance, -0.1, 1e-15);
  EXPECT_TRUE(near_side.normal_W.isApprox(Vector3d::UnitX()));
  EXPECT_TRUE(near_side.point_W.isApprox(Vector3d(0.5, 0.0, 1.0)));
}

TEST(Cylinder, OnTheAxisGivesFiniteAnswer) {
  const Vector3d p(0.0, 0.0, 1.0);
  const SurfaceProjection s = post().project(p);
  testing::expect_invariants(s, p);
  EXPECT_NEAR(s.signed_distance, -0.5, 1e-15);
  EXPECT_NEAR(s.normal_W.z(), 0.0, 1e-15);
  EXPECT_TRUE(s.dnormal_dp_W.isZero());
}

TEST(Cylinder, DerivativesUnderPoseInEveryRegion) {
  Cylinder c(Vector3d(0.1, -0.2, 0.0), Vector3d(0.4, 0.3, 0.6), 0.2);
  const Eigen::Isometry3d X_WB = testing::skew_pose();
  c.set_pose(X_WB);
  const Vector3d a = (Vector3d(0.3, 0.5, 0.6)).normalized();
  const Vector3d u = internal::any_perpendicular(a);
  const Vector3d p0(0.1, -0.2, 0.0);
  const double length = Vector3d(0.3, 0.5, 0.6).norm();
  for (const Vector3d& p_B : {
           Vector3d(p0 + 0.4 * length * a + 0.5 * u),             // lateral, outside
           Vector3d(p0 + 0.5 * length * a + 0.15 * u),            // lateral, inside
           Vector3d(p0 + 0.95 * length * a + 0.05 * u),           // top cap, inside
           Vector3d(p0 - 0.3 * a + 0.1 * u),                      // bottom cap, outside
           Vector3d(p0 - 0.3 * a + 0.4 * u),                      // bottom rim
           Vector3d(p0 + (length + 0.2) * a + 0.5 * a.cross(u)),  // top rim
       }) {
    testing::expect_consistent_derivatives(c, X_WB * p_B);
  }
}

TEST(Cylinder, BoundsAreTightUnderRotation) {
  Cylinder c(Vector3d(0.1, -0.2, 0.0), Vector3d(0.4, 0.3, 0.6), 0.2);
  c.set_pose(testing::skew_pose());
  const Aabb b = c.bounds_W();
  const Vector3d a = (Vector3d(0.3, 0.5, 0.6)).normalized();
  const Vector3d e1 = internal::any_perpendicular(a);
  const Vector3d e2 = a.cross(e1);
  Aabb sampled;
  for (int k = 0; k < 3600; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 3600.0;
    const Vector3d radial = 0.2 * (std::cos(angle) * e1 + std::sin(angle) * e2);
    sampled.extend(testing::skew_pose() * (Vector3d(0.1, -0.2, 0.0) + radial));
    sampled.extend(testing::skew_pose() * (Vector3d(0.4, 0.3, 0.6) + radial));
  }
  EXPECT_TRUE((b.lo.array() <= sampled.lo.array() + 1e-15).all());
  EXPECT_TRUE((b.hi.array() >= sampled.hi.array() - 1e-15).all());
  EXPECT_LT((b.lo - sampled.lo).norm() + (b.hi - sampled.hi).norm(), 1e-6);
}

TEST(Cylinder, KindFeatureSizeAndBadInput) {
  EXPECT_EQ(post().kind(), "cylinder");
  EXPECT_EQ(post().feature_size(), 0.5);
  EXPECT_EQ(Cylinder(Vector3d::Zero(), Vector3d(0.0, 0.0, 0.2), 0.5).feature_size(), 0.1);
  EXPECT_THROW(Cylinder(Vector3d::UnitX(), Vector3d::UnitX(), 0.5), std::invalid_argument);
  EXPECT_THROW(Cylinder(Vector3d::Zero(), Vector3d::UnitX(), -0.5), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim
