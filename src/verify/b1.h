// B1 pure bending, exposed for the tests that assert its numbers.
#pragma once

#include <array>

namespace wiresim {

struct B1Row {
  int slenderness = 0;  // L/R, R the side of the square section
  int elements = 0;
  double l2_error = 0.0;                  // the default element (minimally constrained strains)
  double l2_error_standard_strain = 0.0;  // the thesis element, which locks when slender
  int newton_iterations = 0;
  bool converged = false;
};

// One B1 run: L = 1000, E = 1, square section of side L / slenderness, 10 load steps, for both
// axial strain variants.
B1Row run_b1(int slenderness, int elements);

double b1_observed_order(double coarse_error, double fine_error, int refinement_factor);

struct B1Bounds {
  std::array<int, 4> slenderness{10, 100, 1000, 10000};
  double minimum_order = 3.8;  // issue #2: order for L/R = 10 between 2 and 16 elements
};
const B1Bounds& b1_bounds();

// Acceptance bound on the relative L2 error of one row.
double b1_error_bound(int slenderness, int elements);

}  // namespace wiresim
