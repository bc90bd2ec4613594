// The twist rate omega_SR of the smallest-rotation frame (material_triad.h) with its gradient and
// Hessian in closed form: the torsion element's innermost kernel, evaluated at every Gauss point,
// where nested AutoDiff costs ~30x the torsion-free element. Tested against AutoDiff.
#pragma once

#include <Eigen/Core>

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

}  // namespace wiresim
