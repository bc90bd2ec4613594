#include "beam/unit_vector_chain.h"

namespace wiresim {

// One division, then products: a 3x3 matrix divided by a scalar is nine divisions, which cost
// the torsion element more than the rest of its nodal-tangent kinematics.
UnitVectorChain::UnitVectorChain(const Eigen::Vector3d& t)
    : norm(t.norm()), inverse_norm(1.0 / norm) {
  unit = t * inverse_norm;
  jacobian = (Eigen::Matrix3d::Identity() - unit * unit.transpose()) * inverse_norm;
}

// (3 (g.a) a a^T - a g^T - g a^T - (g.a) I) / |t|^2.
Eigen::Matrix3d UnitVectorChain::curvature_term(const Eigen::Vector3d& g) const {
  const double g_a = g.dot(unit);
  return (3.0 * g_a * unit * unit.transpose() - unit * g.transpose() - g * unit.transpose() -
          g_a * Eigen::Matrix3d::Identity()) *
         (inverse_norm * inverse_norm);
}

}  // namespace wiresim
