// Solution step times for a trajectory: the user's uniform grid, refined where the robot moves
// fast (thesis 6.2.3), so no step moves a joint by more than a set increment.
#pragma once

#include <Eigen/Core>
#include <vector>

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
  // Guard against a typo (a tiny increment) producing an unbounded plan.
  int max_total_steps = 1'000'000;
};

// times[0] = t_start < times[1] < ... < times.back() = t_end. The user grid is a subset:
// times[grid_index[k]] is exactly the grid time t_k (bit-identical to the formula above), for
// k = 0..num_grid_steps; report and output code looks a user step up through grid_index.
struct StepPlan {
  std::vector<double> times;   // s.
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

}  // namespace wiresim
