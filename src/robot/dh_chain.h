// Serial robot arm described by modified (Craig) Denavit-Hartenberg rows (Craig 2005; thesis 6.1).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robot/kinematics.h"

namespace wiresim {

// Row i of a modified-DH table: the transform from link frame i-1 to link frame i is
//   X_{i-1,i} = RotX(alpha_prev) TransX(a_prev) RotZ(theta) TransZ(d).
// The joint drives one parameter: theta = sign * q + offset (revolute) or d = sign * q + offset
// (prismatic). The driven parameter's own field (theta or d) must be 0 so the table cannot hold
// two offsets for the same quantity. sign is +1 or -1 and lets the chain use the controller's
// joint convention (KUKA A1 turns clockwise, against z1).
// Limits apply to q (the controller value), not to theta or d: rad, m, rad/s, m/s. An empty
// name becomes "J<i>" (1-based, as the job file's default).
struct DhJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  double a_prev = 0.0;      // a_{i-1}, m.
  double alpha_prev = 0.0;  // alpha_{i-1}, rad.
  double d = 0.0;           // d_i, m (must be 0 for a prismatic joint).
  double theta = 0.0;       // theta_i, rad (must be 0 for a revolute joint).
  double sign = 1.0;
  double offset = 0.0;  // rad (revolute) or m (prismatic).
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double max_speed = std::numeric_limits<double>::infinity();  // |qdot| limit, > 0.
};

// Frame 0 is the robot base (KUKA $ROBROOT), placed in the world by X_W0. Frame n is the last
// link (the flange for the tables in docs/robots.md); the tool frame T is fixed to it by
// X_NT. As Kinematics, link frame i is DH frame i (num_links() = n + 1), named link_names[i],
// by default "link_0" ... "link_n". Immutable after construction and thread-safe.
class DhChain final : public Kinematics {
 public:
  // Throws std::invalid_argument for an empty joint list, a non-finite parameter, |sign| != 1,
  // a non-zero driven parameter, lower > upper, a non-positive speed limit, transforms that
  // are not rigid (rotation part not orthonormal with det +1 to 1e-9), a repeated joint name,
  // or link_names that are not empty and not n + 1 distinct non-empty names.
  explicit DhChain(std::vector<DhJoint> joints,
                   const Eigen::Isometry3d& X_W0 = Eigen::Isometry3d::Identity(),
                   const Eigen::Isometry3d& X_NT = Eigen::Isometry3d::Identity(),
                   std::vector<std::string> link_names = {});

  [[nodiscard]] const std::vector<DhJoint>& joints() const { return joints_; }
  [[nodiscard]] const Eigen::Isometry3d& X_W0() const { return X_W0_; }
  [[nodiscard]] const Eigen::Isometry3d& X_NT() const { return X_NT_; }

  // X_{i-1,i} of joint row i (1-based in the DH table, joints()[i-1] here) at joint value q.
  [[nodiscard]] static Eigen::Isometry3d link_transform(const DhJoint& joint, double q);

  // Kinematics::link_poses: out[0] = X_W0, out[n] = X_WN.
  using Kinematics::link_poses;
  void link_poses(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const override;

  // X_WN, the last link frame; X_WT = X_WN X_NT, the tool frame. Same contract as link_poses.
  [[nodiscard]] Eigen::Isometry3d flange_pose(const Eigen::VectorXd& q) const;
  [[nodiscard]] Eigen::Isometry3d tool_pose(const Eigen::VectorXd& q) const;

 private:
  std::vector<DhJoint> joints_;
  Eigen::Isometry3d X_W0_;
  Eigen::Isometry3d X_NT_;
};

}  // namespace wiresim
