// The solution steps of a job's motion phase and where the world attachments are along them:
// one definition for the loader's checks of the planned motion and for the run (sim/motion.h),
// so that what was checked is what runs.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "job/job.h"
#include "robot/step_plan.h"

namespace wiresim {

// The most motion steps a plan may have, and the memory budget of a run's results: a run keeps
// every recorded step (init, weight and motion) of every cable node in memory and then writes
// results.json from it. Measured with `wiresim run` on a rope of 17 and one of 65 nodes over
// 2000 steps (peak RSS, docs/job-format.md "Memory budget"): 4.3 KiB per node and recorded step,
// the step results (positions, tangents, four section samples per element, contact points) and
// the results.json text built from them; 5 KiB with a margin. The loader rejects a job whose
// recorded steps times its cable nodes would take more than the budget.
inline constexpr int kMaxMotionSteps = 1'000'000;
inline constexpr double kResultBytesPerNodeStep = 5.0 * 1024.0;
inline constexpr double kResultMemoryBudgetBytes = 4.0 * 1024.0 * 1024.0 * 1024.0;  // 4 GiB

// A chord longer than this times the arc length between two attachments means the span has to
// stretch: a warning (with the time and the joint pose where it is worst).
inline constexpr double kStretchWarningRatio = 1.02;

// The step-plan options of the job's trajectory (max_total_steps = kMaxMotionSteps).
[[nodiscard]] StepPlanOptions step_plan_options(const TrajectorySpec& trajectory);

// The motion phase's time range: the first and the last waypoint for a robot job; otherwise 0
// and the later of `duration` and the last attachment path key.
struct MotionInterval {
  double start_s = 0.0;
  double end_s = 0.0;
};
[[nodiscard]] MotionInterval motion_interval(const Job& job);

// The solution step times of the motion phase: the user grid refined where the robot is fast
// (robot/step_plan.h), or for a job without a robot a uniform grid over motion_interval(). For a
// job load_job() returned it never throws.
[[nodiscard]] StepPlan plan_motion(const Job& job);

// Where a world attachment on a path is at time_s: positions lerped and tangents slerped between
// the keys, held before the first key and after the last. path must not be empty.
struct PathPoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> tangent_W;
};
[[nodiscard]] PathPoint path_point(const std::vector<AttachmentKey>& path, double time_s);

}  // namespace wiresim
