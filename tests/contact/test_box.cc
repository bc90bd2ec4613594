#include <stdexcept>

#include <gtest/gtest.h>

#include "contact/box.h"
#include "projection_checks.h"

namespace wiresim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

const Box& cabinet() {
  static const Box box(Vector3d(1.0, 2.0, 3.0));
  return box;
}

TEST(Box, FaceRegion) {
  const SurfaceProjection s = cabinet().project(Vector3d(1.5, 0.5, 0.5));
  EXPECT_NEAR(s.signed_distance, 0.5, 1e-15);
  EXPECT_TRUE(s.point_W.isApprox(Vector3d(1.0, 0.5, 0.5)));
  EXPECT_TRUE(s.normal_W.isApprox(Vector3d::UnitX()));
  EXPECT_TRUE(s.dnormal_dp_W.isZero());
}

TEST(Box, EdgeRegion) {
  const SurfaceProjection s = cabinet().project(Vector3d(2.0, 3.0, 0.0));
  const Vector3d n = Vector3d(1.0, 1.0, 0.0).normalized();
  EXPECT_NEAR(s.signed_distance, std::sqrt(2.0), 1e-15);
  EXPECT_TRUE(s.point_W.isApprox(Vector3d(1.0, 2.0, 0.0)));
  EXPECT_TRUE(s.normal_W.isApprox(n));
  const Matrix3d expected = (Matrix3d::Identity() - n * n.transpose() -
                             Vector3d::UnitZ() * Vector3d::UnitZ().transpose()) /
                            std::sqrt(2.0);
  EXPECT_TRUE(s.dnormal_dp_W.isApprox(expected));
}

TEST(Box, VertexRegion) {
  const SurfaceProjection s = cabinet().project(Vector3d(-2.0, 4.0, -5.0));
  const Vector3d n = Vector3d(-1.0, 2.0, -2.0) / 3.0;
  EXPECT_NEAR(s.signed_distance, 3.0, 1e-15);
  EXPECT_TRUE(s.point_W.isApprox(Vector3d(-1.0, 2.0, -3.0)));
  EXPECT_TRUE(s.normal_W.isApprox(n));
  EXPECT_TRUE(s.dnormal_dp_W.isApprox((Matrix3d::Identity() - n * n.transpose()) / 3.0));
}

TEST(Box, InsidePushesOutThroughTheNearestFace) {
  const SurfaceProjection x = cabinet().project(Vector3d(0.9, 0.0, 0.0));
  EXPECT_NEAR(x.signed_distance, -0.1, 1e-15);
  EXPECT_TRUE(x.normal_W.isApprox(Vector3d::UnitX()));
  EXPECT_TRUE(x.point_W.isApprox(Vector3d(1.0, 0.0, 0.0)));
  const SurfaceProjection y = cabinet().project(Vector3d(0.0, -1.5, 0.2));
  EXPECT_NEAR(y.signed_distance, -0.5, 1e-15);
  EXPECT_TRUE(y.normal_W.isApprox(-Vector3d::UnitY()));
  const SurfaceProjection centre = cabinet().project(Vector3d::Zero());
  testing::expect_invariants(centre, Vector3d::Zero());
  EXPECT_NEAR(centre.signed_distance, -1.0, 1e-15);
}

TEST(Box, DerivativesUnderPose) {
  Box box(Vector3d(0.2, 0.3, 0.4));
  const Eigen::Isometry3d X_WB = testing::skew_pose();
  box.set_pose(X_WB);
  for (const Vector3d& p_B : {Vector3d(0.5, 0.1, -0.1),      // face
                              Vector3d(0.3, -0.5, 0.1),      // edge
                              Vector3d(-0.4, 0.5, 0.6),      // vertex
                              Vector3d(0.15, 0.05, 0.1)}) {  // inside
    testing::expect_consistent_derivatives(box, X_WB * p_B);
  }
}

TEST(Box, BoundsAreTheRotatedCorners) {
  Box box(Vector3d(0.2, 0.3, 0.4));
  box.set_pose(testing::skew_pose());
  Aabb corners;
  for (int i = 0; i < 8; ++i) {
    corners.extend(testing::skew_pose() *
                   Vector3d((i & 1) ? 0.2 : -0.2, (i & 2) ? 0.3 : -0.3, (i & 4) ? 0.4 : -0.4));
  }
  EXPECT_TRUE(box.bounds_W().lo.isApprox(corners.lo, 1e-14));
  EXPECT_TRUE(box.bounds_W().hi.isApprox(corners.hi, 1e-14));
}

TEST(Box, KindFeatureSizeAndBadInput) {
  EXPECT_EQ(cabinet().kind(), "box");
  EXPECT_EQ(cabinet().feature_size(), 1.0);
  EXPECT_THROW(Box(Vector3d(1.0, 0.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(Box(Vector3d(1.0, -1.0, 1.0)), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim
