#include "contact/capsule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "contact/body_frame.h"

namespace wiresim {

Capsule::Capsule(const Eigen::Vector3d& p_BP0, const Eigen::Vector3d& p_BP1, double radius)
    : p_BP0_(p_BP0), p_BP1_(p_BP1), axis_B_(Eigen::Vector3d::UnitZ()), radius_(radius) {
  if (!p_BP0.allFinite() || !p_BP1.allFinite() || !std::isfinite(radius)) {
    throw std::invalid_argument("Capsule: end points and radius must be finite");
  }
  if (!(radius > 0.0)) throw std::invalid_argument("Capsule: radius must be > 0");
  length_ = (p_BP1 - p_BP0).norm();
  if (length_ > 0.0) axis_B_ = (p_BP1 - p_BP0) / length_;
}

SurfaceProjection Capsule::project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_B = internal::to_body(pose(), p_W);
  const double h = (p_B - p_BP0_).dot(axis_B_);
  const Eigen::Vector3d q = p_BP0_ + std::clamp(h, 0.0, length_) * axis_B_;
  const Eigen::Vector3d d = p_B - q;
  const double r = d.norm();
  SurfaceProjection s;
  if (r > 1e-12 * radius_) {
    s.normal_W = d / r;
    Eigen::Matrix3d H = Eigen::Matrix3d::Identity() - s.normal_W * s.normal_W.transpose();
    // Along the straight part the closest axis point slides with p: no curvature along the axis.
    if (h > 0.0 && h < length_) H -= axis_B_ * axis_B_.transpose();
    s.dnormal_dp_W = H / r;
  } else {
    s.normal_W = internal::any_perpendicular(axis_B_);
  }
  s.signed_distance = r - radius_;
  s.point_W = q + radius_ * s.normal_W;
  return internal::to_world(pose(), s);
}

Aabb Capsule::bounds_W() const {
  Aabb box;
  box.extend(pose() * p_BP0_);
  box.extend(pose() * p_BP1_);
  return box.inflated(radius_);
}

}  // namespace wiresim
