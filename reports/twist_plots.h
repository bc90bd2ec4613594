// The report's plots of the cable's twist (the rod with torsion): over the motion and along the
// cable. Angles in the job's angle unit, as its limits and joints are written.
#pragma once

#include <cstddef>
#include <string>

#include "job/job.h"
#include "reports/compare.h"
#include "reports/metrics.h"
#include "sim/run.h"

namespace wiresim::reports {

// Over the motion: the largest |twist rate| and |torque| (with their limits and the baseline's
// curves when `old` is given) and the end-to-end twist between the first and last attachment.
// "" for a cable with the torsion-free model (it has no twist). `cable` indexes job.cables.
[[nodiscard]] std::string twist_over_motion_html(const Job& job, size_t cable,
                                                 const CableMetrics& metrics,
                                                 const BaselineCable* old);

// The twist angle along the cable at the step of its largest |twist rate|, with a heading, and
// the baseline's dashed at its own such step when `old` is given; "" for the torsion-free model
// or without a motion step.
[[nodiscard]] std::string twist_along_cable_html(const Job& job, size_t cable,
                                                 const CableMetrics& metrics,
                                                 const RunResult& result, const BaselineCable* old);

}  // namespace wiresim::reports
