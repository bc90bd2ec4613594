#include <stdexcept>

#include <gtest/gtest.h>

#include "contact/sphere.h"
#include "projection_checks.h"

namespace wiresim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

TEST(Sphere, OutsidePointProjectsRadially) {
  const Sphere ball(Vector3d(1.0, 2.0, 3.0), 0.5);
  // p - c = (0, 0.6, 0.8) * 2: distance 2 from the centre, 1.5 from the surface.
  const Vector3d p(1.0, 3.2, 4.6);
  const SurfaceProjection s = ball.project(p);
  EXPECT_NEAR(s.signed_distance, 1.5, 1e-14);
  EXPECT_TRUE(s.normal_W.isApprox(Vector3d(0.0, 0.6, 0.8), 1e-14));
  EXPECT_TRUE(s.point_W.isApprox(Vector3d(1.0, 2.3, 3.4), 1e-14));
  const Vector3d n(0.0, 0.6, 0.8);
  EXPECT_TRUE(s.dnormal_dp_W.isApprox((Matrix3d::Identity() - n * n.transpose()) / 2.0, 1e-14));
}

TEST(Sphere, DeepInsideStillPushesOut) {
  const Sphere ball(Vector3d::Zero(), 1.0);
  const SurfaceProjection s = ball.project(Vector3d(0.0, -0.1, 0.0));
  EXPECT_NEAR(s.signed_distance, -0.9, 1e-15);
  EXPECT_TRUE(s.normal_W.isApprox(-Vector3d::UnitY()));
  EXPECT_TRUE(s.point_W.isApprox(-Vector3d::UnitY()));
  testing::expect_invariants(s, Vector3d(0.0, -0.1, 0.0));
}

TEST(Sphere, CentreGivesFiniteAnswer) {
  Sphere ball(Vector3d(0.1, 0.2, 0.3), 0.4);
  ball.set_pose(testing::skew_pose());
  const Vector3d c_W = testing::skew_pose() * Vector3d(0.1, 0.2, 0.3);
  const SurfaceProjection s = ball.project(c_W);
  testing::expect_invariants(s, c_W);
  EXPECT_NEAR(s.signed_distance, -0.4, 1e-14);
  EXPECT_TRUE(s.dnormal_dp_W.isZero());
}

TEST(Sphere, DerivativesUnderPose) {
  Sphere ball(Vector3d(0.1, 0.2, 0.3), 0.4);
  ball.set_pose(testing::skew_pose());
  for (const Vector3d& p :
       {Vector3d(1.0, 0.5, -0.3), Vector3d(0.5, 0.1, 0.9), Vector3d(0.3, 0.0, 0.7)}) {
    testing::expect_consistent_derivatives(ball, p);
  }
}

TEST(Sphere, BoundsKindAndBadInput) {
  Sphere ball(Vector3d(1.0, 0.0, 0.0), 0.5);
  ball.set_pose(testing::skew_pose());
  const Vector3d c_W = testing::skew_pose() * Vector3d(1.0, 0.0, 0.0);
  EXPECT_TRUE(ball.bounds_W().lo.isApprox((c_W.array() - 0.5).matrix()));
  EXPECT_TRUE(ball.bounds_W().hi.isApprox((c_W.array() + 0.5).matrix()));
  EXPECT_EQ(ball.kind(), "sphere");
  EXPECT_EQ(ball.feature_size(), 0.5);
  EXPECT_THROW(Sphere(Vector3d::Zero(), -1.0), std::invalid_argument);
  EXPECT_THROW(Sphere(Vector3d::Zero(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim
