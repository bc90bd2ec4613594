// Critical points the solve passed: the first step whose Newton iterations met an indefinite
// tangent (a negative pivot of the band LDL^T before any stabilising shift), and every
// bifurcation the path following crossed and switched at (solver/newton_path.cc). The lines of
// `wiresim run`'s summary, report.md and report.html.
#pragma once

#include <string>
#include <vector>

#include "job/job.h"
#include "sim/run.h"

namespace wiresim::reports {

struct CriticalPoint {
  int step = -1;
  Phase phase = Phase::kWeight;
  double time_s = 0.0;
  double progress = 0.0;  // the step's phase progress (the load factor in the weight phase)
  int cable = -1;         // index in the job
  // Bifurcation: between these path parameters (load factor, or time in the motion); NaN for
  // the first indefinite tangent.
  double from = 0.0;
  double to = 0.0;
};

// The first step with an indefinite tangent (step -1: none) and the bifurcations in step order.
struct CriticalPoints {
  CriticalPoint first_indefinite;
  std::vector<CriticalPoint> bifurcations;
};
[[nodiscard]] CriticalPoints critical_points(const RunResult& result);

// One sentence, "" when the tangent was positive definite throughout: "the tangent first had a
// negative eigenvalue at step 4 (weight, load 80 %, cable 'column'); cable 'column' buckled at a
// bifurcation between load 60.0 % and 70.0 % (step 4) and went on along the branch its loads
// lean to".
[[nodiscard]] std::string describe_critical_points(const RunResult& result, const Job& job);

}  // namespace wiresim::reports
