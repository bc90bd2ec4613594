// B2 3D line load and the large-deflection cantilever, exposed for the tests.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace wiresim {

struct B2Row {
  int elements = 0;
  int steps = 0;
  int newton_iterations = 0;
  bool converged = false;
  Eigen::Vector3d midpoint_m = Eigen::Vector3d::Zero();
  // Relative residual after each iteration of the step `history_step` (1-based).
  int history_step = 0;
  std::vector<double> residual_history;
  std::vector<double> increment_history;  // size of each update of that step
};

// One B2 run (thesis 4.4.2): L = 1000, square section L/R = 1000, E = 1, both ends clamped
// along e1, u_x free at s = L, line load f(s) = (fx, fp sin phi, fp cos phi), phi = 2 pi s / L,
// fx / EI = fp / (2 EI) = 3.6e-8, applied in `steps` equal load steps.
B2Row run_b2(int elements, int steps = 40, int history_step = 20);

struct CantileverRow {
  double load = 0.0;  // P L^2 / EI
  int elements = 0;
  int newton_iterations = 0;
  bool converged = false;
  Eigen::Vector3d tip_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d reference_tip_m = Eigen::Vector3d::Zero();
  double reference_refinement_change_m = 0.0;  // |tip(4000 RK4 steps) - tip(8000)|
};

// Cantilever L = 1, EI = 1, EA = 1e6, clamped at the origin along +x, dead tip force along -y.
CantileverRow run_cantilever(double load, int elements = 16);

}  // namespace wiresim
