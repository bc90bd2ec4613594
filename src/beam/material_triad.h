// Material triads of a Kirchhoff rod with torsion: the cross-section frame at a node and its
// smallest-rotation (SR) transport along an element (Meier, Popp, Wall 2014, "SK" variant; 4C's
// beam3k). A triad is a rotation matrix whose columns are, in the world frame W, the unit
// tangent g1 and the two cross-section directors g2, g3 = g1 x g2.
//
// Nodal triad (the physical frame of node i):
//   Lambda_i = Rot(t_hat_i, alpha_i) Lambda_SR(t_ref_i -> t_hat_i) Lambda_ref_i,
// t_hat_i = t_i / |t_i| the unit nodal tangent, alpha_i the nodal twist DOF (rad) and Lambda_ref_i
// a reference triad: history data that the caller moves along with the tangent
// (transported_reference) so the tangent's turn from it stays small. Energies are functions of
// Lambda_i only, so this bookkeeping never changes them; alpha_i then accumulates the node's roll
// (it may leave (-pi, pi]: a wrist turning 350 degrees takes it there).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "beam/smallest_rotation.h"

namespace wiresim {

template <class S>
using Vector3T = Eigen::Matrix<S, 3, 1>;

// Reference triad of a node, world frame: unit tangent and unit first director orthogonal to it
// (the second director is their cross product).
struct ReferenceTriad {
  Eigen::Vector3d tangent_W;
  Eigen::Vector3d director_W;
};

// The rotation matrix [tangent, director, tangent x director] of reference.
Eigen::Matrix3d triad_matrix(const ReferenceTriad& reference);

// The reference triad equal to triad (its first two columns): what a node's history becomes at
// a converged step (the caller then sets the node's twist DOF to 0).
ReferenceTriad reference_triad_of(const Eigen::Matrix3d& triad);

// The reference triad at the unit tangent of tangent_W with the same untwisted frame:
// Lambda_SR(t_ref -> t_hat) Lambda_ref, so nodal_triad(tangent_W, alpha, result) equals
// nodal_triad(tangent_W, alpha, reference) for every alpha. Throws std::domain_error when t_hat is
// (nearly) antiparallel to reference.tangent_W.
ReferenceTriad transported_reference(const Eigen::Vector3d& tangent_W,
                                     const ReferenceTriad& reference);

// Lambda_i of the header comment for the (non-unit) nodal tangent tangent_W and twist twist_rad.
// Throws std::domain_error when t_hat is (nearly) antiparallel to reference.tangent_W.
Eigen::Matrix3d nodal_triad(const Eigen::Vector3d& tangent_W, double twist_rad,
                            const ReferenceTriad& reference);

// The angle in (-pi, pi] about t_hat_2 = triad_2.col(0) from Lambda_SR(t_hat_1 -> t_hat_2)
// triad_1 to triad_2: Lambda_2 = Rot(t_hat_2, angle) Lambda_SR(t_hat_1 -> t_hat_2) Lambda_1.
// Objective (a rigid rotation of both triads leaves it) and a function of the two triads only.
// Throws std::domain_error when the tangents are (nearly) antiparallel.
double relative_twist_angle(const Eigen::Matrix3d& triad_1, const Eigen::Matrix3d& triad_2);

// The twist alpha in (-pi, pi] for which triad = nodal_triad(triad.col(0), alpha, reference):
// relative_twist_angle(triad_matrix(reference), triad).
double roll_angle(const Eigen::Matrix3d& triad, const ReferenceTriad& reference);

// ---- Scalar-generic kernels (double or Eigen AutoDiff), no domain checks -----------------------

// The angle about axis_unit from director from_unit to director to_unit, both normal to the axis:
// atan2(axis . (from x to), from . to), in (-pi, pi].
template <class S>
S angle_about(const Vector3T<S>& axis_unit, const Vector3T<S>& from_unit,
              const Vector3T<S>& to_unit) {
  using std::atan2;
  return atan2(axis_unit.dot(from_unit.cross(to_unit)), from_unit.dot(to_unit));
}

template <class S>
Vector3T<S> normalized(const Vector3T<S>& v) {
  using std::sqrt;
  return v / sqrt(v.squaredNorm());
}

// beta(t_1, t_2) = relative_twist_angle(Lambda_1, Lambda_2) - (alpha_2 - alpha_1) (mod 2 pi): the
// relative angle of the two nodes' untwisted triads Lambda_SR(t_ref_i -> t_hat_i) Lambda_ref_i.
// Because Lambda_SR(a -> b) Rot(a, phi) = Rot(b, phi) Lambda_SR(a -> b), the twist DOFs enter the
// relative angle additively, so only the tangents need differentiating through this function.
template <class S>
S untwisted_relative_angle_of_units(const Vector3T<S>& unit_1, const Vector3T<S>& unit_2,
                                    const ReferenceTriad& reference_1,
                                    const ReferenceTriad& reference_2) {
  const Vector3T<S> director_1 =
      apply_smallest_rotation(Vector3T<S>(reference_1.tangent_W.cast<S>()), unit_1,
                              Vector3T<S>(reference_1.director_W.cast<S>()));
  const Vector3T<S> director_2 =
      apply_smallest_rotation(Vector3T<S>(reference_2.tangent_W.cast<S>()), unit_2,
                              Vector3T<S>(reference_2.director_W.cast<S>()));
  return angle_about(unit_2, apply_smallest_rotation(unit_1, unit_2, director_1), director_2);
}
template <class S>
S untwisted_relative_angle(const Vector3T<S>& tangent_1, const Vector3T<S>& tangent_2,
                           const ReferenceTriad& reference_1, const ReferenceTriad& reference_2) {
  return untwisted_relative_angle_of_units(normalized(tangent_1), normalized(tangent_2),
                                           reference_1, reference_2);
}

// Twist rate about t_hat, per reference arc length (rad/m), of the SR frame
// Lambda_SR(a -> t_hat(s)) Lambda_1 along a centreline with r' = d_ds (non-unit) and
// r'' = d2_ds2, a = t_hat_1 = tangent_1 / |tangent_1| fixed. Derivation: for a director d normal
// to a, Lambda_SR(a -> b) d = d - (b.d)(a + b)/(1 + a.b); differentiating in s and projecting on
// b x (Lambda_SR d) gives omega_SR = -(a x b) . b' / (1 + a.b) with b = t_hat; with
// b' = (I - b b^T) r'' / |r'| this is
//   omega_SR = -a . (r' x r'') / (|r'| (|r'| + a . r')) = -a . kappa / (1 + a . t_hat),
// kappa = r' x r'' / |r'|^2 the bending curvature vector of BeamElement.
template <class S>
S smallest_rotation_twist_rate(const Vector3T<S>& tangent_1, const Vector3T<S>& d_ds,
                               const Vector3T<S>& d2_ds2) {
  using std::sqrt;
  const Vector3T<S> unit_1 = normalized(tangent_1);
  const S speed = sqrt(d_ds.squaredNorm());
  return -unit_1.dot(d_ds.cross(d2_ds2)) / (speed * (speed + unit_1.dot(d_ds)));
}

}  // namespace wiresim
