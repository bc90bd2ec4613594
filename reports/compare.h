// Two runs of a job side by side (`wiresim compare`, and the baseline section of report.html):
// which inputs differ, key by key; which limit verdicts flipped; which results got better or
// worse beyond a tolerance; and, as information only, how the solver's effort moved.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "reports/limit_checks.h"
#include "reports/metrics.h"
#include "sim/run.h"

namespace wiresim::reports {

struct CompareOptions {
  double tolerance = 1e-6;     // relative change a result may move and count as unchanged
  bool allow_missing = false;  // a cable in one run only is listed instead of an error
};

// A run that cannot be compared: a file missing, unreadable, corrupt or hand-edited into
// something else, cables that do not match, a bad tolerance. what() names the file (and key
// path) and what is wrong. `wiresim compare` exits 2 for it.
class CompareError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One key of the two validated jobs (job.json) that differs. Values as JSON text, "(absent)"
// when one job has no such key; units are each job's unit of the value ("" for none).
struct InputDifference {
  std::string key_path;  // as the loader's messages write it: "cables[0].attachments[1].s"
  std::string old_value;
  std::string new_value;
  std::string old_unit;
  std::string new_unit;
};

// Where a quantity is worst over the motion (report.json cables[].worst).
struct WorstValue {
  double value = 0.0;  // +infinity: a bend radius of a straight cable
  int step = -1;
  double time_s = 0.0;
  std::optional<double> s_m;  // unknown in reports written before `worst` existed
  std::string where;
};

// A limit check whose verdict differs. A check of one run only has no status on the other side.
struct VerdictChange {
  std::string cable;
  std::string limit;
  std::optional<CheckStatus> old_status;
  std::optional<CheckStatus> new_status;
  std::string new_description;  // the new run's check line (describe), or the old one's if gone
  bool worse = false;           // a pass lost, a verdict lost, or a new check that does not pass
  bool better = false;
};

// The extremes of a guide, ring or retraction device over the motion that compare compares
// (report.json "sliding"; `member` unused). Stroke and pull only for retraction devices.
inline constexpr std::array<QuantityInfo, 5> kSlidingQuantities = {{
    {"max_abs_slip", "m", false, nullptr},
    {"max_normal_force", "N", false, nullptr},
    {"min_stroke", "m", true, nullptr},
    {"max_stroke", "m", false, nullptr},
    {"max_pull", "N", false, nullptr},
}};

// A result (an envelope over the motion) that moved by more than the tolerance.
struct ResultChange {
  std::string cable;
  std::string attachment;  // a sliding attachment's extreme (kSlidingQuantities); else empty
  const QuantityInfo* quantity = nullptr;
  WorstValue old_worst;
  WorstValue new_worst;
  double relative = 0.0;  // (new - old) / |old|; +-infinity from 0 or to or from infinity
  bool worse = false;     // in the unsafe direction of the quantity; otherwise better
};

// A solver statistic that moved: information, never worse.
struct SolverChange {
  std::string quantity;  // "iterations per motion step", "cutbacks", ...
  std::string unit;
  double old_value = 0.0;
  double new_value = 0.0;
};

// The old run's curves, for plots that overlay both runs.
struct BaselineCable {
  std::string name;
  // Per motion step: time and the value of each of kQuantities (NaN where absent).
  std::vector<std::pair<double, std::array<double, kQuantities.size()>>> steps;
  // Along the cable at its largest-stress step (empty without one): (s, value) per section.
  int worst_stress_step = -1;
  double worst_stress_time_s = 0.0;
  std::vector<std::pair<double, double>> stress_Pa;
  std::vector<std::pair<double, double>> curvature_1_m;
  std::vector<std::pair<double, double>> contact_N_m;
  // Per motion step: time and the end-to-end twist (report.json end_to_end_twist; empty for
  // reports from before the rod with torsion).
  std::vector<std::pair<double, double>> end_to_end_twist_rad;
  // Along the cable at its largest-|twist rate| step (-1 without one): (s, twist angle).
  int worst_twist_step = -1;
  double worst_twist_time_s = 0.0;
  std::vector<std::pair<double, double>> twist_angle_rad;
};

struct RunComparison {
  std::filesystem::path old_dir;
  std::filesystem::path new_dir;
  double tolerance = 0.0;
  // Why the inputs were not compared (a run from before job.json); empty when they were.
  std::string inputs_not_compared;
  std::vector<InputDifference> inputs;
  std::vector<std::string> only_in_old;  // cable names (with allow_missing)
  std::vector<std::string> only_in_new;
  std::string old_status;  // "ok" / "failed" (results.json summary.status)
  std::string new_status;
  std::string new_failure;
  std::vector<VerdictChange> verdicts;
  std::vector<ResultChange> results;
  std::vector<SolverChange> solver;
  std::vector<BaselineCable> old_cables;

  // A pass became a fail (or not evaluated), the run now fails, or a result got worse.
  [[nodiscard]] bool worse() const;
  // Any difference in inputs, cables, verdicts or results (solver information aside).
  [[nodiscard]] bool changed() const;
  [[nodiscard]] const BaselineCable* old_cable(const std::string& name) const;
};

// Reads job.json, results.json and report.json of both output directories and compares them.
// Throws CompareError (never another exception) when one cannot be compared, including a
// tolerance that is not finite and >= 0 and, without allow_missing, a cable in one run only.
// A run without job.json (written before it existed) is compared on its results alone.
[[nodiscard]] RunComparison compare_runs(const std::filesystem::path& old_dir,
                                         const std::filesystem::path& new_dir,
                                         const CompareOptions& options);

// The comparison for people, one line each, in this order: verdicts that flipped (worse ones
// first), the run's status, results WORSE then BETTER (with units and where the worst value
// is), cables in one run only, the inputs that differ, solver statistics (information), and
// a last line: "no change ..." or how many got worse and better.
[[nodiscard]] std::vector<std::string> describe(const RunComparison& comparison);

}  // namespace wiresim::reports
