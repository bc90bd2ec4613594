// What a design review asks of a run: per cable, the envelope of every quantity over the motion
// and, for the worst step of each, where along the cable and on which body it happens.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "job/job.h"
#include "sim/run.h"
#include "sim/step_metrics.h"

namespace wiresim::reports {

// The per-step quantities are the simulation's own (sim/step_metrics.h): steps.csv, the summary,
// the report and the frames all judge by the same numbers.
using wiresim::CableStepMetrics;
using wiresim::WorstPoint;

struct CableMetrics {
  std::string cable;
  std::vector<CableStepMetrics> steps;  // motion steps, in order
};

// Metrics of every cable over the motion steps of the result. Pure function of the data.
[[nodiscard]] std::vector<CableMetrics> compute_metrics(const Job& job, const RunResult& result);

// One quantity of CableStepMetrics, e.g. &CableStepMetrics::max_stress_Pa.
using StepQuantity = WorstPoint CableStepMetrics::*;

// The motion step where `quantity` is worst: the largest, or the smallest with `minimum`; the
// first of equal ones. A NaN value is never the worst (see has_nan). nullptr without steps.
[[nodiscard]] const CableStepMetrics* worst_step(const CableMetrics& cable, StepQuantity quantity,
                                                 bool minimum);

// The first step whose `quantity` is NaN, or nullptr: a value that cannot be judged.
[[nodiscard]] const CableStepMetrics* first_nan(const CableMetrics& cable, StepQuantity quantity);

// The quantities a run is judged by, with their report.json key, SI unit and direction.
struct QuantityInfo {
  const char* key;   // report.json cables[].steps[] and cables[].worst key
  const char* unit;  // "" for ratios
  bool minimum;      // smaller is worse (bend radius); otherwise larger is worse
  StepQuantity member;
};

// New quantities go at the end: the report's plots index this table.
inline constexpr std::array<QuantityInfo, 16> kQuantities = {{
    {"max_stress", "Pa", false, &CableStepMetrics::max_stress_Pa},
    {"max_axial_stress", "Pa", false, &CableStepMetrics::max_axial_stress_Pa},
    {"max_bending_stress", "Pa", false, &CableStepMetrics::max_bending_stress_Pa},
    {"max_strain", "", false, &CableStepMetrics::max_strain},
    {"min_bend_radius", "m", true, &CableStepMetrics::min_bend_radius_m},
    {"max_contact_force", "N/m", false, &CableStepMetrics::max_contact_force_N_m},
    {"max_clamp_force", "N", false, &CableStepMetrics::max_clamp_force_N},
    {"max_clamp_moment", "N m", false, &CableStepMetrics::max_clamp_moment_Nm},
    {"max_tautness", "", false, &CableStepMetrics::max_tautness},
    {"max_shear_stress", "Pa", false, &CableStepMetrics::max_shear_stress_Pa},
    {"max_twist_rate", "rad/m", false, &CableStepMetrics::max_twist_rate_radpm},
    {"max_torque", "N m", false, &CableStepMetrics::max_torque_Nm},
    {"max_penetration", "m", false, &CableStepMetrics::max_penetration},
    {"min_clearance", "m", true, &CableStepMetrics::min_clearance_m},
    {"max_body_force", "N", false, &CableStepMetrics::max_body_force_N},
    {"min_cable_clearance", "m", true, &CableStepMetrics::min_cable_clearance_m},
}};

}  // namespace wiresim::reports
