// The whole simulation of a job (thesis 6.2): wiring initialisation from the straight cable to its
// mounted shape, the weight ramp, then the robot's motion under displacement control.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "job/job.h"
#include "sim/attachment_clearance.h"
#include "sim/step_result.h"
#include "sim/world_record.h"

namespace wiresim {

struct RunSummary {
  bool ok = false;
  std::string failure;  // why and where the run stopped; empty when ok
  int steps = 0;        // converged steps, all phases
  int motion_steps = 0;
  int newton_iterations = 0;
  int motion_newton_iterations = 0;
  int cutbacks = 0;
  // Uzawa updates of the contact multipliers (augmented Lagrangian); their Newton iterations are
  // in newton_iterations.
  int augmentations = 0;
  int motion_augmentations = 0;
  int unstable_steps = 0;  // steps with a negative eigenvalue of the tangent
  // Sub-steps past a limit point, where the cable jumped to another equilibrium. In the motion
  // they are events on the real robot (a loop flipping over); in the init phase they belong to
  // the construction of the mounted shape.
  int snap_throughs = 0;
  int motion_snap_throughs = 0;
  // Steps whose Newton iterations met an indefinite tangent (a critical point nearby), and the
  // bifurcations the path following crossed (reports/critical_points.h says where).
  int critical_steps = 0;
  int bifurcations = 0;
  double solve_seconds = 0.0;
};

struct RunResult {
  RunSummary summary;
  std::vector<StepResult> steps;
  // Found before the solve: clamps that hold their cable inside a body at some motion step.
  std::vector<EmbeddedAttachment> embedded_attachments;
  // What the pictures draw besides the cables (sim/record_world.h fills it after the solve;
  // run_job leaves it empty).
  WorldRecord world;
};

// Called after every converged step with the step and the number of steps planned in all.
using StepObserver = std::function<void(const StepResult& step, int planned_steps)>;

// Runs every step of the job. Never throws for a solver failure: the result then holds every
// converged step and summary.ok = false with the reason. Deterministic: the same job gives the
// same result bit for bit. Cables are independent of each other; each is solved on a thread of its
// own (the result does not depend on the threads).
[[nodiscard]] RunResult run_job(const Job& job, const StepObserver& observer = {});

}  // namespace wiresim
