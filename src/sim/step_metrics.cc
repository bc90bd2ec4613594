#include "sim/step_metrics.h"

#include <algorithm>
#include <cmath>

namespace wiresim {

CableStepWorst worst_of(const CableStepResult& cable) {
  CableStepWorst w;
  for (const SectionSample& s : cable.sections) {
    w.max_stress_Pa = std::max(w.max_stress_Pa, s.stress_max_Pa);
    w.min_bend_radius_m = std::min(w.min_bend_radius_m, s.bend_radius_m);
    w.max_axial_strain = std::max(w.max_axial_strain, std::abs(s.axial_strain));
  }
  for (const ContactResult& c : cable.contact) {
    if (c.line_force_N_m > w.max_contact_line_force_N_m) {
      w.max_contact_line_force_N_m = c.line_force_N_m;
      w.max_contact_body = c.body;
    }
    w.max_penetration_m = std::max(w.max_penetration_m, -c.gap_m);
  }
  for (const ReactionResult& r : cable.reactions) {
    w.max_clamp_force_N = std::max(w.max_clamp_force_N, r.force_N.norm());
  }
  return w;
}

}  // namespace wiresim
