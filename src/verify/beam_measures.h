// Measures of a computed cable shape used by the verification cases.
#pragma once

#include <functional>

#include <Eigen/Core>

#include "solver/cable_model.h"

namespace wiresim {

// Centreline position at reference arc length s (m) of the state u.
Vec3 position_at(const CableModel& model, const Eigen::VectorXd& u, double s_m);

// Relative L2 error of the thesis (4.4.1):
//   (1 / u_max) * sqrt( (1/L) int_0^L |r_h(s) - r_ref(s)|^2 ds ),
// integrated with 10 Gauss points per element.
double relative_l2_error(const CableModel& model, const Eigen::VectorXd& u,
                         const std::function<Vec3(double s_m)>& reference, double u_max_m);

}  // namespace wiresim
