#include "sim/motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "beam/smallest_rotation.h"
#include "job/planned_motion.h"

namespace wiresim {

Motion::Motion(const Job& job) : job_(job) {
  if (job.robot) {
    kinematics_ = job.robot->kinematics;
    trajectory_.emplace(job.trajectory.waypoints, job.trajectory.interpolation);
  }
  const MotionInterval interval = motion_interval(job);
  start_time_ = interval.start_s;
  end_time_ = interval.end_s;
  evaluate(start_time_);
}

StepPlan Motion::plan() const {
  return plan_motion(job_);
}

void Motion::evaluate(double time_s) {
  time_s_ = time_s;
  if (!kinematics_) return;
  trajectory_->position(time_s, q_);
  kinematics_->link_poses(q_, link_poses_);
}

Eigen::Isometry3d Motion::X_WL(int link) const {
  if (link == kWorldLink) return Eigen::Isometry3d::Identity();
  if (!kinematics_ || link < 0 || link >= static_cast<int>(link_poses_.size())) {
    throw std::out_of_range("no robot link " + std::to_string(link));
  }
  return link_poses_[link];
}

namespace {

// The smallest rotations from key to key up to time_s, then to the current tangent: slerp turns
// about one axis per segment, so this is the transport along the path (consecutive keys are never
// antiparallel: slerp would be undefined; such a pair keeps the rotation so far).
Eigen::Matrix3d path_rotation(const std::vector<AttachmentKey>& path, double time_s,
                              const Eigen::Vector3d& tangent_W) {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d last = *path.front().tangent_W;
  const auto turn_to = [&](const Eigen::Vector3d& next) {
    if (smallest_rotation_defined(last, next)) rotation = smallest_rotation(last, next) * rotation;
    last = next;
  };
  for (size_t k = 1; k < path.size() && path[k].time_s <= time_s; ++k) turn_to(*path[k].tangent_W);
  turn_to(tangent_W.normalized());
  return rotation;
}

}  // namespace

AttachmentTarget Motion::target(const AttachmentSpec& a) const {
  AttachmentTarget target;
  if (a.link != kWorldLink || a.path.empty()) {
    const Eigen::Isometry3d X = X_WL(a.link);
    target.p_W = X * a.p_L;
    if (a.tangent_L) target.tangent_W = (X.linear() * *a.tangent_L).normalized();
    target.R_WA = X.linear();
    return target;
  }
  // A world attachment on a keyframed path: positions lerped, tangents slerped.
  const PathPoint point = path_point(a.path, time_s_);
  target.p_W = point.p_W;
  target.tangent_W = point.tangent_W;
  if (point.tangent_W) target.R_WA = path_rotation(a.path, time_s_, *point.tangent_W);
  return target;
}

std::vector<double> Motion::joints_in_job_units() const {
  std::vector<double> out;
  if (!kinematics_) return out;
  out.reserve(static_cast<size_t>(q_.size()));
  for (int j = 0; j < q_.size(); ++j) {
    const bool revolute = kinematics_->joint_info(j).type == JointType::kRevolute;
    out.push_back(revolute && job_.angles_in_degrees ? q_[j] * 180.0 / std::numbers::pi : q_[j]);
  }
  return out;
}

}  // namespace wiresim
