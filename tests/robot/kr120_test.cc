// KUKA KR 120 R2700 modified-DH chain against data-document poses and an independent URDF chain.
#include <random>

#include <gtest/gtest.h>

#include "robot_tables.h"

namespace wiresim {
namespace {

using test::deg;

Eigen::VectorXd kuka_axes_deg(double a1, double a2, double a3, double a4, double a5, double a6) {
  Eigen::VectorXd q(6);
  q << deg(a1), deg(a2), deg(a3), deg(a4), deg(a5), deg(a6);
  return q;
}

Eigen::Isometry3d trans(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}
Eigen::Isometry3d rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis.normalized()));
}

struct UrdfPoses {
  Eigen::Isometry3d X_W5;  // link_5: its origin is the wrist point.
  Eigen::Isometry3d X_W6;  // link_6: origin on the flange face.
};

// The ros-industrial kuka_experimental kr210r2700extra URDF (docs/robots.md 1.1, joint
// origins and axes exactly as in kr210r2700extra_macro.xacro), written as the URDF semantics
// define it: X_parent_child = Trans(origin) Rot(axis, q). Nothing here uses DH.
UrdfPoses urdf_kr210r2700extra(const Eigen::VectorXd& q) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  const Eigen::Isometry3d X_W4 = trans(0, 0, 0.675) * rot(-z, q[0]) *        // joint_a1
                                 trans(0.350, 0, 0) * rot(y, q[1]) *         // joint_a2
                                 trans(1.150, 0, 0) * rot(y, q[2]) *         // joint_a3
                                 trans(0, 0, -0.041) * rot(-x, q[3]);        // joint_a4
  const Eigen::Isometry3d X_W5 = X_W4 * trans(1.200, 0, 0) * rot(y, q[4]);   // joint_a5
  const Eigen::Isometry3d X_W6 = X_W5 * trans(0.215, 0, 0) * rot(-x, q[5]);  // joint_a6
  return {X_W5, X_W6};
}

TEST(Kr120, HomePoseFlangeAndWristFromDataDocument) {
  // docs/robots.md 1.3 checks: flange (1765, 0, 1784) mm, wrist (1550, 0, 1784) mm.
  const DhChain robot = test::kr120_r2700();
  const std::vector<Eigen::Isometry3d> X_WL = robot.link_poses(kuka_axes_deg(0, -90, 90, 0, 0, 0));
  ASSERT_EQ(X_WL.size(), 7u);
  EXPECT_TRUE(X_WL[6].translation().isApprox(Eigen::Vector3d(1.765, 0, 1.784), 1e-12));
  EXPECT_NEAR((X_WL[4].translation() - Eigen::Vector3d(1.550, 0, 1.784)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((X_WL[5].translation() - Eigen::Vector3d(1.550, 0, 1.784)).norm(), 0.0, 1e-12);
}

TEST(Kr120, ZeroPoseFlangeFromDataDocumentAndFlangeFrameConvention) {
  // docs/robots.md 1.3: all zero puts the flange at (2915, 0, 634) mm; z6 points back into the
  // wrist (-x_W) and x6 is "up" at zero.
  const DhChain robot = test::kr120_r2700();
  const Eigen::Isometry3d X_W6 = robot.flange_pose(Eigen::VectorXd::Zero(6));
  EXPECT_NEAR((X_W6.translation() - Eigen::Vector3d(2.915, 0, 0.634)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((X_W6.linear().col(2) - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((X_W6.linear().col(0) - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-12);
  // Frame 2's z axis is the A2 axis pointing to the robot's right, -y_URDF (robots.md 1.3, frame
  // 2).
  const std::vector<Eigen::Isometry3d> X_WL = robot.link_poses(Eigen::VectorXd::Zero(6));
  EXPECT_NEAR((X_WL[2].linear().col(2) - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-12);
}

TEST(Kr120, DhMatchesUrdfChainForRandomJointVectors) {
  // Independent model: the URDF chain. Positions of the wrist and the flange must agree; the
  // flange orientations must differ by one constant rotation, derived by hand from robots.md 1.3
  // (at zero, link_6 = world axes while x6 = +z, y6 = +y, z6 = -x): columns of R_U6_D6.
  Eigen::Matrix3d R_U6_D6;
  R_U6_D6 << 0, 0, -1,  //
      0, 1, 0,          //
      1, 0, 0;
  const DhChain robot = test::kr120_r2700();
  std::mt19937 rng(20240611);
  std::vector<Eigen::Isometry3d> X_WL;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) {
      const DhJoint& joint = robot.joints()[static_cast<std::size_t>(j)];
      q[j] = std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng);
    }
    robot.link_poses(q, X_WL);
    const UrdfPoses urdf = urdf_kr210r2700extra(q);
    EXPECT_NEAR((X_WL[6].translation() - urdf.X_W6.translation()).norm(), 0.0, 1e-9);
    EXPECT_NEAR((X_WL[4].translation() - urdf.X_W5.translation()).norm(), 0.0, 1e-9);
    const Eigen::Matrix3d R_U6_D6_actual = urdf.X_W6.linear().transpose() * X_WL[6].linear();
    EXPECT_NEAR((R_U6_D6_actual - R_U6_D6).norm(), 0.0, 1e-12) << "trial " << trial;
  }
}

TEST(Kr120, PositionLimitViolationsAreListedNotThrown) {
  // docs/robots.md 1.2: A2 range is -140 .. -5 deg; A5 is +-125 deg.
  const DhChain robot = test::kr120_r2700();
  EXPECT_TRUE(robot.check_position_limits(kuka_axes_deg(0, -90, 90, 0, 0, 0)).empty());
  const std::vector<LimitViolation> v =
      robot.check_position_limits(kuka_axes_deg(0, 0, 90, 0, -130, 0));
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].joint, 1);
  EXPECT_EQ(v[0].kind, LimitViolation::Kind::kAboveUpper);
  EXPECT_DOUBLE_EQ(v[0].limit, deg(-5));
  EXPECT_EQ(v[1].joint, 4);
  EXPECT_EQ(v[1].kind, LimitViolation::Kind::kBelowLower);
  EXPECT_DOUBLE_EQ(v[1].value, deg(-130));
  EXPECT_DOUBLE_EQ(v[1].limit, deg(-125));
  EXPECT_NE(describe(v[1]).find("below lower limit"), std::string::npos);
}

}  // namespace
}  // namespace wiresim
