// Kinematics of a URDF robot: the serial chain from a base link to a tip link is what a job
// drives; every other link of the tree (a tool frame, a balancer on a side branch) moves with
// the chain and gets a pose too, because it may carry a mesh or an attachment.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robot/kinematics.h"
#include "robot/urdf_model.h"

namespace wiresim {

struct UrdfChainOptions {
  // The link placed in the world by X_WB; empty = the tree's root link.
  std::string base_link;
  // The end of the driven chain; must lie below base_link in the tree. Empty = inferred: of the
  // paths from base_link to the leaves (containing every joint in `joints`, if given), those
  // through the most movable joints that neither mimic nor are held must all pass the same such
  // joints; the tip is then the last link these paths share (for a robot whose flange carries
  // several fixed frames, the flange link itself).
  std::string tip_link;
  // The driven joints in the order of q; each a revolute, continuous or prismatic joint on the
  // chain. Empty = the chain's movable joints, base to tip, except those that mimic another
  // and those in `hold`.
  std::vector<std::string> joints;
  // Values (rad or m) of joints that are not driven. A joint neither driven nor held follows
  // its <mimic> if it has one, else stays at 0 (the pose the URDF is drawn in).
  std::map<std::string, double> hold;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // the base link in the world
};

// As Kinematics: link frames are the URDF link frames. Link 0 is the base link, links
// 0 .. tip_link() the chain in order, then the other links in file order (links above the base
// link too: they are placed through their joints, inverted). Joint names are the URDF's;
// continuous joints are revolute joints without position limits.
// Immutable after construction and thread-safe.
class UrdfChain final : public Kinematics {
 public:
  // Throws UrdfOptionError (robot/urdf_error.h), with option() naming the field ("base_link",
  // "tip_link", "joints[i]", "hold.<name>", "X_WB"), for a link or joint the model lacks, a tip
  // not below the base, a tip that cannot be inferred, a driven joint that is fixed, off the
  // chain or named twice, no joint to drive, a held joint that is driven or fixed, a held value
  // that is not finite or outside the joint's limits, and an X_WB that is not rigid.
  explicit UrdfChain(UrdfModel model, const UrdfChainOptions& options = {});

  [[nodiscard]] const UrdfModel& model() const { return model_; }
  [[nodiscard]] const Eigen::Isometry3d& X_WB() const { return X_WB_; }
  // The chain is links 0 .. tip_link().
  [[nodiscard]] int tip_link() const { return tip_link_; }
  // The model's link (geometry, name) behind link frame `link`.
  [[nodiscard]] const UrdfLink& link(int link) const;
  [[nodiscard]] int model_link(int link) const { return model_link_.at(link); }

  using Kinematics::link_poses;
  void link_poses(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const override;

 private:
  // One link placed from one already placed, through the joint between them.
  struct Step {
    int link = 0;
    int from = 0;
    bool up = false;  // `from` is the joint's child: invert the joint transform
    UrdfJointType type = UrdfJointType::kFixed;
    Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // X_PC when the value is constant
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    // The joint's value is scale * q[source] + bias; source < 0: the constant bias.
    int source = -1;
    double scale = 0.0;
    double bias = 0.0;
  };

  // What the constructor computes before the Kinematics base can be built.
  struct Layout {
    std::vector<JointInfo> joints;
    std::vector<std::string> link_names;
    std::vector<int> model_link;
    int tip_link = 0;
    std::vector<Step> steps;
  };
  [[nodiscard]] static Layout plan(const UrdfModel& model, const UrdfChainOptions& options);
  UrdfChain(Layout layout, UrdfModel&& model, const Eigen::Isometry3d& X_WB);

  UrdfModel model_;
  Eigen::Isometry3d X_WB_;
  int tip_link_ = 0;
  std::vector<int> model_link_;  // link frame -> model link
  std::vector<Step> steps_;      // in an order where every `from` is placed before
};

}  // namespace wiresim
