// Guides, rings and retraction devices over the motion: per attachment its slip, normal force,
// stroke and pull at every motion step, their extremes and the stretches of time it spent at a
// stop (the end of a guide's travel, of a device's stroke). The summary, the limit checks, the
// report and `wiresim compare` all read these numbers.
#pragma once

#include <string>
#include <vector>

#include "job/job.h"
#include "sim/run.h"

namespace wiresim::reports {

// A value and the motion step (StepResult::index) and time where it occurs; step -1: none.
struct SlidingExtreme {
  double value = 0.0;
  int step = -1;
  double time_s = 0.0;
};

// Consecutive motion steps at one stop: side -1 at the minimum, +1 at the maximum of the travel
// (guides and rings: of the slip) or of the stroke (retraction devices: of the length inside).
struct StopInterval {
  int side = 0;
  int first_step = -1;
  double from_s = 0.0;  // motion time of the first and the last step at the stop
  double to_s = 0.0;
};

struct SlidingMetrics {
  std::string cable;
  std::string attachment;
  AttachmentKind kind = AttachmentKind::kGuide;
  [[nodiscard]] bool retraction() const { return kind == AttachmentKind::kRetraction; }
  double stroke_min_m = 0.0;  // retraction devices: the stroke limits; 0, 0 when unknown
  double stroke_max_m = 0.0;
  // Per motion step, in order.
  std::vector<int> step;
  std::vector<double> time_s;
  std::vector<double> s_m;
  std::vector<double> slip_m;
  std::vector<double> normal_force_N;
  std::vector<int> stop;
  std::vector<double> stroke_m;  // retraction devices only (else empty)
  std::vector<double> pull_N;
  // Extremes over the motion (the first of equal ones); step -1 without a motion step.
  SlidingExtreme max_abs_slip;  // value: |slip|
  SlidingExtreme min_slip;
  SlidingExtreme max_slip;
  SlidingExtreme max_normal_force;
  SlidingExtreme min_stroke;  // retraction devices only
  SlidingExtreme max_stroke;
  SlidingExtreme min_pull;
  SlidingExtreme max_pull;
  std::vector<StopInterval> stops;
};

// One entry per guide, ring and retraction device of every cable, in job order, from the motion
// steps' sliding records (the k-th record of a cable is its k-th sliding attachment). Pure
// function of the data; a job without sliding attachments gives none.
[[nodiscard]] std::vector<SlidingMetrics> compute_sliding_metrics(const Job& job,
                                                                  const RunResult& result);

// "min" (side -1) or "max".
[[nodiscard]] const char* side_name(int side);

// "guide 'g' at the end of its travel (max) from t = 0.300 s to 2.000 s" and, for a retraction
// device, "device 'x' at the end of its stroke (min, 0.05 m) from t = ... to ...".
[[nodiscard]] std::string describe_stop(const SlidingMetrics& m, const StopInterval& stop);

}  // namespace wiresim::reports
