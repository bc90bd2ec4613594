#include "sim/motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "robot/dh_chain.h"
#include "robot/slerp.h"

namespace wiresim {

Motion::Motion(const Job& job) : job_(job) {
  if (job.robot) {
    kinematics_ =
        std::make_shared<const DhChain>(job.robot->joints, job.robot->X_W0, job.robot->X_NT);
    trajectory_.emplace(job.trajectory.waypoints, job.trajectory.interpolation);
    start_time_ = trajectory_->start_time();
    end_time_ = trajectory_->end_time();
  } else {
    end_time_ = job.trajectory.duration_s;
    for (const CableSpec& cable : job.cables) {
      for (const AttachmentSpec& a : cable.attachments) {
        if (!a.path.empty()) end_time_ = std::max(end_time_, a.path.back().time_s);
      }
    }
  }
  evaluate(start_time_);
}

StepPlan Motion::plan() const {
  StepPlanOptions options;
  options.step_count = job_.trajectory.step_count;
  options.step_size = job_.trajectory.step_size_s;
  options.max_joint_increment = job_.trajectory.max_joint_increment_rad;
  if (trajectory_) return plan_steps(*trajectory_, options);
  // No robot: a uniform grid over the world paths.
  StepPlan plan;
  int steps = options.step_count;
  if (steps <= 0 && options.step_size > 0.0) {
    steps = static_cast<int>(std::ceil((end_time_ - start_time_) / options.step_size - 1e-9));
  }
  if (end_time_ <= start_time_) steps = 0;
  for (int k = 0; k <= steps; ++k) {
    plan.times.push_back(steps == 0 ? start_time_
                                    : start_time_ + (end_time_ - start_time_) * k / steps);
    plan.grid_index.push_back(k);
  }
  return plan;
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

AttachmentTarget Motion::target(const AttachmentSpec& a) const {
  AttachmentTarget target;
  if (a.link != kWorldLink || a.path.empty()) {
    const Eigen::Isometry3d X = X_WL(a.link);
    target.p_W = X * a.p_L;
    if (a.tangent_L) target.tangent_W = (X.linear() * *a.tangent_L).normalized();
    return target;
  }
  // A world attachment on a keyframed path: positions lerped, tangents slerped.
  const std::vector<AttachmentKey>& path = a.path;
  if (time_s_ <= path.front().time_s || path.size() == 1) {
    target.p_W = path.front().p_W;
    target.tangent_W = path.front().tangent_W;
    return target;
  }
  if (time_s_ >= path.back().time_s) {
    target.p_W = path.back().p_W;
    target.tangent_W = path.back().tangent_W;
    return target;
  }
  const auto next = std::upper_bound(path.begin(), path.end(), time_s_,
                                     [](double t, const AttachmentKey& k) { return t < k.time_s; });
  const AttachmentKey& k1 = *next;
  const AttachmentKey& k0 = *(next - 1);
  const double tau = (time_s_ - k0.time_s) / (k1.time_s - k0.time_s);
  target.p_W = (1.0 - tau) * k0.p_W + tau * k1.p_W;
  if (k0.tangent_W && k1.tangent_W) target.tangent_W = slerp(*k0.tangent_W, *k1.tangent_W, tau);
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
