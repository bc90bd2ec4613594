// e1, the Euler column past its buckling load (verify/case_e1.cc), for `wiresim verify` and the
// tests.
#pragma once

#include <Eigen/Core>

namespace wiresim {

struct ColumnRow {
  double factor = 0.0;  // P / P_E, P_E = pi^2 EI / (4 L^2)
  int elements = 0;
  bool converged = false;
  int newton_iterations = 0;
  int followed_paths = 0;  // load steps taken along the path (solver/newton_path.cc)
  // The first of the load steps whose Newton iterations met an indefinite tangent (1-based, 0:
  // none), as the loads it spans, in P_E.
  int first_indefinite_step = 0;
  double indefinite_from = 0.0;
  double indefinite_to = 0.0;
  // The bifurcation the path crossed, in P_E (NaN: none).
  double critical_from = 0.0;
  double critical_to = 0.0;
  int negative_eigenvalues = -1;                                // of the final state
  Eigen::Vector2d tip_m = Eigen::Vector2d::Zero();              // along the axis, across
  Eigen::Vector2d reference_tip_m = Eigen::Vector2d::Zero();    // extensible, imperfect
  Eigen::Vector2d closed_form_tip_m = Eigen::Vector2d::Zero();  // inextensible, perfect
  double reference_refinement_change_m = 0.0;                   // |tip(4000 RK4 steps) - tip(8000)|
};

// A column L = 1, EI = 1, EA = 1e6 clamped at the origin along +x, compressed by a dead tip force
// P = factor P_E with a lateral imperfection of 1e-6 P along +y, ramped in the job's default five
// load steps with the run's default solver settings.
ColumnRow run_column(double factor, int elements);

}  // namespace wiresim
