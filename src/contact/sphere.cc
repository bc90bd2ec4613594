#include "contact/sphere.h"

#include <cmath>
#include <stdexcept>

#include "contact/body_frame.h"

namespace wiresim {

Sphere::Sphere(const Eigen::Vector3d& p_BC, double radius) : p_BC_(p_BC), radius_(radius) {
  if (!p_BC.allFinite() || !std::isfinite(radius)) {
    throw std::invalid_argument("Sphere: centre and radius must be finite");
  }
  if (!(radius > 0.0)) throw std::invalid_argument("Sphere: radius must be > 0");
}

SurfaceProjection Sphere::project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d d = internal::to_body(pose(), p_W) - p_BC_;
  const double r = d.norm();
  SurfaceProjection s;
  // Below this the direction of d is rounding noise; any normal is a closest-point normal.
  if (r > 1e-12 * radius_) {
    s.normal_W = d / r;
    s.dnormal_dp_W = (Eigen::Matrix3d::Identity() - s.normal_W * s.normal_W.transpose()) / r;
  }
  s.signed_distance = r - radius_;
  s.point_W = p_BC_ + radius_ * s.normal_W;
  return internal::to_world(pose(), s);
}

Aabb Sphere::bounds_W() const {
  const Eigen::Vector3d c_W = pose() * p_BC_;
  return {c_W.array() - radius_, c_W.array() + radius_};
}

}  // namespace wiresim
