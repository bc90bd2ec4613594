// The worst values of one cable at one step, and where along the cable they are: the one
// computation behind steps.csv, the run summary, the report and the frames' key steps.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "job/job.h"
#include "sim/step_result.h"

namespace wiresim {

// One quantity at one step: its worst value along the cable and where.
struct WorstPoint {
  double value = 0.0;
  double s_m = 0.0;  // arc length along the cable
  // Contact: the body. Clamp: the attachment. Along the cable: the attachment within half an
  // element, else the span between two ("upper_arm - forearm", "start"/"end" past the last).
  std::string where;
};

// The quantities of one cable at one step. A NaN anywhere along the cable wins and stays: a
// value that cannot be judged must not hide behind its neighbours.
struct CableStepMetrics {
  int step = 0;  // StepResult::index
  double time_s = 0.0;
  WorstPoint max_stress_Pa;
  WorstPoint max_axial_stress_Pa;
  WorstPoint max_bending_stress_Pa;
  WorstPoint max_strain;         // |axial strain|
  WorstPoint min_bend_radius_m;  // value = +infinity when straight everywhere
  WorstPoint max_contact_force_N_m;
  WorstPoint max_clamp_force_N;
  WorstPoint max_clamp_moment_Nm;
  WorstPoint max_tautness;  // chord / cable length of the tautest attachment span
  // Torsion (0 for the torsion-free model). The torque is the one the cable carries, along it;
  // an attachment's share is in max_clamp_moment (the reaction moment includes the torque).
  WorstPoint max_shear_stress_Pa;   // torsional shear stress at the surface
  WorstPoint max_twist_rate_radpm;  // |kappa_3|
  WorstPoint max_torque_Nm;         // |torsional moment|
  // Twist angle at the last attachment minus at the first: how far the motion wound the cable
  // between its ends, rad (0 with fewer than two attachments).
  double end_to_end_twist_rad = 0.0;
  double max_penetration_m = 0.0;  // max -gap over the contact points, >= 0
  // Contact, independent of solver settings once the augmented Lagrangian holds the tolerance:
  // the deepest penetration (as max_penetration_m, with where: the body), the smallest clearance
  // of the cable's surface to any body (m, negative inside; +infinity without contact bodies)
  // and the largest total contact force on one body (N, the integral of the line force).
  WorstPoint max_penetration;
  WorstPoint min_clearance_m;
  WorstPoint max_body_force_N;
  // The smallest clearance of the cable's surface to another cable's or to a part of itself
  // (StepResult::cable_clearances; negative: overlap); s_m is on this cable, where names the
  // other cable and its s ("tether at s = 0.800 m", "itself at s = ..."). +infinity when the
  // step holds none (one cable that does not come back near itself).
  WorstPoint min_cable_clearance_m;
  // Per body: total contact force (the integral of the line force along the cable, N), largest
  // line force (N/m) and clearance (m), by body name.
  std::vector<std::pair<std::string, double>> contact_force_per_body_N;
  std::vector<std::pair<std::string, double>> max_line_force_per_body_N_m;
  std::vector<std::pair<std::string, double>> clearance_per_body_m;
  int iterations = 0;
  int cutbacks = 0;
  bool unstable = false;
};

// The metrics of `cable` (the result of `spec` at `step`). `node_s` is cable_node_s(spec).
[[nodiscard]] CableStepMetrics cable_step_metrics(const CableSpec& spec, const StepResult& step,
                                                  const CableStepResult& cable,
                                                  const std::vector<double>& node_s);

}  // namespace wiresim
