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

void Constraints::rail(int node, const Vec3& p_W, const Vec3& direction_W) {
  NodeConstraint& c = nodes_.at(static_cast<size_t>(node));
  c = NodeConstraint{};
  c.tangent_basis = basis_from_direction(direction_W);
  c.position_basis = c.tangent_basis;
  // Position components along b1, b2 those of p_W; along e free. Tangent along b1, b2: zero.
  for (int axis = 1; axis < 3; ++axis) {
    c.prescribed[local_position_dof(axis)] = true;
    c.value[local_position_dof(axis)] = c.position_basis.col(axis).dot(p_W);
    c.prescribed[local_tangent_dof(axis)] = true;
  }
  c.clamp_direction = true;
}

void Constraints::hold_roll(int node, const Vec3& director_W) {
  NodeConstraint& c = nodes_.at(static_cast<size_t>(node));
  const Vec3 axis = c.tangent_basis.col(0);
  const Vec3 normal = director_W - director_W.dot(axis) * axis;
  if (!c.clamp_direction || !normal.allFinite() || !(normal.norm() > 1e-6 * director_W.norm())) {
    throw std::invalid_argument(
        "hold_roll: needs a clamp and a finite director not along its direction");
  }
  c.prescribed[local_twist_dof()] = true;
  c.twist_hold = NodeConstraint::TwistHold::kDirector;
  c.director_W = normal.normalized();
}

void Constraints::keep_twist(int node) {
  NodeConstraint& c = nodes_.at(static_cast<size_t>(node));
  c.prescribed[local_twist_dof()] = true;
  c.twist_hold = NodeConstraint::TwistHold::kKeep;
}

void Constraints::fix_dof(int node, int dof, double value) {
  if (dof < 0 || dof >= kDofsPerNode) {
    throw std::invalid_argument("fix_dof: DOF index must be 0.." +
                                std::to_string(kDofsPerNode - 1));
  }
  NodeConstraint& c = nodes_.at(static_cast<size_t>(node));
  c.prescribed[dof] = true;
  c.value[dof] = value;
  if (is_twist_dof(dof)) c.twist_hold = NodeConstraint::TwistHold::kValue;
}

}  // namespace wiresim
