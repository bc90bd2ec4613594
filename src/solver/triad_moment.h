// The moment law of a point moment on the rod with torsion: a conservative moment that acts on the
// whole nodal cross-section triad (docs/job-format.md, loads.point[].moment).
//
// Potential V = -|M| psi(Lambda), psi the twist angle about the unit axis m of the rotation
// R = Lambda Lambda_0^T that took the node's triad from Lambda_0 (the triad where the moment was
// defined, V = 0) to Lambda: with the quaternion (w, v) of R, psi = 2 atan2(v.m, w), the angle of
// the twist part of R's swing-twist decomposition about m. In terms of R alone (no quaternion
// branch): with x = w, y = v.m,
//   x^2 - y^2 = (tr R - m.R m) / 2,   2 x y = m . vee(R - R^T) / 2,
// so psi = atan2(2 x y, x^2 - y^2) (mod 2 pi), which the caller unwraps. The spatial moment of
// the law is m_law = -dV/dphi for R -> Rot(phi) R: |M| (w^2 m + w v x m + (v.m) v) / (w^2 +
// (v.m)^2), exactly |M| m at Lambda = Lambda_0 and whenever R turns about m (a rotation in a plane
// normal to m: there psi is R's angle, the law of the torsion-free rod). Undefined where
// w = v.m = 0 (R a half turn about an axis normal to m).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "beam/material_triad.h"

namespace wiresim {

// The nodal triad of beam/material_triad.h for any scalar type (no domain check).
template <class S>
Eigen::Matrix<S, 3, 3> nodal_triad_of(const Vector3T<S>& tangent_W, const S& twist_rad,
                                      const ReferenceTriad& reference) {
  using std::cos;
  using std::sin;
  const Vector3T<S> unit = normalized(tangent_W);
  const Vector3T<S> untwisted =
      apply_smallest_rotation(Vector3T<S>(reference.tangent_W.cast<S>()), unit,
                              Vector3T<S>(reference.director_W.cast<S>()));
  const Vector3T<S> director = cos(twist_rad) * untwisted + sin(twist_rad) * unit.cross(untwisted);
  Eigen::Matrix<S, 3, 3> triad;
  triad.col(0) = unit;
  triad.col(1) = director;
  triad.col(2) = unit.cross(director);
  return triad;
}

// psi of the header comment in (-pi, pi] for the rotation R (any scalar type) and unit axis.
template <class S>
S twist_angle_about(const Eigen::Matrix<S, 3, 3>& rotation, const Eigen::Vector3d& axis_unit) {
  using std::atan2;
  const Vector3T<S> axis = axis_unit.cast<S>();
  const S cosine = 0.5 * (rotation.trace() - axis.dot(rotation * axis));
  const Vector3T<S> vee(rotation(2, 1) - rotation(1, 2), rotation(0, 2) - rotation(2, 0),
                        rotation(1, 0) - rotation(0, 1));
  const S sine = 0.5 * axis.dot(vee);
  return atan2(sine, cosine);
}

// psi for the node's (tangent, twist) and reference triad, triad_0 = Lambda_0, with its gradient
// and (when hessian is not null) Hessian with respect to (t_x, t_y, t_z, alpha).
struct TriadMomentAngle {
  double psi = 0.0;  // in (-pi, pi]
  Eigen::Vector4d gradient = Eigen::Vector4d::Zero();
  Eigen::Matrix4d hessian = Eigen::Matrix4d::Zero();
};
TriadMomentAngle triad_moment_angle(const Eigen::Vector3d& tangent_W, double twist_rad,
                                    const ReferenceTriad& reference, const Eigen::Matrix3d& triad_0,
                                    const Eigen::Vector3d& axis_unit, bool with_hessian);

// The spatial moment of the law per unit |M|, d psi / d phi at triad (Lambda) for R -> Rot(phi) R:
// the moment the law applies at that triad.
Eigen::Vector3d triad_moment_direction(const Eigen::Matrix3d& triad, const Eigen::Matrix3d& triad_0,
                                       const Eigen::Vector3d& axis_unit);

// The value in psi + 2 pi k nearest to previous.
double unwrapped_near(double psi, double previous);

}  // namespace wiresim
