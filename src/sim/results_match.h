// A results file against the job it names: `wiresim render` reloads the job for what the file
// does not hold (bodies, robot, cameras) and draws the file's cables on the job's meshes, so the
// two must still belong together. A job edited after the run would otherwise be drawn with the
// old results: wrong frames, or arrays indexed past their end.
#pragma once

#include "job/job.h"
#include "sim/results_json.h"

namespace wiresim {

// Checks that `job` is the job `results` was computed from, as far as the results depend on it:
// the cables (count, names, radius, length, element count, node arc lengths, attachments with
// their names, arc lengths, links and kind), the angle unit, the robot's joint count and its
// trajectory (every step's joint values are the job's at the step's time), and the bodies the
// contact results and the clamp warnings name (they exist and the cable may touch them; contact
// Gauss point indices within the cable's rule). Throws ResultsError naming the results file, the
// location in it and what differs; `results` as returned by read_results().
void check_results_match_job(const ResultsFile& results, const Job& job);

}  // namespace wiresim
