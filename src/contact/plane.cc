#include "contact/plane.h"

#include <limits>
#include <stdexcept>

#include "contact/body_frame.h"

namespace wiresim {

Plane::Plane(const Eigen::Vector3d& p_BO, const Eigen::Vector3d& n_B) {
  if (!p_BO.allFinite() || !n_B.allFinite()) {
    throw std::invalid_argument("Plane: point and normal must be finite");
  }
  const double length = n_B.norm();
  if (!(length > 0.0)) throw std::invalid_argument("Plane: normal must not be the zero vector");
  n_B_ = n_B / length;
  offset_B_ = n_B_.dot(p_BO);
}

SurfaceProjection Plane::project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_B = internal::to_body(pose(), p_W);
  SurfaceProjection s;
  s.signed_distance = n_B_.dot(p_B) - offset_B_;
  s.normal_W = n_B_;
  s.point_W = p_B - s.signed_distance * n_B_;
  return internal::to_world(pose(), s);
}

Aabb Plane::bounds_W() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Aabb box{Eigen::Vector3d::Constant(-kInf), Eigen::Vector3d::Constant(kInf)};
  const Eigen::Vector3d n_W = pose().linear() * n_B_;
  const double offset_W = n_W.dot(pose().translation()) + offset_B_;
  // Only an exactly axis-aligned plane is bounded: any tilt makes the half-space unbounded in
  // every direction, and a box that is too small would hide contacts.
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const int k = (i + 2) % 3;
    if (n_W[j] != 0.0 || n_W[k] != 0.0) continue;
    if (n_W[i] > 0.0) box.hi[i] = offset_W / n_W[i];
    if (n_W[i] < 0.0) box.lo[i] = offset_W / n_W[i];
  }
  return box;
}

double Plane::feature_size() const {
  return std::numeric_limits<double>::infinity();
}

}  // namespace wiresim
