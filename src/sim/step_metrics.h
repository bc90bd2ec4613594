// The worst values of one cable at one step: what steps.csv and the run summary show.
#pragma once

#include <limits>
#include <string>

#include "sim/step_result.h"

namespace wiresim {

struct CableStepWorst {
  double max_stress_Pa = 0.0;
  double min_bend_radius_m = std::numeric_limits<double>::infinity();
  double max_axial_strain = 0.0;  // |strain|
  double max_contact_line_force_N_m = 0.0;
  std::string max_contact_body;  // empty without contact
  double max_clamp_force_N = 0.0;
  double max_penetration_m = 0.0;  // max -gap over contact points, >= 0
};

[[nodiscard]] CableStepWorst worst_of(const CableStepResult& cable);

}  // namespace wiresim
