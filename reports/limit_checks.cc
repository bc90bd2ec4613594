#include "reports/limit_checks.h"

#include <cmath>
#include <limits>
#include <optional>

namespace wiresim::reports {
namespace {

using Field = WorstPoint CableStepMetrics::*;

// The step where field is worst (largest, or smallest for a minimum).
LimitCheck check(const CableMetrics& cable, const std::string& name, const std::string& unit,
                 double limit, Field field, bool is_minimum) {
  LimitCheck c;
  c.cable = cable.cable;
  c.limit = name;
  c.unit = unit;
  c.limit_value = limit;
  c.worst_value = is_minimum ? std::numeric_limits<double>::infinity() : 0.0;
  for (const CableStepMetrics& step : cable.steps) {
    const WorstPoint& w = step.*field;
    const bool worse = is_minimum ? w.value < c.worst_value : w.value > c.worst_value;
    if (c.step >= 0 && !worse) continue;
    c.worst_value = w.value;
    c.step = step.step;
    c.time_s = step.time_s;
    c.s_m = w.s_m;
    c.where = w.where;
  }
  if (is_minimum) {
    c.margin = std::isfinite(c.worst_value) ? (c.worst_value - limit) / limit : 1.0;
    c.passed = !(c.worst_value < limit);
  } else {
    c.margin = (limit - c.worst_value) / limit;
    c.passed = !(c.worst_value > limit);
  }
  return c;
}

}  // namespace

std::vector<LimitCheck> check_limits(const Job& job, const std::vector<CableMetrics>& metrics) {
  std::vector<LimitCheck> out;
  for (size_t i = 0; i < job.cables.size() && i < metrics.size(); ++i) {
    const LimitsSpec& l = job.cables[i].limits;
    const CableMetrics& m = metrics[i];
    if (const std::optional<double> radius = min_bend_radius_limit_m(job.cables[i])) {
      out.push_back(check(m, "min_bend_radius", "m", *radius, &CableStepMetrics::min_bend_radius_m, true));
    }
    if (l.max_stress_Pa) {
      out.push_back(check(m, "max_stress", "Pa", *l.max_stress_Pa, &CableStepMetrics::max_stress_Pa, false));
    }
    if (l.max_strain) {
      out.push_back(check(m, "max_strain", "", *l.max_strain, &CableStepMetrics::max_strain, false));
    }
    if (l.max_contact_force_N_m) {
      out.push_back(check(m, "max_contact_force", "N/m", *l.max_contact_force_N_m,
                          &CableStepMetrics::max_contact_force_N_m, false));
    }
    if (l.max_clamp_force_N) {
      out.push_back(check(m, "max_clamp_force", "N", *l.max_clamp_force_N,
                          &CableStepMetrics::max_clamp_force_N, false));
    }
    if (l.max_tautness) {
      out.push_back(check(m, "max_tautness", "", *l.max_tautness, &CableStepMetrics::max_tautness, false));
    }
  }
  return out;
}

std::optional<double> min_bend_radius_limit_m(const CableSpec& cable) {
  if (cable.limits.min_bend_radius_m) return cable.limits.min_bend_radius_m;
  if (cable.limits.min_bend_radius_diameters) {
    return *cable.limits.min_bend_radius_diameters * 2.0 * cable.radius_m;
  }
  return std::nullopt;
}

bool all_passed(const std::vector<LimitCheck>& checks) {
  for (const LimitCheck& c : checks) {
    if (!c.passed) return false;
  }
  return true;
}

}  // namespace wiresim::reports
