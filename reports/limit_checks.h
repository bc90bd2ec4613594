// The job's limits checked against the metrics: one pass/fail line per limit and cable.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "job/job.h"
#include "reports/metrics.h"

namespace wiresim::reports {

struct LimitCheck {
  std::string cable;
  std::string limit;      // "min_bend_radius", "max_stress", ...
  std::string unit;       // of limit_value and worst_value, SI
  double limit_value = 0.0;
  double worst_value = 0.0;
  // Distance to the limit on the safe side, relative to it: (limit - worst) / limit for a
  // maximum, (worst - limit) / limit for a minimum. Negative = violated.
  double margin = 0.0;
  bool passed = true;
  int step = -1;          // the worst step (StepResult::index), -1 without motion steps
  double time_s = 0.0;
  double s_m = 0.0;       // where along the cable
  std::string where;      // body or attachment, when it applies
};

// Every limit set for every cable (job-wide limits with the cable's overrides), in the order
// min_bend_radius, max_stress, max_strain, max_contact_force, max_clamp_force, max_tautness.
[[nodiscard]] std::vector<LimitCheck> check_limits(const Job& job,
                                                   const std::vector<CableMetrics>& metrics);

[[nodiscard]] bool all_passed(const std::vector<LimitCheck>& checks);

// The cable's minimum bend radius limit in metres ("10d" converted with its diameter), if set.
[[nodiscard]] std::optional<double> min_bend_radius_limit_m(const CableSpec& cable);

}  // namespace wiresim::reports
