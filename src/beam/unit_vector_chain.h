// The chain rule through a = t / |t|, which the torsion kernels apply to nodal tangents.
#pragma once

#include <Eigen/Core>

namespace wiresim {

// a = t / |t| and what the chain rule through it needs: da/dt = jacobian (symmetric), and for a
// function f(a) with gradient g = f_a, the term g . d2a/dt2 that d2f/dt2 adds to
// jacobian f_aa jacobian. Requires t nonzero.
struct UnitVectorChain {
  explicit UnitVectorChain(const Eigen::Vector3d& t);
  [[nodiscard]] Eigen::Matrix3d curvature_term(const Eigen::Vector3d& g) const;

  Eigen::Vector3d unit;
  Eigen::Matrix3d jacobian;
  double norm;          // |t|
  double inverse_norm;  // 1 / |t|
};

}  // namespace wiresim
