#include "sim/cable_clearances.h"

#include <algorithm>

#include "contact/cable_proximity.h"

namespace wiresim {

double self_clearance_reported_below_m(const CableSpec& cable) {
  return std::max(2.0 * cable.radius_m, cable.limits.min_cable_clearance_m.value_or(0.0));
}

std::vector<CableClearance> cable_clearances(const Job& job,
                                             const std::vector<std::vector<double>>& node_s,
                                             const std::vector<CableStepResult>& cables) {
  std::vector<TubeCentreline> lines;
  lines.reserve(cables.size());
  for (size_t c = 0; c < cables.size(); ++c) {
    lines.push_back({cables[c].nodes_W, cables[c].tangents_W, node_s[c], job.cables[c].radius_m,
                     self_clearance_reported_below_m(job.cables[c])});
  }
  std::vector<CableClearance> out;
  for (const TubeProximity& p : tube_proximities(lines)) {
    out.push_back(
        {job.cables[p.cable_a].name, job.cables[p.cable_b].name, p.clearance_m, p.s_a_m, p.s_b_m});
  }
  return out;
}

}  // namespace wiresim
