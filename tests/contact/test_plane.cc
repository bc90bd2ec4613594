#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "contact/plane.h"
#include "projection_checks.h"

namespace wiresim {
namespace {

using Eigen::Vector3d;

TEST(Plane, DistanceAboveAndBelowAFloor) {
  const Plane floor(Vector3d(0.0, 0.0, 0.25), Vector3d(0.0, 0.0, 2.0));  // normal is normalised
  const SurfaceProjection above = floor.project(Vector3d(1.0, -2.0, 1.0));
  EXPECT_NEAR(above.signed_distance, 0.75, 1e-15);
  EXPECT_TRUE(above.point_W.isApprox(Vector3d(1.0, -2.0, 0.25)));
  EXPECT_TRUE(above.normal_W.isApprox(Vector3d::UnitZ()));
  EXPECT_TRUE(above.dnormal_dp_W.isZero());
  // Deep below: still pushes up, distance negative.
  const SurfaceProjection below = floor.project(Vector3d(3.0, 4.0, -10.0));
  EXPECT_NEAR(below.signed_distance, -10.25, 1e-14);
  EXPECT_TRUE(below.normal_W.isApprox(Vector3d::UnitZ()));
  testing::expect_invariants(below, Vector3d(3.0, 4.0, -10.0));
}

TEST(Plane, OffsetAvoidsCancellationFarFromTheOrigin) {
  // n . p - n . p0 with the offset stored: a point 1e-9 above a plane 1e6 away is resolved.
  const Plane wall(Vector3d(1e6, 0.0, 0.0), Vector3d::UnitX());
  EXPECT_NEAR(wall.project(Vector3d(1e6 + 1e-6, 5.0, 5.0)).signed_distance, 1e-6, 1e-9);
  EXPECT_DOUBLE_EQ(wall.offset_B(), 1e6);
}

TEST(Plane, PoseRotatesTheHalfSpace) {
  Plane plane(Vector3d::Zero(), Vector3d::UnitZ());
  const Eigen::Isometry3d X_WB = testing::skew_pose();
  plane.set_pose(X_WB);
  const Vector3d n_W = X_WB.linear() * Vector3d::UnitZ();
  const Vector3d p_W = X_WB.translation() + 0.4 * n_W + Vector3d(0.1, 0.2, 0.3).cross(n_W);
  const SurfaceProjection s = plane.project(p_W);
  EXPECT_NEAR(s.signed_distance, 0.4, 1e-14);
  EXPECT_TRUE(s.normal_W.isApprox(n_W, 1e-14));
  testing::expect_consistent_derivatives(plane, p_W);
}

TEST(Plane, BoundsAreInfiniteExceptBehindAnAxisAlignedPlane) {
  const Plane floor(Vector3d(0.0, 0.0, 0.5), Vector3d::UnitZ());
  const Aabb b = floor.bounds_W();
  EXPECT_EQ(b.hi.z(), 0.5);
  EXPECT_TRUE(std::isinf(b.lo.z()) && b.lo.z() < 0.0);
  EXPECT_TRUE(std::isinf(b.hi.x()) && std::isinf(b.lo.y()));
  const Plane ceiling(Vector3d(0.0, 2.0, 0.0), -Vector3d::UnitY());  // solid above y = 2
  EXPECT_EQ(ceiling.bounds_W().lo.y(), 2.0);
  EXPECT_TRUE(std::isinf(ceiling.bounds_W().hi.y()));
  Plane tilted(Vector3d::Zero(), Vector3d::UnitZ());
  tilted.set_pose(testing::skew_pose());
  EXPECT_TRUE(std::isinf(tilted.bounds_W().hi.z()));
  EXPECT_FALSE(b.empty());
}

TEST(Plane, KindFeatureSizeAndBadInput) {
  const Plane floor(Vector3d::Zero(), Vector3d::UnitZ());
  EXPECT_EQ(floor.kind(), "plane");
  EXPECT_TRUE(std::isinf(floor.feature_size()));
  EXPECT_THROW(Plane(Vector3d::Zero(), Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(Plane(Vector3d(NAN, 0, 0), Vector3d::UnitZ()), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim
