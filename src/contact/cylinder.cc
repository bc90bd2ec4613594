#include "contact/cylinder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "contact/body_frame.h"

namespace wiresim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Distance to the rim circle (centre c, unit axis a, radius R) from a point at axial offset z
// and radial distance rho > R along the radial unit u. With c* = c + R u the closest circle
// point, d = p - c*, n = d/|d| and t = a x u the circle tangent:
//   dn/dp = (I - n n^T)/|d| (I - dc*/dp),  dc*/dp = R du/dp = R t t^T / rho,
// and because n is perpendicular to t,
//   dn/dp = (I - n n^T - t t^T)/|d| + t t^T (rho - R)/(rho |d|).
// The tangential curvature is the torus' (rho - R)/rho times smaller than a point's 1/|d|.
SurfaceProjection project_to_rim(const Vector3d& p, const Vector3d& c, const Vector3d& a,
                                 const Vector3d& u, double rho, double radius) {
  SurfaceProjection s;
  s.point_W = c + radius * u;
  const Vector3d d = p - s.point_W;
  const double r = d.norm();
  s.signed_distance = r;
  s.normal_W = d / r;
  const Vector3d t = a.cross(u);
  const Matrix3d ttT = t * t.transpose();
  s.dnormal_dp_W = (Matrix3d::Identity() - s.normal_W * s.normal_W.transpose() - ttT) / r +
                   ttT * ((rho - radius) / (rho * r));
  return s;
}

}  // namespace

Cylinder::Cylinder(const Vector3d& p_BP0, const Vector3d& p_BP1, double radius)
    : p_BP0_(p_BP0), p_BP1_(p_BP1), radius_(radius) {
  if (!p_BP0.allFinite() || !p_BP1.allFinite() || !std::isfinite(radius)) {
    throw std::invalid_argument("Cylinder: end points and radius must be finite");
  }
  if (!(radius > 0.0)) throw std::invalid_argument("Cylinder: radius must be > 0");
  length_ = (p_BP1 - p_BP0).norm();
  if (!(length_ > 0.0)) {
    throw std::invalid_argument("Cylinder: axis end points must differ (use a Sphere or Capsule)");
  }
  axis_B_ = (p_BP1 - p_BP0) / length_;
}

SurfaceProjection Cylinder::project(const Vector3d& p_W) const {
  const Vector3d p = internal::to_body(pose(), p_W);
  const Vector3d& a = axis_B_;
  const double h = (p - p_BP0_).dot(a);
  const Vector3d w = (p - p_BP0_) - h * a;
  const double rho = w.norm();
  const bool on_axis = !(rho > 1e-12 * radius_);
  const Vector3d u = on_axis ? internal::any_perpendicular(a) : Vector3d(w / rho);
  const bool within_length = h >= 0.0 && h <= length_;

  SurfaceProjection s;
  const auto lateral = [&] {
    s.signed_distance = rho - radius_;
    s.normal_W = u;
    s.point_W = p_BP0_ + h * a + radius_ * u;
    // The closest point slides with p along the axis and around it: only the hoop direction
    // t = a x u curves, 1/rho.
    if (!on_axis) {
      s.dnormal_dp_W = (Matrix3d::Identity() - a * a.transpose() - u * u.transpose()) / rho;
    }
  };
  const auto cap = [&](bool top) {
    s.normal_W = top ? Vector3d(a) : Vector3d(-a);
    s.signed_distance = top ? h - length_ : -h;
    s.point_W = p - s.signed_distance * s.normal_W;
  };

  if (within_length && rho <= radius_) {
    // Inside: the nearest of lateral surface and the two caps pushes out.
    const double to_lateral = radius_ - rho;
    const double to_bottom = h;
    const double to_top = length_ - h;
    if (to_lateral <= std::min(to_bottom, to_top)) {
      lateral();
    } else {
      cap(to_top < to_bottom);
    }
  } else if (within_length) {
    lateral();
  } else if (rho <= radius_) {
    cap(h > length_);
  } else {
    const Vector3d c = h > length_ ? p_BP1_ : p_BP0_;
    s = project_to_rim(p, c, a, u, rho, radius_);
  }
  return internal::to_world(pose(), s);
}

Aabb Cylinder::bounds_W() const {
  const Vector3d a_W = pose().linear() * axis_B_;
  const Vector3d reach =
      radius_ * (Vector3d::Ones() - a_W.cwiseProduct(a_W)).cwiseMax(0.0).cwiseSqrt();
  Aabb box;
  box.extend(pose() * p_BP0_);
  box.extend(pose() * p_BP1_);
  return {box.lo - reach, box.hi + reach};
}

double Cylinder::feature_size() const {
  return std::min(radius_, 0.5 * length_);
}

}  // namespace wiresim
