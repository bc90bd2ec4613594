#include "reports/metrics.h"

#include <algorithm>
#include <cmath>

#include "job/cable_mesh.h"

namespace wiresim::reports {

std::vector<CableMetrics> compute_metrics(const Job& job, const RunResult& result) {
  std::vector<CableMetrics> out(job.cables.size());
  std::vector<std::vector<double>> node_s;
  for (size_t c = 0; c < job.cables.size(); ++c) {
    out[c].cable = job.cables[c].name;
    node_s.push_back(cable_node_s(job.cables[c]));
  }
  for (const StepResult& step : result.steps) {
    if (step.phase != Phase::kMotion) continue;
    for (size_t c = 0; c < job.cables.size() && c < step.cables.size(); ++c) {
      out[c].steps.push_back(cable_step_metrics(job.cables[c], step, step.cables[c], node_s[c]));
    }
  }
  return out;
}

const CableStepMetrics* worst_step(const CableMetrics& cable, StepQuantity quantity, bool minimum) {
  const CableStepMetrics* worst = nullptr;
  for (const CableStepMetrics& step : cable.steps) {
    const double value = (step.*quantity).value;
    if (std::isnan(value)) continue;
    const double so_far = worst == nullptr ? 0.0 : ((*worst).*quantity).value;
    if (worst == nullptr || (minimum ? value < so_far : value > so_far)) worst = &step;
  }
  return worst;
}

const CableStepMetrics* first_nan(const CableMetrics& cable, StepQuantity quantity) {
  for (const CableStepMetrics& step : cable.steps) {
    if (std::isnan((step.*quantity).value)) return &step;
  }
  return nullptr;
}

}  // namespace wiresim::reports
