// DhChain mechanics on small hand-derived chains: joint mapping, prismatic joints, base and tool.
#include "robot/dh_chain.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "robot_tables.h"

namespace wiresim {
namespace {

using test::deg;

TEST(DhChain, SignAndOffsetMapControllerValueToTheta) {
  // theta = -1 * 10 deg + 30 deg = 20 deg; a tool 1 m along x of frame 1 then sits at
  // (cos 20, sin 20, 0) by plane geometry.
  DhJoint j;
  j.sign = -1.0;
  j.offset = deg(30);
  const DhChain chain({j}, Eigen::Isometry3d::Identity(),
                      Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0)));
  const Eigen::Isometry3d X_WT = chain.tool_pose(Eigen::VectorXd::Constant(1, deg(10)));
  EXPECT_NEAR(X_WT.translation().x(), std::cos(deg(20)), 1e-15);
  EXPECT_NEAR(X_WT.translation().y(), std::sin(deg(20)), 1e-15);
  EXPECT_NEAR(X_WT.translation().z(), 0.0, 1e-15);
  // The flange (frame 1) itself stays at the origin.
  EXPECT_NEAR(chain.flange_pose(Eigen::VectorXd::Constant(1, 0.3)).translation().norm(), 0, 1e-15);
}

TEST(DhChain, PrismaticJointWithBaseTransform) {
  // Joint 1: revolute, d = 0.5. Joint 2: prismatic, a_prev = 0.2, alpha_prev = 90 deg,
  // d = -q + 0.1. At q = (90 deg, 0.3): d2 = -0.2, so frame 2 sits at 0.2 x1 + 0.2 y1 above
  // frame 1 (RotX(90) turns z2 into -y1); with x1 = +y0, y1 = -x0 that is (-0.2, 0.2, 0.5) in
  // frame 0. The base RotZ(180) at (1, 2, 3) maps it to (1.2, 1.8, 3.5).
  DhJoint j1;
  j1.d = 0.5;
  DhJoint j2;
  j2.type = JointType::kPrismatic;
  j2.a_prev = 0.2;
  j2.alpha_prev = deg(90);
  j2.sign = -1.0;
  j2.offset = 0.1;
  const Eigen::Isometry3d X_W0 =
      Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ());
  const DhChain chain({j1, j2}, X_W0);
  Eigen::VectorXd q(2);
  q << deg(90), 0.3;
  std::vector<Eigen::Isometry3d> X_WL;
  chain.link_poses(q, X_WL);
  ASSERT_EQ(X_WL.size(), 3u);
  EXPECT_TRUE(X_WL[0].isApprox(X_W0));
  EXPECT_NEAR((X_WL[1].translation() - Eigen::Vector3d(1, 2, 3.5)).norm(), 0, 1e-15);
  EXPECT_NEAR((X_WL[2].translation() - Eigen::Vector3d(1.2, 1.8, 3.5)).norm(), 0, 1e-15);
  // z2 = -y1 = +x0 = -x_W.
  EXPECT_NEAR((X_WL[2].linear().col(2) - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-15);
  // Reusing the vector gives the same answer (the no-allocation path).
  chain.link_poses(q, X_WL);
  EXPECT_NEAR((X_WL[2].translation() - Eigen::Vector3d(1.2, 1.8, 3.5)).norm(), 0, 1e-15);
}

TEST(DhChain, LinkTransformIsTheSpecMatrix) {
  // Thesis eq. 6.2 element by element, theta = 0.4, alpha = 0.7, a = 0.3, d = 0.25.
  DhJoint j;
  j.a_prev = 0.3;
  j.alpha_prev = 0.7;
  j.d = 0.25;
  const Eigen::Matrix4d T = DhChain::link_transform(j, 0.4).matrix();
  const double ct = std::cos(0.4), st = std::sin(0.4), ca = std::cos(0.7), sa = std::sin(0.7);
  Eigen::Matrix4d expected;
  expected << ct, -st, 0, 0.3,            //
      st * ca, ct * ca, -sa, -sa * 0.25,  //
      st * sa, ct * sa, ca, ca * 0.25,    //
      0, 0, 0, 1;
  EXPECT_NEAR((T - expected).cwiseAbs().maxCoeff(), 0.0, 1e-15);
}

TEST(DhChain, RejectsBadConstructionInput) {
  EXPECT_THROW(DhChain({}), std::invalid_argument);
  DhJoint bad_sign;
  bad_sign.sign = 2.0;
  EXPECT_THROW(DhChain({bad_sign}), std::invalid_argument);
  DhJoint two_offsets;
  two_offsets.theta = 0.1;  // Revolute: theta is driven, its constant part belongs in offset.
  EXPECT_THROW(DhChain({two_offsets}), std::invalid_argument);
  DhJoint crossed;
  crossed.lower = 1.0;
  crossed.upper = -1.0;
  EXPECT_THROW(DhChain({crossed}), std::invalid_argument);
  DhJoint no_speed;
  no_speed.max_speed = 0.0;
  EXPECT_THROW(DhChain({no_speed}), std::invalid_argument);
  Eigen::Isometry3d sheared = Eigen::Isometry3d::Identity();
  sheared.linear()(0, 1) = 0.5;
  EXPECT_THROW(DhChain({DhJoint{}}, sheared), std::invalid_argument);
  try {
    DhChain chain({bad_sign});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sign must be +1 or -1"), std::string::npos);
  }
}

TEST(DhChain, WrongJointCountThrows) {
  const DhChain chain = test::ur10e();
  EXPECT_THROW((void)chain.flange_pose(Eigen::VectorXd::Zero(5)), std::invalid_argument);
  EXPECT_THROW((void)chain.check_position_limits(Eigen::VectorXd::Zero(7)), std::invalid_argument);
}

TEST(DhChain, LimitVectors) {
  const DhChain chain = test::kr120_r2700();
  EXPECT_DOUBLE_EQ(chain.lower_limits()[1], deg(-140));
  EXPECT_DOUBLE_EQ(chain.upper_limits()[2], deg(155));
  EXPECT_DOUBLE_EQ(chain.speed_limits()[5], deg(219));
}

}  // namespace
}  // namespace wiresim
