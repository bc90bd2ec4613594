// The smallest rotation Lambda_SR(a -> b) between two unit vectors: the rotation about a x b by
// the angle between them (Meier, Popp, Wall 2014, eq. 2.10). It is the rotation that moves a onto
// b while turning nothing about either: the "no twist" transport of a cross-section frame from one
// tangent to another, on which the torsion element builds its triads.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

namespace wiresim {

// Lambda_SR(a -> b) = I + [a x b] + [a x b]^2 / (1 + a.b) is singular at b = -a, where every axis
// normal to a is a smallest rotation. Its domain is taken as 1 + a.b > this value (angle between
// a and b below pi - 1.4e-4 rad): closer to antiparallel the rotation is ill-conditioned (its
// derivatives grow like 1 / (1 + a.b)) and no longer a meaningful frame transport.
inline constexpr double kSmallestRotationMinOnePlusCos = 1.0e-8;

// Whether Lambda_SR(from_unit -> to_unit) is in the domain above. Both arguments unit vectors.
bool smallest_rotation_defined(const Eigen::Vector3d& from_unit, const Eigen::Vector3d& to_unit);

// Lambda_SR(from_unit -> to_unit) for unit vectors (not checked). Throws std::domain_error outside
// the domain of smallest_rotation_defined, so an antiparallel pair is an error, never a NaN.
Eigen::Matrix3d smallest_rotation(const Eigen::Vector3d& from_unit, const Eigen::Vector3d& to_unit);

// The right-handed rotation by angle_rad about axis_unit (unit vector, not checked).
Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis_unit, double angle_rad);

// Lambda_SR(from_unit -> to_unit) v without forming the matrix, for any scalar type (the torsion
// element differentiates it with AutoDiff). No domain check: the caller checks the double values
// with smallest_rotation_defined first.
template <class S>
Eigen::Matrix<S, 3, 1> apply_smallest_rotation(const Eigen::Matrix<S, 3, 1>& from_unit,
                                               const Eigen::Matrix<S, 3, 1>& to_unit,
                                               const Eigen::Matrix<S, 3, 1>& v) {
  const Eigen::Matrix<S, 3, 1> axis = from_unit.cross(to_unit);  // sin(angle) * rotation axis
  const S one_plus_cos = 1.0 + from_unit.dot(to_unit);
  const Eigen::Matrix<S, 3, 1> axis_x_v = axis.cross(v);
  return v + axis_x_v + axis.cross(axis_x_v) / one_plus_cos;
}

}  // namespace wiresim
