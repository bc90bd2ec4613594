// The forward kinematics a job's robot is simulated with, whatever describes it (a modified-DH
// table, robot/dh_chain.h, or a URDF, robot/urdf_chain.h). The simulation, the renderer and the
// reports see only this: driven joints (the entries of q) and named link frames with world poses.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robot/limit_violation.h"

namespace wiresim {

enum class JointType { kRevolute, kPrismatic };

// One driven joint, one entry of q. Limits apply to q (the controller's value): rad, m, rad/s,
// m/s; infinite where the description gives none (a continuous joint, no speed limit).
struct JointInfo {
  std::string name;
  JointType type = JointType::kRevolute;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double max_speed = std::numeric_limits<double>::infinity();
};

// Joint and link names are unique. Link frames are numbered 0 .. num_links() - 1; which frame
// carries which number is the implementation's contract (DhChain: DH frame i; UrdfChain: base
// link first, then the chain, then the other links). Implementations are immutable after
// construction, so one object may be shared by threads.
class Kinematics {
 public:
  virtual ~Kinematics() = default;

  [[nodiscard]] int num_joints() const { return static_cast<int>(joints_.size()); }
  [[nodiscard]] int num_links() const { return static_cast<int>(link_names_.size()); }
  [[nodiscard]] const std::vector<JointInfo>& joint_infos() const { return joints_; }
  [[nodiscard]] const JointInfo& joint_info(int joint) const { return joints_.at(joint); }
  [[nodiscard]] const std::vector<std::string>& link_names() const { return link_names_; }
  [[nodiscard]] const std::string& link_name(int link) const { return link_names_.at(link); }

  // Index of the driven joint / link frame of that name; nullopt when there is none.
  [[nodiscard]] std::optional<int> find_joint(std::string_view name) const;
  [[nodiscard]] std::optional<int> find_link(std::string_view name) const;

  // World poses X_WL of every link frame for joint values q (rad / m), indexed like
  // link_names(). The overload with `out` resizes it to num_links() and, once sized, does not
  // allocate, so it can run every solution step. Throw std::invalid_argument if
  // q.size() != num_joints().
  [[nodiscard]] std::vector<Eigen::Isometry3d> link_poses(const Eigen::VectorXd& q) const;
  virtual void link_poses(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const = 0;

  // Every joint whose value lies outside [lower, upper], in joint order; empty when q is inside.
  // Violation times are NaN. Throws std::invalid_argument if q.size() != num_joints().
  [[nodiscard]] std::vector<LimitViolation> check_position_limits(const Eigen::VectorXd& q) const;

  // Per-joint vectors of the limits, in joint order (for Trajectory checks).
  [[nodiscard]] Eigen::VectorXd lower_limits() const;
  [[nodiscard]] Eigen::VectorXd upper_limits() const;
  [[nodiscard]] Eigen::VectorXd speed_limits() const;

 protected:
  // `kind` names the implementation in messages ("DhChain"). Throws std::invalid_argument for
  // an empty or repeated joint or link name, NaN limits, lower > upper or a speed limit <= 0.
  Kinematics(std::string kind, std::vector<JointInfo> joints, std::vector<std::string> link_names);
  Kinematics(const Kinematics&) = default;
  Kinematics(Kinematics&&) = default;
  Kinematics& operator=(const Kinematics&) = default;
  Kinematics& operator=(Kinematics&&) = default;

  // Throws std::invalid_argument naming kind and both counts if q.size() != num_joints().
  void check_size(const Eigen::VectorXd& q) const;

 private:
  std::string kind_;
  std::vector<JointInfo> joints_;
  std::vector<std::string> link_names_;
};

}  // namespace wiresim
