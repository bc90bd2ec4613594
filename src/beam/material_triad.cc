#include "beam/material_triad.h"

#include <stdexcept>

namespace wiresim {

Eigen::Matrix3d triad_matrix(const ReferenceTriad& reference) {
  Eigen::Matrix3d triad;
  triad.col(0) = reference.tangent_W;
  triad.col(1) = reference.director_W;
  triad.col(2) = reference.tangent_W.cross(reference.director_W);
  return triad;
}

ReferenceTriad reference_triad_of(const Eigen::Matrix3d& triad) {
  return {triad.col(0), triad.col(1)};
}

ReferenceTriad transported_reference(const Eigen::Vector3d& tangent_W,
                                     const ReferenceTriad& reference) {
  const Eigen::Vector3d unit = tangent_W.normalized();
  if (!smallest_rotation_defined(reference.tangent_W, unit)) {
    throw std::domain_error("reference triad: the tangent turned antiparallel to its reference");
  }
  Eigen::Vector3d director =
      apply_smallest_rotation<double>(reference.tangent_W, unit, reference.director_W);
  // Keep the pair orthonormal against round-off accumulating over many transports.
  director -= director.dot(unit) * unit;
  return {unit, director.normalized()};
}

Eigen::Matrix3d nodal_triad(const Eigen::Vector3d& tangent_W, double twist_rad,
                            const ReferenceTriad& reference) {
  const Eigen::Vector3d unit = tangent_W.normalized();
  return rotation_about(unit, twist_rad) * smallest_rotation(reference.tangent_W, unit) *
         triad_matrix(reference);
}

double relative_twist_angle(const Eigen::Matrix3d& triad_1, const Eigen::Matrix3d& triad_2) {
  const Eigen::Vector3d unit_1 = triad_1.col(0);
  const Eigen::Vector3d unit_2 = triad_2.col(0);
  const Eigen::Vector3d transported = smallest_rotation(unit_1, unit_2) * triad_1.col(1);
  return angle_about<double>(unit_2, transported, triad_2.col(1));
}

double roll_angle(const Eigen::Matrix3d& triad, const ReferenceTriad& reference) {
  return relative_twist_angle(triad_matrix(reference), triad);
}

}  // namespace wiresim
