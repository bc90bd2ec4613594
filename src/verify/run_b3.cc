// B3 contact patch test (thesis 5.4.1): a beam on a plane under a uniform line load.
#include <algorithm>
#include <cmath>

#include "beam/dof_layout.h"
#include "contact/penalty_contact.h"
#include "contact/plane.h"
#include "solver/cable_system.h"
#include "solver/newton.h"
#include "verify/contact_cases.h"

namespace wiresim {

B3Row run_b3(int gauss_points, int elements) {
  constexpr double kLength = 1000.0;
  constexpr double kRadius = 10.0;
  constexpr double kPressure = 1.0;  // N/m, along -y
  constexpr double kPenalty = 1.0e6;
  const CableModel model(Section::circular(1.0e9, kRadius), kLength, elements);
  CableSystem system(model);
  Loads loads;
  loads.line_loads.push_back({[](double) { return Vec3(0.0, -kPressure, 0.0); }});
  system.set_loads(loads, 1.0);

  // The plane's surface touches the unloaded beam: y = -R, solid below.
  Plane floor(Vec3(0.0, -kRadius, 0.0), Vec3::UnitY());
  ContactSettings settings;
  settings.penalty_N_m2 = kPenalty;
  settings.gauss_points = gauss_points;
  settings.cable_radius_m = kRadius;
  PenaltyContact contact(model.node_arc_lengths(), settings);
  contact.set_bodies({&floor});
  system.set_contact(&contact);

  // Rigid motions the frictionless plane leaves free: x and z translation (node 0) and the turn
  // about y (z of the last node). None of them is loaded, so the exact solution keeps them zero.
  Constraints constraints(model.nodes());
  constraints.fix_dof(0, local_position_dof(0), 0.0);
  constraints.fix_dof(0, local_position_dof(2), 0.0);
  constraints.fix_dof(elements, local_position_dof(2), 0.0);
  // Start half way into the exact penetration so every point is in contact and K is regular.
  const double exact_gap = -kPressure / kPenalty;
  Eigen::VectorXd u = model.straight_state(Vec3(0.0, 0.5 * exact_gap, 0.0), Vec3::UnitX());
  NewtonSolver newton(system, NewtonSettings{});
  const NewtonReport report = newton.solve(u, constraints);

  B3Row row;
  row.gauss_points = gauss_points;
  row.elements = elements;
  row.converged = report.converged();
  std::vector<ContactSample> samples;
  contact.collect_samples(u, samples);
  row.contact_points = static_cast<int>(samples.size());
  for (const ContactSample& sample : samples) {
    row.max_rel_gap_error =
        std::max(row.max_rel_gap_error, std::abs(sample.gap_m - exact_gap) / std::abs(exact_gap));
  }
  // A point that left contact has no gap sample but is an error all the same.
  if (row.contact_points != elements * gauss_points) row.max_rel_gap_error = 1.0;
  return row;
}

}  // namespace wiresim
