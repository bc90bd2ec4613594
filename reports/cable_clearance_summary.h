// Cable-cable clearance over the motion, per pair of cables (and per cable with itself): the
// summary lines `wiresim run` prints, with a warning for every pair that overlaps, and the table
// of report.md and report.html. wiresim solves each cable alone, so cables that overlap pass
// through each other: these lines say where.
#pragma once

#include <string>
#include <vector>

#include "reports/documents.h"

namespace wiresim::reports {

// The smallest clearance of one pair over the converged motion steps: the step's entry, the step
// and its time (the first of equal ones).
struct PairClearance {
  CableClearance worst;
  int step = -1;
  double time_s = 0.0;
  [[nodiscard]] bool self() const { return worst.cable_a == worst.cable_b; }
};

// Every pair the motion steps report, in the order of StepResult::cable_clearances (job order).
[[nodiscard]] std::vector<PairClearance> worst_cable_clearances(const RunResult& result);

// "  cable-cable clearance over the motion:" and one line per pair
// ("    'hose' - 'tether'   12.3 mm (step 40, t = 2.000 s, s = 1.200 m on 'hose', s = 0.800 m on
// 'tether')"), then a warning line per pair that overlaps; "" when no step has an entry (one
// cable that never comes back near itself).
[[nodiscard]] std::string cable_clearance_summary(const Report& report);

// One sentence per pair that overlaps at some motion step: which cables, how deep, when and where.
[[nodiscard]] std::vector<std::string> cable_overlap_warnings(const Report& report);

// The pairs as a Markdown table (pair, min clearance in mm, step, t, s on each); "" without any.
[[nodiscard]] std::string cable_clearance_markdown(const Report& report);
// The same as an HTML section for report.html; "" without any pair.
[[nodiscard]] std::string cable_clearance_html(const Report& report);

}  // namespace wiresim::reports
