// The contact benchmarks of `wiresim verify` (B3, B4: thesis 5.4) and the mesh-vs-analytic-body
// comparison, as plain functions the tests call with their own parameters.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace wiresim {

// B3 patch test: a straight beam lying on a plane under a uniform line load p. Every contact
// Gauss point must have the gap -p / epsilon_c exactly.
struct B3Row {
  int gauss_points = 0;  // contact Gauss points per element
  int elements = 0;
  int contact_points = 0;          // Gauss points in contact at the solution
  double max_rel_gap_error = 0.0;  // max |g - (-p/eps)| / (p/eps)
  bool converged = false;
};
B3Row run_b3(int gauss_points, int elements = 10);

// B4: a beam twisted around a rigid cylinder into a helix (thesis 5.4.2, app. B). The far end
// moves once around the cylinder axis in `steps` steps while both end clamps turn to the helix
// tangent; the penalty is chosen so the helix is the exact solution.
struct B4Row {
  int elements = 0;
  int steps = 0;
  double l2_error = 0.0;  // relative L2 error vs the analytic helix
  int newton_iterations = 0;
  int cutbacks = 0;
  double max_penetration_error = 0.0;  // max |g - g0| / |g0| at the final state
  bool converged = false;
};
B4Row run_b4(int elements, int steps = 100, bool curvature_term = true);

// A cable pinned at both ends and draped by a line load over a cylinder lying across it, once
// with the analytic cylinder and once with a prism of `facets` sides inscribed in it. `difference`
// is the relative L2 distance between the two deformed centrelines (scale: the analytic
// displacement).
struct MeshRow {
  int facets = 0;
  double difference = 0.0;
  double contact_force_analytic_N = 0.0;
  double contact_force_mesh_N = 0.0;
  int newton_iterations_mesh = 0;
  bool converged = false;
};
MeshRow run_mesh_vs_cylinder(int facets);

// The same cable draped over a sphere instead. Its free-body balance is an invariant: the
// contact force of the sphere, the support reactions and the applied load sum to zero.
struct SphereRow {
  double contact_force_N = 0.0;  // |sum of contact forces on the cable|
  double reaction_sum_N = 0.0;   // |sum of support reaction forces|
  double load_N = 0.0;           // |applied line load integrated over the cable|
  double balance_error = 0.0;    // |contact + reactions + load| / |load|
  double max_penetration_m = 0.0;
  int newton_iterations = 0;
  bool converged = false;
};
SphereRow run_sphere_press();

}  // namespace wiresim
