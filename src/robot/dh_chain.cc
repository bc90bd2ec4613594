#include "robot/dh_chain.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace wiresim {
namespace {

std::string joint_label(const DhJoint& joint, std::size_t index) {
  std::ostringstream out;
  out << "joint " << index;
  if (!joint.name.empty()) out << " ('" << joint.name << "')";
  return out.str();
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("DhChain: " + what);
}

void require_rigid(const Eigen::Isometry3d& X, const char* name) {
  const Eigen::Matrix3d R = X.linear();
  const bool finite = X.matrix().allFinite();
  const bool orthonormal =
      finite && (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9 &&
      std::abs(R.determinant() - 1.0) < 1e-9;
  require(orthonormal, std::string(name) + " is not a rigid transform (rotation not orthonormal)");
}

std::vector<DhJoint> named(std::vector<DhJoint> joints) {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name.empty()) joints[i].name = std::string("J").append(std::to_string(i + 1));
  }
  return joints;
}

std::vector<JointInfo> infos_of(const std::vector<DhJoint>& joints) {
  require(!joints.empty(), "a chain needs at least one joint");
  std::vector<JointInfo> infos;
  infos.reserve(joints.size());
  for (const DhJoint& j : joints) infos.push_back({j.name, j.type, j.lower, j.upper, j.max_speed});
  return infos;
}

std::vector<std::string> link_names_or_default(std::vector<std::string> names, std::size_t joints) {
  if (names.empty()) {
    for (std::size_t i = 0; i <= joints; ++i) {
      names.push_back(std::string("link_").append(std::to_string(i)));
    }
  }
  require(names.size() == joints + 1, "a chain of " + std::to_string(joints) + " joints has " +
                                          std::to_string(joints + 1) + " link frames, got " +
                                          std::to_string(names.size()) + " link names");
  return names;
}

}  // namespace

DhChain::DhChain(std::vector<DhJoint> joints, const Eigen::Isometry3d& X_W0,
                 const Eigen::Isometry3d& X_NT, std::vector<std::string> link_names)
    : Kinematics("DhChain", infos_of(named(joints)),
                 link_names_or_default(std::move(link_names), joints.size())),
      joints_(named(std::move(joints))),
      X_W0_(X_W0),
      X_NT_(X_NT) {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const DhJoint& j = joints_[i];
    const std::string label = joint_label(j, i);
    require(std::isfinite(j.a_prev) && std::isfinite(j.alpha_prev) && std::isfinite(j.d) &&
                std::isfinite(j.theta) && std::isfinite(j.offset),
            label + ": DH parameters must be finite");
    require(j.sign == 1.0 || j.sign == -1.0, label + ": sign must be +1 or -1");
    if (j.type == JointType::kRevolute) {
      require(j.theta == 0.0,
              label + ": revolute joint drives theta; put its constant part in offset");
    } else {
      require(j.d == 0.0, label + ": prismatic joint drives d; put its constant part in offset");
    }
  }
  require_rigid(X_W0_, "base transform X_W0");
  require_rigid(X_NT_, "tool transform X_NT");
}

Eigen::Isometry3d DhChain::link_transform(const DhJoint& joint, double q) {
  const double driven = joint.sign * q + joint.offset;
  const double theta = joint.type == JointType::kRevolute ? driven : joint.theta;
  const double d = joint.type == JointType::kPrismatic ? driven : joint.d;
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(joint.alpha_prev), sa = std::sin(joint.alpha_prev);
  // RotX(alpha) TransX(a) RotZ(theta) TransZ(d) (thesis eq. 6.2), written out so no
  // intermediate products are formed.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << ct, -st, 0.0,  //
      st * ca, ct * ca, -sa,   //
      st * sa, ct * sa, ca;
  X.translation() << joint.a_prev, -sa * d, ca * d;
  return X;
}

void DhChain::link_poses(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const {
  check_size(q);
  out.resize(joints_.size() + 1);
  out[0] = X_W0_;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    out[i + 1] = out[i] * link_transform(joints_[i], q[static_cast<Eigen::Index>(i)]);
  }
}

Eigen::Isometry3d DhChain::flange_pose(const Eigen::VectorXd& q) const {
  check_size(q);
  Eigen::Isometry3d X_WN = X_W0_;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    X_WN = X_WN * link_transform(joints_[i], q[static_cast<Eigen::Index>(i)]);
  }
  return X_WN;
}

Eigen::Isometry3d DhChain::tool_pose(const Eigen::VectorXd& q) const {
  return flange_pose(q) * X_NT_;
}

}  // namespace wiresim
