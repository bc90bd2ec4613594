#include "contact/box.h"

#include <cmath>
#include <stdexcept>

#include "contact/body_frame.h"

namespace wiresim {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Box::Box(const Vector3d& half_extents) : half_extents_(half_extents) {
  if (!half_extents.allFinite() || !(half_extents.array() > 0.0).all()) {
    throw std::invalid_argument("Box: half extents must be finite and > 0");
  }
}

SurfaceProjection Box::project(const Vector3d& p_W) const {
  const Vector3d p = internal::to_body(pose(), p_W);
  const Vector3d& e = half_extents_;
  SurfaceProjection s;
  const auto outside = (p.cwiseAbs().array() > e.array()).eval();
  if (outside.any()) {
    s.point_W = p.cwiseMax(-e).cwiseMin(e);
    const Vector3d d = p - s.point_W;
    const double r = d.norm();  // > 0: some coordinate is strictly outside
    s.signed_distance = r;
    s.normal_W = d / r;
    // The clamped coordinates of the closest point are fixed, the others follow p: the
    // curvature lives in the clamped subspace only. One clamped axis (a face) gives exactly 0,
    // two (an edge) (I - n n^T - e e^T)/r, three (a vertex) (I - n n^T)/r.
    const Matrix3d clamped = outside.cast<double>().matrix().asDiagonal();
    s.dnormal_dp_W = (clamped - s.normal_W * s.normal_W.transpose()) / r;
  } else {
    int i = 0;
    (e - p.cwiseAbs()).minCoeff(&i);
    const double side = p[i] >= 0.0 ? 1.0 : -1.0;
    s.normal_W = side * Vector3d::Unit(i);
    s.signed_distance = std::abs(p[i]) - e[i];
    s.point_W = p;
    s.point_W[i] = side * e[i];
  }
  return internal::to_world(pose(), s);
}

Aabb Box::bounds_W() const {
  return internal::box_to_world(pose(), Aabb{-half_extents_, half_extents_});
}

}  // namespace wiresim
