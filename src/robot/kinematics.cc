#include "robot/kinematics.h"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace wiresim {

Kinematics::Kinematics(std::string kind, std::vector<JointInfo> joints,
                       std::vector<std::string> link_names)
    : kind_(std::move(kind)), joints_(std::move(joints)), link_names_(std::move(link_names)) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(kind_ + ": " + what);
  };
  std::set<std::string_view> seen;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const JointInfo& j = joints_[i];
    const std::string label = "joint " + std::to_string(i) + " ('" + j.name + "')";
    if (j.name.empty()) fail("joint " + std::to_string(i) + " has no name");
    if (!seen.insert(j.name).second) fail(label + ": the name is used twice");
    if (std::isnan(j.lower) || std::isnan(j.upper) || j.lower > j.upper) {
      fail(label + ": lower limit must not exceed upper limit");
    }
    if (!(j.max_speed > 0.0)) fail(label + ": speed limit must be positive");
  }
  seen.clear();
  for (std::size_t i = 0; i < link_names_.size(); ++i) {
    if (link_names_[i].empty()) fail("link " + std::to_string(i) + " has no name");
    if (!seen.insert(link_names_[i]).second) {
      fail("link " + std::to_string(i) + ": the name '" + link_names_[i] + "' is used twice");
    }
  }
}

std::optional<int> Kinematics::find_joint(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> Kinematics::find_link(std::string_view name) const {
  for (std::size_t i = 0; i < link_names_.size(); ++i) {
    if (link_names_[i] == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

void Kinematics::check_size(const Eigen::VectorXd& q) const {
  if (q.size() != num_joints()) {
    std::ostringstream out;
    out << kind_ << ": expected " << num_joints() << " joint values, got " << q.size();
    throw std::invalid_argument(out.str());
  }
}

std::vector<Eigen::Isometry3d> Kinematics::link_poses(const Eigen::VectorXd& q) const {
  std::vector<Eigen::Isometry3d> out;
  link_poses(q, out);
  return out;
}

std::vector<LimitViolation> Kinematics::check_position_limits(const Eigen::VectorXd& q) const {
  check_size(q);
  std::vector<LimitViolation> violations;
  for (int i = 0; i < num_joints(); ++i) {
    const JointInfo& j = joints_[static_cast<std::size_t>(i)];
    if (q[i] < j.lower) {
      violations.push_back({LimitViolation::Kind::kBelowLower, i, q[i], j.lower});
    } else if (q[i] > j.upper) {
      violations.push_back({LimitViolation::Kind::kAboveUpper, i, q[i], j.upper});
    }
  }
  return violations;
}

Eigen::VectorXd Kinematics::lower_limits() const {
  Eigen::VectorXd v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joints_[static_cast<std::size_t>(i)].lower;
  return v;
}

Eigen::VectorXd Kinematics::upper_limits() const {
  Eigen::VectorXd v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joints_[static_cast<std::size_t>(i)].upper;
  return v;
}

Eigen::VectorXd Kinematics::speed_limits() const {
  Eigen::VectorXd v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joints_[static_cast<std::size_t>(i)].max_speed;
  return v;
}

}  // namespace wiresim
