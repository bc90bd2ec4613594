#include "beam/unit_vector_chain.h"

namespace wiresim {

UnitVectorChain::UnitVectorChain(const Eigen::Vector3d& t) : norm(t.norm()) {
  unit = t / norm;
  jacobian = (Eigen::Matrix3d::Identity() - unit * unit.transpose()) / norm;
}

// (3 (g.a) a a^T - a g^T - g a^T - (g.a) I) / |t|^2.
Eigen::Matrix3d UnitVectorChain::curvature_term(const Eigen::Vector3d& g) const {
  const double g_a = g.dot(unit);
  return (3.0 * g_a * unit * unit.transpose() - unit * g.transpose() - g * unit.transpose() -
          g_a * Eigen::Matrix3d::Identity()) /
         (norm * norm);
}

}  // namespace wiresim
