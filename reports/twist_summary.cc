#include "reports/twist_summary.h"

#include <numbers>

#include <fmt/format.h>

namespace wiresim::reports {

std::string twist_summary(const Report& report, size_t cable) {
  if (cable >= report.metrics.size() || cable >= report.job.cables.size() ||
      report.job.cables[cable].model == CableModelKind::kTorsionFree) {
    return "";
  }
  const CableMetrics& m = report.metrics[cable];
  const double per_rad = report.job.angles_in_degrees ? 180.0 / std::numbers::pi : 1.0;
  const char* unit = report.job.angles_in_degrees ? "deg/m" : "rad/m";
  std::string out;
  if (const CableStepMetrics* rate =
          worst_step(m, &CableStepMetrics::max_twist_rate_radpm, false)) {
    const WorstPoint& w = rate->max_twist_rate_radpm;
    out +=
        fmt::format("    max twist rate      {:.4g} {} (step {}, t = {:.3f} s, s = {:.3f} m, {})\n",
                    w.value * per_rad, unit, rate->step, rate->time_s, w.s_m, w.where);
  }
  if (const CableStepMetrics* torque = worst_step(m, &CableStepMetrics::max_torque_Nm, false)) {
    const WorstPoint& w = torque->max_torque_Nm;
    out += fmt::format(
        "    max torque          {:.4g} N m (step {}, t = {:.3f} s, s = {:.3f} m, {})\n", w.value,
        torque->step, torque->time_s, w.s_m, w.where);
  }
  return out;
}

}  // namespace wiresim::reports
