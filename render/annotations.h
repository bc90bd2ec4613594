// What the frames say about the limits: the run's limit checks (reports/limit_checks.h, the
// report's own verdicts) and, per frame, a callout at each violated limit's worst point and at
// the frame's worst value of the coloured field.
#pragma once

#include <vector>

#include "job/job.h"
#include "render/scene.h"
#include "reports/limit_checks.h"
#include "sim/results_json.h"

namespace wiresim::render {

// The checks of results as the report makes them. job: results_job(results).
[[nodiscard]] std::vector<reports::LimitCheck> result_checks(const ResultsFile& results,
                                                             const Job& job);

// The worst point of the coloured field (job.render.field) at one step.
struct FieldWorst {
  int cable = -1;  // -1: no cable
  double s_m = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  std::vector<std::string> lines;  // value (physical, with unit), limit, utilisation, s, where
  double utilisation = 0.0;        // value / limit; 0 without a limit
};

// The cable whose field is worst at step (relative to its limit when every cable has one, else
// by value), and where. node_s: per cable, its mesh (ResultsCable::node_s_m).
[[nodiscard]] FieldWorst field_worst(const Job& job, const std::vector<std::vector<double>>& node_s,
                                     const StepResult& step);

// The callouts of one frame: each failed check at its cable's point at the check's arc length
// (its worst point, followed through the motion: the worst step's place on every frame), and
// the frame's field worst. cable_index: the results' cable of each check, by name.
[[nodiscard]] std::vector<Callout> step_callouts(const Job& job,
                                                 const std::vector<reports::LimitCheck>& checks,
                                                 const std::vector<std::vector<double>>& node_s,
                                                 const StepResult& step);

}  // namespace wiresim::render
