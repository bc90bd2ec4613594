// The untwisted relative angle beta(t_1, t_2) of material_triad.h with its gradient and Hessian in
// closed form (once per element evaluation; nested AutoDiff of it cost twice the whole
// torsion-free element). Tested against AutoDiff.
#pragma once

#include <Eigen/Core>

#include "beam/material_triad.h"
#include "beam/unit_vector_chain.h"

namespace wiresim {

using TangentPair = Eigen::Matrix<double, 6, 1>;  // (t_1, t_2), world frame, not unit
using TangentPairHessian = Eigen::Matrix<double, 6, 6>;

// beta = untwisted_relative_angle<double>(t_1, t_2, reference_1, reference_2), with d beta /
// d(t_1, t_2) into gradient and the symmetric second derivative into *hessian when it is not
// null. Requires the smallest rotations t_ref_i -> t_hat_i and t_hat_1 -> t_hat_2 defined (not
// checked).
double untwisted_relative_angle_derivatives(const TangentPair& tangents,
                                            const ReferenceTriad& reference_1,
                                            const ReferenceTriad& reference_2,
                                            TangentPair& gradient, TangentPairHessian* hessian);
// The same with the unit tangents and their chain rules already formed (chain_i of t_i).
double untwisted_relative_angle_derivatives(const UnitVectorChain& chain_1,
                                            const UnitVectorChain& chain_2,
                                            const ReferenceTriad& reference_1,
                                            const ReferenceTriad& reference_2,
                                            TangentPair& gradient, TangentPairHessian* hessian);

}  // namespace wiresim
