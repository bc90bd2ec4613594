// The job's limits checked against the metrics: one verdict per limit and cable. A verdict is
// passed or failed only where it was judged over the whole motion; anything else is "not
// evaluated" with the reason, so a run that could not be judged never reads as a pass.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "job/job.h"
#include "reports/metrics.h"
#include "sim/run.h"

namespace wiresim::reports {

enum class CheckStatus { kPassed, kFailed, kNotEvaluated };

// "passed", "failed", "not_evaluated" (report.json); for people: "pass", "FAIL", "not evaluated".
[[nodiscard]] const char* status_key(CheckStatus status);
[[nodiscard]] const char* status_label(CheckStatus status);

struct LimitCheck {
  std::string cable;
  std::string limit;  // "min_bend_radius", "max_stress", ...
  std::string unit;   // of limit_value and worst_value, SI
  double limit_value = 0.0;
  // The worst value over the converged motion steps; NaN when there is none. For a check that
  // is not evaluated it is information about the part that converged, not a verdict.
  double worst_value = 0.0;
  // Distance to the limit on the safe side, relative to it: (limit - worst) / limit for a
  // maximum, (worst - limit) / limit for a minimum. Negative = violated; NaN without a value.
  double margin = 0.0;
  CheckStatus status = CheckStatus::kNotEvaluated;
  std::string reason;  // not evaluated: why, as a sentence fragment; else empty
  int step = -1;       // the worst step (StepResult::index), -1 without converged motion steps
  double time_s = 0.0;
  double s_m = 0.0;   // where along the cable
  std::string where;  // body or attachment, when it applies
  // How sentences show the values (the JSON keeps SI): the unit the job file writes this limit
  // in and the factor from SI to it, e.g. deg/m for a twist rate in a job in degrees.
  std::string display_unit;  // empty: unit
  double display_scale = 1.0;
  // Checks that judge events (stroke): what happened, as a sentence for the terminal and the
  // tables ("device 'x' at the end of its stroke (max, 0.5 m) from t = ... to ..."); else empty.
  std::string note;

  [[nodiscard]] bool passed() const { return status == CheckStatus::kPassed; }
  [[nodiscard]] bool is_minimum() const { return limit.rfind("min_", 0) == 0; }
};

// Every limit set for every cable (job-wide limits with the cable's overrides), in the order
// min_bend_radius, max_stress (the combined von Mises stress), max_strain, max_contact_force,
// max_clamp_force, max_tautness, max_twist_rate, max_torque. The twist limits of a cable with
// the torsion-free model are not evaluated (it computes no twist).
// Then per cable max_slip (the largest |slip| of its guides and rings; not evaluated without
// any) and, always, one "stroke" check per retraction device (where: its name): failed when a
// motion step holds the device at an end of its stroke (a stop), the first such step and time;
// worst_value the stroke nearest an end (at the first stop: the stroke there), limit_value that
// end, margin the distance to it relative to the stroke's length (max - min).
// A check is failed when a converged motion step violates it (also in a run that stopped
// early); passed only when the run finished (result.summary.ok) and no step violates it; not
// evaluated otherwise: no converged motion step, a NaN value, or a run that stopped before the
// end of the motion.
[[nodiscard]] std::vector<LimitCheck> check_limits(const Job& job,
                                                   const std::vector<CableMetrics>& metrics,
                                                   const RunResult& result);

[[nodiscard]] bool all_passed(const std::vector<LimitCheck>& checks);

struct CheckCounts {
  int passed = 0;
  int failed = 0;
  int not_evaluated = 0;
  [[nodiscard]] int total() const { return passed + failed + not_evaluated; }
};

[[nodiscard]] CheckCounts count_checks(const std::vector<LimitCheck>& checks);

// "2 of 2 limit checks passed", "1 of 3 limit checks passed, 1 failed, 1 not evaluated",
// "no limits are set".
[[nodiscard]] std::string describe(const CheckCounts& counts);

// The cable's minimum bend radius limit in metres ("10d" converted with its diameter), if set.
[[nodiscard]] std::optional<double> min_bend_radius_limit_m(const CableSpec& cable);

}  // namespace wiresim::reports
