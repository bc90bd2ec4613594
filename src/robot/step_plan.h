// Solution step times for a trajectory: the user's uniform grid, refined where the robot moves
// fast (thesis 6.2.3), so no step moves a joint by more than a set increment.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "robot/trajectory.h"

namespace wiresim {

// Exactly one of step_count and step_size must be positive.
struct StepPlanOptions {
  // Uniform grid of this many steps: t_k = t_start + k (t_end - t_start) / step_count.
  int step_count = 0;
  // Uniform grid of this spacing, s: t_k = t_start + k step_size while below t_end, then t_end;
  // the last step is shorter when step_size does not divide the duration (a remainder below
  // 1e-9 step_size is absorbed into the previous step so no sliver step appears).
  double step_size = 0.0;
  // Largest change of any joint in one step, rad (m for prismatic joints). Default 1 degree.
  double max_joint_increment = 0.017453292519943295;
  // Optional per-joint override of max_joint_increment (size num_joints), for mixed joint types.
  Eigen::VectorXd max_joint_increments;
  // Guard against a typo (a tiny increment) producing an unbounded plan: the most steps a plan
  // may have (times.size() - 1).
  int max_total_steps = 1'000'000;
};

// times[0] = t_start < times[1] < ... < times.back() = t_end. The user grid is a subset:
// times[grid_index[k]] is exactly the grid time t_k (bit-identical to the formula above), for
// k = 0..num_grid_steps; report and output code looks a user step up through grid_index.
struct StepPlan {
  std::vector<double> times;    // s.
  std::vector<int> grid_index;  // Size num_grid_steps + 1; grid_index[0] = 0.
  [[nodiscard]] int num_steps() const { return static_cast<int>(times.size()) - 1; }
  [[nodiscard]] int num_grid_steps() const { return static_cast<int>(grid_index.size()) - 1; }
};

// Deterministic: the same trajectory and options give the same plan on every platform with IEEE
// doubles. Each grid interval [t_k, t_k+1] is split into m equal sub-steps with
// m = ceil(max_j peak|qdot_j| (t_k+1 - t_k) / increment_j), peak taken exactly over that interval;
// then every sub-step moves joint j by at most peak * sub-step <= increment_j.
// A zero-duration trajectory (a single waypoint) gives times = {t_start}, grid_index = {0}.
// Throws std::invalid_argument for inconsistent options and std::runtime_error when the plan
// would exceed max_total_steps.
[[nodiscard]] StepPlan plan_steps(const Trajectory& trajectory, const StepPlanOptions& options);

// How many steps plan_steps(trajectory, options) makes, counted without building the plan, so a
// job's checks can reject a plan too large to run in time proportional to what it may have, not
// to what it asks for. exceeded: the plan would have more than max_total_steps steps, counting
// stopped there; the rest says where.
struct StepCount {
  long long steps = 0;  // the plan's steps; when exceeded, more than max_total_steps
  bool exceeded = false;
  bool grid_exceeded = false;  // the user grid alone has more than max_total_steps steps
  // When exceeded by refinement: the grid interval where the count passed the limit, the joint
  // that needed the most sub-steps there, its peak speed (rad/s or m/s) and the sub-steps.
  double interval_start = 0.0;
  double interval_end = 0.0;
  int joint = -1;
  double peak_speed = 0.0;
  double substeps = 0.0;
};
// Same errors as plan_steps for inconsistent options (std::invalid_argument); never
// std::runtime_error.
[[nodiscard]] StepCount count_steps(const Trajectory& trajectory, const StepPlanOptions& options);

// The number of steps of the user grid alone over a duration (options.step_count, or
// ceil(duration / step_size) as plan_steps rounds it, at least 1), as a double so that an absurd
// step size cannot overflow an integer. 0 for a zero duration.
[[nodiscard]] double grid_step_count(double duration, const StepPlanOptions& options);

}  // namespace wiresim
