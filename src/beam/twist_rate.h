// The twist rate omega_SR of the smallest-rotation frame (material_triad.h) with its gradient and
// Hessian in closed form: the torsion element's innermost kernel, evaluated at every Gauss point,
// where nested AutoDiff costs ~30x the torsion-free element. Tested against AutoDiff.
#pragma once

#include <Eigen/Core>

#include "beam/unit_vector_chain.h"

namespace wiresim {

using TwistRateInputs = Eigen::Matrix<double, 9, 1>;  // (t_1, r', r''), world frame
using TwistRateHessian = Eigen::Matrix<double, 9, 9>;

// omega_SR = -a . (r' x r'') / (|r'| (|r'| + a . r')), a = t_1 / |t_1|, rad/m (the same value as
// smallest_rotation_twist_rate<double>), with d omega / d inputs into gradient and the symmetric
// second derivative into *hessian when it is not null. Requires t_1, r' nonzero and a, r' not
// antiparallel (not checked).
double smallest_rotation_twist_rate_derivatives(const TwistRateInputs& inputs,
                                                TwistRateInputs& gradient,
                                                TwistRateHessian* hessian);

// omega_SR = -N / D in the variables x = (a, p = r', c = r''), a = t_1 / |t_1| given as unit_a
// (node 1's unit tangent, the same at every point of an element), with its second derivative in
// a form whose pieces are each cheap to pull back to element DOFs:
//   omega_xx = -(omega_x D_x^T + D_x omega_x^T) / D + S,
// where S's only non-zero blocks are (S_pa = S_ap^T, S_ca = S_ac^T, S_cp = S_pc^T)
//   S_ap = [c]x / D + ap_identity I + ap_outer p p^T,     S_ac = -[p]x / D,
//   S_pp = pp_identity I + ap_outer (p a^T + a p^T) + pp_outer p p^T,     S_pc = [a]x / D.
// The torsion element uses it at every Gauss point; the dense derivatives above are assembled
// from it. one_plus_cos = 1 + a . p/|p| tells the caller whether the point lies in the domain
// (smallest_rotation.h) before it uses the rest. Requires p nonzero.
struct TwistRateExpansion {
  double omega;
  TwistRateInputs gradient_x;     // omega_x
  TwistRateInputs denominator_x;  // D_x; its r'' block is zero
  double inverse_denominator;     // 1 / D
  double one_plus_cos;
  double ap_identity, ap_outer, pp_identity, pp_outer;
};
TwistRateExpansion smallest_rotation_twist_rate_expansion(const Eigen::Vector3d& unit_a,
                                                          const Eigen::Vector3d& r_s,
                                                          const Eigen::Vector3d& r_ss);

}  // namespace wiresim
