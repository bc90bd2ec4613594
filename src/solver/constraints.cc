#include "solver/constraints.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace wiresim {

Mat3 basis_from_direction(const Vec3& direction) {
  const double norm = direction.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    throw std::invalid_argument("clamp direction must be a finite non-zero vector");
  }
  const Vec3 e = direction / norm;
  // Cross with the coordinate axis least aligned with e: well conditioned for every direction.
  Eigen::Index axis = 0;
  e.cwiseAbs().minCoeff(&axis);
  const Vec3 b1 = e.cross(Vec3::Unit(axis)).normalized();
  const Vec3 b2 = e.cross(b1);
  Mat3 basis;
  basis << e, b1, b2;
  return basis;
}

void Constraints::clamp(int node, const Vec3& p_W, const Vec3& direction_W) {
  NodeConstraint& c = nodes_.at(static_cast<size_t>(node));
  c = NodeConstraint{};
  c.tangent_basis = basis_from_direction(direction_W);
  for (int axis = 0; axis < 3; ++axis) {
    c.prescribed[local_position_dof(axis)] = true;
    c.value[local_position_dof(axis)] = p_W[axis];
  }
  // Components along b1, b2 vanish.
  c.prescribed[local_tangent_dof(1)] = c.prescribed[local_tangent_dof(2)] = true;
  c.clamp_direction = true;
}

void Constraints::pin(int node, const Vec3& p_W) {
  NodeConstraint& c = nodes_.at(static_cast<size_t>(node));
  c = NodeConstraint{};
  for (int axis = 0; axis < 3; ++axis) {
    c.prescribed[local_position_dof(axis)] = true;
    c.value[local_position_dof(axis)] = p_W[axis];
  }
}

void Constraints::fix_dof(int node, int dof, double value) {
  if (dof < 0 || dof >= kDofsPerNode) {
    throw std::invalid_argument("fix_dof: DOF index must be 0.." +
                                std::to_string(kDofsPerNode - 1));
  }
  NodeConstraint& c = nodes_.at(static_cast<size_t>(node));
  c.prescribed[dof] = true;
  c.value[dof] = value;
}

}  // namespace wiresim
