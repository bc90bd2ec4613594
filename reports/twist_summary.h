// The twist lines of the summary `wiresim run` prints per cable: the largest twist rate and
// torque over the motion with their step, time and place.
#pragma once

#include <cstddef>
#include <string>

#include "reports/documents.h"

namespace wiresim::reports {

// Two lines ("    max twist rate      229.2 deg/m (step 1, t = 0.500 s, s = 0.625 m, base - mid)"
// and "    max torque ..."), the rate in the job's angle unit per metre as its limit is written;
// "" for a cable with the torsion-free model (its zeros would only be noise) or without a
// converged motion step. `cable` indexes report.metrics and report.job.cables.
[[nodiscard]] std::string twist_summary(const Report& report, size_t cable);

}  // namespace wiresim::reports
