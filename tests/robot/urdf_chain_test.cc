// UrdfChain on small hand-made trees: poses by hand, the chain and the tip, held and mimic joints,
// links above the base, and every option error.
#include "robot/urdf_chain.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "robot/urdf_reader.h"
#include "urdf_test_support.h"

namespace wiresim {
namespace {

using test::UrdfFolder;

constexpr double kPi = std::numbers::pi;

UrdfModel model_of(const std::string& body) {
  return parse_urdf("<robot name=\"t\">\n" + body + "</robot>\n", "t.urdf");
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& inside = "") {
  const bool bounded = type == "revolute" || type == "prismatic";
  return "  <joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/>" +
         (bounded ? "<limit lower=\"-3.5\" upper=\"3.5\" velocity=\"1.5\"/>" : "") + inside +
         "</joint>\n";
}

std::string links(std::initializer_list<const char*> names) {
  std::string out;
  for (const char* n : names) out += "  <link name=\"" + std::string(n) + "\"/>\n";
  return out;
}

// A revolute arm with a prismatic slide, a tool frame, a side branch and a mimic:
//   base -j1(rev z, at (0,0,1))-> l1 -j2(pri x, at (1,0,0), rpy yaw 90)-> l2 -fix(0,0,0.5)-> tool
//   l1 -side(cont y, at (0,0.2,0))-> arm
//   l1 -copy(cont z, mimics j1 x2 + 0.1)-> copy
std::string arm_body() {
  return links({"base", "l1", "l2", "tool", "arm", "copy"}) +
         joint("j1", "revolute", "base", "l1", "<origin xyz=\"0 0 1\"/><axis xyz=\"0 0 1\"/>") +
         joint("j2", "prismatic", "l1", "l2",
               "<origin xyz=\"1 0 0\" rpy=\"0 0 1.5707963267948966\"/><axis xyz=\"1 0 0\"/>") +
         joint("fix", "fixed", "l2", "tool", "<origin xyz=\"0 0 0.5\"/>") +
         joint("side", "continuous", "l1", "arm",
               "<origin xyz=\"0 0.2 0\"/><axis xyz=\"0 1 0\"/>") +
         joint("copy", "continuous", "l1", "copy",
               "<axis xyz=\"0 0 1\"/><mimic joint=\"j1\" multiplier=\"2\" offset=\"0.1\"/>");
}

Eigen::Vector3d position(const std::vector<Eigen::Isometry3d>& X, const UrdfChain& chain,
                         const char* link) {
  return X.at(static_cast<std::size_t>(*chain.find_link(link))).translation();
}

UrdfChainOptions to_tool() {
  UrdfChainOptions options;
  options.tip_link = "tool";
  return options;
}

TEST(UrdfChain, PosesOfASmallArmByHand) {
  const UrdfChain chain(model_of(arm_body()), to_tool());
  // The chain is base, l1, l2, tool and the driven joints are its movable ones, j1 and j2.
  EXPECT_EQ(chain.num_joints(), 2);
  EXPECT_EQ(chain.joint_info(0).name, "j1");
  EXPECT_EQ(chain.joint_info(1).name, "j2");
  EXPECT_EQ(chain.joint_info(1).type, JointType::kPrismatic);
  EXPECT_EQ(chain.joint_info(0).lower, -3.5);
  EXPECT_EQ(chain.joint_info(0).max_speed, 1.5);
  EXPECT_EQ(chain.link_names(),
            (std::vector<std::string>{"base", "l1", "l2", "tool", "arm", "copy"}));
  EXPECT_EQ(chain.tip_link(), 3);
  EXPECT_EQ(chain.link(4).name, "arm");
  EXPECT_EQ(chain.model_link(4), 4);

  Eigen::VectorXd q(2);
  q << kPi / 2, 0.3;
  const std::vector<Eigen::Isometry3d> X = chain.link_poses(q);
  ASSERT_EQ(X.size(), 6u);
  // j1 turns l1 by 90 deg about z at (0, 0, 1): l1's x is the world's y.
  EXPECT_NEAR((position(X, chain, "l1") - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-15);
  // j2's origin (1, 0, 0) in l1 is (0, 1, 1); its frame is yawed by another 90 deg (x_J = -x_W),
  // and the slide moves 0.3 along x_J: l2 at (-0.3, 1, 1). The tool is 0.5 above.
  EXPECT_NEAR((position(X, chain, "l2") - Eigen::Vector3d(-0.3, 1, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((position(X, chain, "tool") - Eigen::Vector3d(-0.3, 1, 1.5)).norm(), 0, 1e-15);
  EXPECT_NEAR((X[3].linear().col(0) - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-15);
  // The side arm is held at 0: (0, 0.2, 0) in l1 is (-0.2, 0, 1), oriented as l1.
  EXPECT_NEAR((position(X, chain, "arm") - Eigen::Vector3d(-0.2, 0, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((X[4].linear() - X[1].linear()).norm(), 0, 1e-15);
  // The copy turns by 2 q1 + 0.1 relative to l1.
  const Eigen::Matrix3d R_l1_copy = X[1].linear().transpose() * X[5].linear();
  EXPECT_NEAR(std::atan2(R_l1_copy(1, 0), R_l1_copy(0, 0)), 2 * (kPi / 2) + 0.1 - 2 * kPi, 1e-14);
}

TEST(UrdfChain, BasePlacementAndReusedPoseBuffer) {
  UrdfChainOptions options = to_tool();
  options.X_WB = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ());
  const UrdfChain chain(model_of(arm_body()), options);
  Eigen::VectorXd q(2);
  q << 0.0, 0.0;
  std::vector<Eigen::Isometry3d> X;
  chain.link_poses(q, X);
  // At zero, l2 is at (1, 0, 1) of the base; the base is turned by 180 deg and moved.
  EXPECT_NEAR((X[2].translation() - Eigen::Vector3d(0, 2, 4)).norm(), 0, 1e-15);
  // Once sized, the buffer is reused: the same storage, new values.
  const Eigen::Isometry3d* storage = X.data();
  q << 0.0, 0.5;
  chain.link_poses(q, X);
  EXPECT_EQ(X.data(), storage);
  EXPECT_NEAR((X[2].translation() - Eigen::Vector3d(0, 1.5, 4)).norm(), 0, 1e-15);
  EXPECT_THROW(chain.link_poses(Eigen::VectorXd::Zero(3), X), std::invalid_argument);
}

TEST(UrdfChain, HeldJointsAndHoldOverridingAMimic) {
  UrdfChainOptions options;
  options.hold = {{"side", kPi / 2}, {"copy", 0.0}};
  // Tip inferred: with side held, tool is the one leaf behind the most drivable joints.
  const UrdfChain chain(model_of(arm_body()), options);
  EXPECT_EQ(chain.link_name(chain.tip_link()), "tool");
  Eigen::VectorXd q(2);
  q << 0.7, 0.0;
  const std::vector<Eigen::Isometry3d> X = chain.link_poses(q);
  // side at 90 deg about y of l1: the arm's z is l1's x.
  const Eigen::Matrix3d R_l1_arm = X[1].linear().transpose() * X[4].linear();
  EXPECT_NEAR((R_l1_arm.col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-15);
  // copy held at 0 no longer follows j1.
  EXPECT_NEAR((X[5].linear() - X[1].linear()).norm(), 0, 1e-15);
}

TEST(UrdfChain, DrivenJointsAsNamedAndAHeldChainJoint) {
  UrdfChainOptions options;
  options.joints = {"j2"};
  options.hold = {{"j1", kPi}};
  options.tip_link = "tool";
  const UrdfChain chain(model_of(arm_body()), options);
  ASSERT_EQ(chain.num_joints(), 1);
  EXPECT_EQ(chain.joint_info(0).name, "j2");
  const std::vector<Eigen::Isometry3d> X = chain.link_poses(Eigen::VectorXd::Constant(1, 0.25));
  // j1 held at 180 deg: j2's origin at (-1, 0, 1), its x_J = -y_W; slide 0.25 along it.
  EXPECT_NEAR((position(X, chain, "l2") - Eigen::Vector3d(-1, -0.25, 1)).norm(), 0, 1e-15);
  // Without joints: the chain's joints except the held one.
  UrdfChainOptions hold_only = to_tool();
  hold_only.hold = {{"j1", 0.5}};
  EXPECT_EQ(UrdfChain(model_of(arm_body()), hold_only).joint_info(0).name, "j2");
}

TEST(UrdfChain, TipOfSeveralFixedFramesIsTheLinkTheyShare) {
  // Like a UR wrist: flange and ft_frame both hang off wrist by fixed joints.
  const UrdfChain chain(
      model_of(links({"base", "wrist", "flange", "tool0", "ft"}) +
               joint("j", "revolute", "base", "wrist") + joint("f", "fixed", "wrist", "flange") +
               joint("t", "fixed", "flange", "tool0") + joint("s", "fixed", "wrist", "ft")));
  EXPECT_EQ(chain.link_name(chain.tip_link()), "wrist");
  EXPECT_EQ(chain.num_links(), 5);
  UrdfChainOptions to_tool;
  to_tool.tip_link = "tool0";
  const UrdfChain longer(
      model_of(links({"base", "wrist", "flange", "tool0", "ft"}) +
               joint("j", "revolute", "base", "wrist") + joint("f", "fixed", "wrist", "flange") +
               joint("t", "fixed", "flange", "tool0") + joint("s", "fixed", "wrist", "ft")),
      to_tool);
  EXPECT_EQ(longer.tip_link(), 3);
  EXPECT_EQ(longer.link_names()[3], "tool0");
}

TEST(UrdfChain, LinksAboveTheBaseArePlacedThroughInvertedJoints) {
  // world -mount(fixed, (0, 0, 2), yaw 90)-> base -j-> tip. With base_link = base at the
  // origin, the world link lies 2 below it, turned back by -90 deg.
  UrdfChainOptions options;
  options.base_link = "base";
  const UrdfChain chain(model_of(links({"world", "base", "tip"}) +
                                 joint("mount", "fixed", "world", "base",
                                       "<origin xyz=\"0 0 2\" rpy=\"0 0 1.5707963267948966\"/>") +
                                 joint("j", "revolute", "base", "tip")),
                        options);
  EXPECT_EQ(chain.link_names(), (std::vector<std::string>{"base", "tip", "world"}));
  const std::vector<Eigen::Isometry3d> X = chain.link_poses(Eigen::VectorXd::Zero(1));
  EXPECT_NEAR((X[2].translation() - Eigen::Vector3d(0, 0, -2)).norm(), 0, 1e-15);
  EXPECT_NEAR((X[2].linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-15);
}

UrdfOptionError option_error(const UrdfChainOptions& options,
                             const std::string& body = arm_body()) {
  try {
    const UrdfChain chain(model_of(body), options);
  } catch (const UrdfOptionError& e) {
    return e;
  }
  ADD_FAILURE() << "no UrdfOptionError";
  return UrdfOptionError("", "");
}

TEST(UrdfChain, OptionErrorsNameTheOption) {
  UrdfChainOptions o;
  o.joints = {"j1", "j_2"};
  UrdfOptionError e = option_error(o);
  EXPECT_EQ(e.option(), "joints[1]");
  EXPECT_EQ(e.message(), "no joint 'j_2' in t.urdf (did you mean 'j2'?)");
  EXPECT_EQ(std::string(e.what()), "joints[1]: no joint 'j_2' in t.urdf (did you mean 'j2'?)");

  o.joints = {"j1", "fix"};
  EXPECT_EQ(option_error(o).message(), "joint 'fix' is fixed: it has no value to drive");
  o.joints = {"j1", "j1"};
  EXPECT_EQ(option_error(o).message(), "joint 'j1' is named twice");
  o.joints = {"j1", "side"};
  o.tip_link = "tool";
  e = option_error(o);
  EXPECT_EQ(e.option(), "joints[1]");
  EXPECT_EQ(e.message(),
            "joint 'side' is not on the chain base -> l1 -> l2 -> tool (joints off the chain are "
            "held, or follow their mimic)");

  o = {};
  o.base_link = "l2";
  o.tip_link = "arm";
  e = option_error(o);
  EXPECT_EQ(e.option(), "tip_link");
  EXPECT_EQ(e.message(),
            "link 'arm' is not below base_link 'l2': the path between them goes up to 'l1' and "
            "down again, which is not a serial chain");
  o = to_tool();
  o.base_link = "bse";
  EXPECT_EQ(option_error(o).message(), "no link 'bse' in t.urdf (did you mean 'base'?)");
  o = {};
  o.tip_link = "nowhere";
  EXPECT_EQ(option_error(o).option(), "tip_link");

  o = to_tool();
  o.hold = {{"j1", 0.1}};
  o.joints = {"j1"};
  e = option_error(o);
  EXPECT_EQ(e.option(), "hold.j1");
  EXPECT_EQ(e.message(), "joint 'j1' is driven; it cannot be held as well");
  o = to_tool();
  o.hold = {{"j2", 4.0}};
  EXPECT_NE(option_error(o).message().find("outside the joint's limits"), std::string::npos);
  o.hold = {{"fix", 0.0}};
  EXPECT_EQ(option_error(o).message(), "joint 'fix' is fixed: it has no value to hold");
  o.hold = {{"j1", std::nan("")}};
  EXPECT_EQ(option_error(o).message(), "the value must be finite");

  o = to_tool();
  o.X_WB.linear()(0, 1) = 0.5;
  EXPECT_EQ(option_error(o).option(), "X_WB");
}

TEST(UrdfChain, TipThatCannotBeInferred) {
  // Two arms on one base, each through its own joint: which one is the robot is the job's call.
  const std::string two_arms = links({"base", "left", "right"}) +
                               joint("jl", "revolute", "base", "left") +
                               joint("jr", "revolute", "base", "right");
  UrdfOptionError e = option_error({}, two_arms);
  EXPECT_EQ(e.option(), "tip_link");
  EXPECT_EQ(e.message(),
            "cannot infer the tip: the leaves 'left' and 'right' are reached through different "
            "joints; name tip_link");
  // Naming a driven joint picks the arm.
  UrdfChainOptions right;
  right.joints = {"jr"};
  EXPECT_EQ(UrdfChain(model_of(two_arms), right).link_name(1), "right");
  // A chain of fixed joints only has nothing to drive.
  UrdfChainOptions fixed_tip;
  fixed_tip.tip_link = "b";
  e = option_error(fixed_tip, links({"a", "b"}) + joint("f", "fixed", "a", "b"));
  EXPECT_EQ(e.option(), "joints");
  EXPECT_EQ(e.message(), "the chain a -> b has no joint to drive");
}

}  // namespace
}  // namespace wiresim
