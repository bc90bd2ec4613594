// The cable-cable clearances of a converged step (StepResult::cable_clearances): every pair of
// cables and each cable's approaches to itself, from the converged centre lines.
#pragma once

#include <vector>

#include "job/job.h"
#include "sim/step_result.h"

namespace wiresim {

// The clearances of `cables` (one per cable of the job, in its order), whose nodes lie at the
// reference arc lengths node_s[c] (cable_node_s()). A cable's approaches to itself are reported
// where their clearance is below the larger of its diameter and its min_cable_clearance limit:
// farther apart, a cable coming back near itself is not a finding. Deterministic.
[[nodiscard]] std::vector<CableClearance> cable_clearances(
    const Job& job, const std::vector<std::vector<double>>& node_s,
    const std::vector<CableStepResult>& cables);

// The distance below which a cable's approach to itself is reported (see above), m.
[[nodiscard]] double self_clearance_reported_below_m(const CableSpec& cable);

}  // namespace wiresim
