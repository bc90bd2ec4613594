#include "robot/step_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wiresim {
namespace {

std::vector<double> user_grid(double t0, double t1, const StepPlanOptions& options) {
  std::vector<double> grid;
  const double duration = t1 - t0;
  if (options.step_count > 0) {
    if (options.step_count > options.max_total_steps) {
      throw std::runtime_error("plan_steps: step count exceeds max_total_steps");
    }
    grid.reserve(static_cast<std::size_t>(options.step_count) + 1);
    for (int k = 0; k < options.step_count; ++k) {
      grid.push_back(t0 + k * duration / options.step_count);
    }
  } else {
    const double h = options.step_size;
    const double n = std::ceil(duration / h - 1e-9);
    if (n > options.max_total_steps) {
      throw std::runtime_error("plan_steps: step size gives more than max_total_steps steps");
    }
    const int count = std::max(1, static_cast<int>(n));
    for (int k = 0; k < count; ++k) grid.push_back(t0 + k * h);
  }
  grid.push_back(t1);
  return grid;
}

}  // namespace

StepPlan plan_steps(const Trajectory& trajectory, const StepPlanOptions& options) {
  const bool by_count = options.step_count > 0;
  const bool by_size = options.step_size > 0.0;
  if (by_count == by_size) {
    throw std::invalid_argument(
        "plan_steps: give exactly one of a positive step count or a positive step size");
  }
  if (by_size && !std::isfinite(options.step_size)) {
    throw std::invalid_argument("plan_steps: step size must be finite");
  }
  const int n = trajectory.num_joints();
  Eigen::VectorXd increment = Eigen::VectorXd::Constant(n, options.max_joint_increment);
  if (options.max_joint_increments.size() != 0) {
    if (options.max_joint_increments.size() != n) {
      std::ostringstream out;
      out << "plan_steps: max_joint_increments has " << options.max_joint_increments.size()
          << " entries, the trajectory has " << n << " joints";
      throw std::invalid_argument(out.str());
    }
    increment = options.max_joint_increments;
  }
  if (!(increment.minCoeff() > 0.0)) {
    throw std::invalid_argument("plan_steps: max joint increment must be positive");
  }

  const double t0 = trajectory.start_time();
  const double t1 = trajectory.end_time();
  StepPlan plan;
  if (!(t1 > t0)) {
    plan.times = {t0};
    plan.grid_index = {0};
    return plan;
  }
  const std::vector<double> grid = user_grid(t0, t1, options);
  plan.grid_index.reserve(grid.size());
  plan.times.push_back(grid[0]);
  plan.grid_index.push_back(0);
  for (std::size_t k = 0; k + 1 < grid.size(); ++k) {
    const double a = grid[k], b = grid[k + 1];
    const double needed = (trajectory.peak_speed(a, b).array() * (b - a) / increment.array())
                              .maxCoeff();
    const double m = std::max(1.0, std::ceil(needed));
    if (static_cast<double>(plan.times.size()) + m > options.max_total_steps) {
      std::ostringstream out;
      out << "plan_steps: more than " << options.max_total_steps
          << " steps needed; is max_joint_increment too small?";
      throw std::runtime_error(out.str());
    }
    const int sub = static_cast<int>(m);
    for (int i = 1; i < sub; ++i) plan.times.push_back(a + (b - a) * i / sub);
    plan.times.push_back(b);  // The grid value itself, never a recomputed one.
    plan.grid_index.push_back(static_cast<int>(plan.times.size()) - 1);
  }
  return plan;
}

}  // namespace wiresim
