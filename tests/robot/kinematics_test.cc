// The Kinematics interface as DhChain implements it: joint and link names, limits, poses through
// the base-class reference.
#include "robot/kinematics.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "robot/dh_chain.h"
#include "robot_tables.h"

namespace wiresim {
namespace {

using test::deg;

TEST(Kinematics, DhLinksAreNamedLink0ToLinkNByDefault) {
  const DhChain chain = test::kr120_r2700();
  const Kinematics& k = chain;
  EXPECT_EQ(k.num_joints(), 6);
  EXPECT_EQ(k.num_links(), 7);
  EXPECT_EQ(k.link_names(), (std::vector<std::string>{"link_0", "link_1", "link_2", "link_3",
                                                      "link_4", "link_5", "link_6"}));
  EXPECT_EQ(k.find_link("link_3"), 3);
  EXPECT_EQ(k.find_link("tool0"), std::nullopt);
  EXPECT_EQ(k.joint_info(2).name, "A3");
  EXPECT_EQ(k.find_joint("A5"), 4);
  EXPECT_EQ(k.joint_info(1).upper, deg(-5));
  EXPECT_EQ(k.joint_info(5).max_speed, deg(219));
  EXPECT_EQ(k.joint_info(0).type, JointType::kRevolute);
}

TEST(Kinematics, DhLinkNamesCanBeGivenAndUnnamedJointsGetTheJobDefault) {
  DhJoint a;
  a.d = 0.5;
  DhJoint b;
  b.a_prev = 0.3;
  const DhChain chain({a, b}, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(),
                      {"base", "upper", "lower"});
  EXPECT_EQ(chain.link_name(2), "lower");
  EXPECT_EQ(chain.find_link("upper"), 1);
  EXPECT_EQ(chain.joint_info(0).name, "J1");
  EXPECT_EQ(chain.joint_info(1).name, "J2");
  EXPECT_EQ(chain.joints()[1].name, "J2");
  // The poses through the interface are the DH frames: link 2 is 0.5 up and 0.3 along x.
  const Kinematics& k = chain;
  const std::vector<Eigen::Isometry3d> X = k.link_poses(Eigen::VectorXd::Zero(2));
  ASSERT_EQ(X.size(), 3u);
  EXPECT_NEAR((X[2].translation() - Eigen::Vector3d(0.3, 0, 0.5)).norm(), 0, 1e-15);
}

TEST(Kinematics, BadNamesAreRejected) {
  DhJoint a;
  a.name = "same";
  DhJoint b = a;
  EXPECT_THROW(DhChain({a, b}), std::invalid_argument);
  b.name = "other";
  // Two joints have three link frames.
  EXPECT_THROW(
      DhChain({a, b}, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), {"x", "y"}),
      std::invalid_argument);
  EXPECT_THROW(DhChain({a, b}, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(),
                       {"x", "y", "x"}),
               std::invalid_argument);
  try {
    DhChain({a, b}, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), {"x", "", "z"});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "DhChain: link 1 has no name");
  }
}

TEST(Kinematics, LimitChecksThroughTheInterface) {
  const DhChain chain = test::ur10e();
  const Kinematics& k = chain;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[3] = deg(400);
  const std::vector<LimitViolation> v = k.check_position_limits(q);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].joint, 3);
  EXPECT_EQ(v[0].kind, LimitViolation::Kind::kAboveUpper);
  EXPECT_EQ(k.speed_limits()[2], deg(180));
  try {
    (void)k.link_poses(Eigen::VectorXd::Zero(5));
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "DhChain: expected 6 joint values, got 5");
  }
}

}  // namespace
}  // namespace wiresim
