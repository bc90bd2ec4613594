// The robot and everything that moves with it, as functions of the motion time t.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "job/job.h"
#include "robot/kinematics.h"
#include "robot/step_plan.h"
#include "robot/trajectory.h"

namespace wiresim {

// Where an attachment holds its cable at one instant, world frame.
struct AttachmentTarget {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> tangent_W;  // unit; none = pin
  // Orientation of the attachment's frame A in W: its link's frame, or for a world attachment on
  // a path the smallest rotation from the first key's tangent to the current one (a moving
  // clamp swings without turning about its tangent). A clamp holds the cable's cross-section
  // fixed in A.
  Eigen::Matrix3d R_WA = Eigen::Matrix3d::Identity();
};

// Robot pose q(t) and link frames for a job; a job without a robot has no joints and only the
// world frame. evaluate() must be called before the frame and target queries; it does not
// allocate once the first call has sized the pose buffers.
class Motion {
 public:
  explicit Motion(const Job& job);

  [[nodiscard]] double start_time() const { return start_time_; }
  [[nodiscard]] double end_time() const { return end_time_; }
  [[nodiscard]] int num_joints() const { return kinematics_ ? kinematics_->num_joints() : 0; }
  // Link frames X_WL() accepts besides kWorldLink: 0 .. num_links() - 1 (none without a robot).
  [[nodiscard]] int num_links() const { return kinematics_ ? kinematics_->num_links() : 0; }
  // The robot's kinematics (null for a job without a robot): link and joint names.
  [[nodiscard]] const Kinematics* kinematics() const { return kinematics_.get(); }
  // The solution step times of the motion phase (user grid refined where the robot is fast).
  [[nodiscard]] StepPlan plan() const;

  void evaluate(double time_s);
  [[nodiscard]] const Eigen::VectorXd& q() const { return q_; }
  // X_WL of link frame `link` (numbered as the Kinematics numbers them; for a DH robot 0 = base,
  // 1..n) or the identity for kWorldLink.
  [[nodiscard]] Eigen::Isometry3d X_WL(int link) const;
  [[nodiscard]] AttachmentTarget target(const AttachmentSpec& attachment) const;
  // Joint values in the job's unit (degrees when the job uses degrees; prismatic joints in m).
  [[nodiscard]] std::vector<double> joints_in_job_units() const;

 private:
  const Job& job_;
  std::shared_ptr<const Kinematics> kinematics_;  // immutable: copies of Motion share it
  std::optional<Trajectory> trajectory_;
  double start_time_ = 0.0;
  double end_time_ = 0.0;
  double time_s_ = 0.0;
  Eigen::VectorXd q_;
  std::vector<Eigen::Isometry3d> link_poses_;
};

}  // namespace wiresim
