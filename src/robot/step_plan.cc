#include "robot/step_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wiresim {
namespace {

// The user's uniform grid t_0 = t_start < ... < t_count = t_end, one time at a time: both the
// plan and the count walk it without storing it.
class UserGrid {
 public:
  UserGrid(double t0, double t1, const StepPlanOptions& options)
      : t0_(t0), t1_(t1), options_(options) {
    count_ = static_cast<int>(grid_step_count(t1 - t0, options));
  }
  [[nodiscard]] int count() const { return count_; }
  // Bit-identical to the formulas in step_plan.h.
  [[nodiscard]] double time(int k) const {
    if (k >= count_) return t1_;
    if (options_.step_count > 0) return t0_ + k * (t1_ - t0_) / options_.step_count;
    return t0_ + k * options_.step_size;
  }

 private:
  double t0_, t1_;
  const StepPlanOptions& options_;
  int count_ = 0;
};

// Checks the options as plan_steps documents; returns the per-joint increments.
Eigen::VectorXd checked_increments(const Trajectory& trajectory, const StepPlanOptions& options) {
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
  return increment;
}

// Sub-steps of the grid interval [a, b]: ceil(max_j peak_j (b - a) / increment_j), at least 1;
// may be +inf for an absurd motion. joint: the j that needs the most.
double substeps(const Trajectory& trajectory, const Eigen::VectorXd& increment, double a, double b,
                int* joint = nullptr, double* peak = nullptr) {
  const Eigen::VectorXd speed = trajectory.peak_speed(a, b);
  const Eigen::ArrayXd needed = speed.array() * (b - a) / increment.array();
  Eigen::Index j = 0;
  const double most = needed.size() > 0 ? needed.maxCoeff(&j) : 0.0;
  if (joint != nullptr) *joint = static_cast<int>(j);
  if (peak != nullptr) *peak = speed.size() > 0 ? speed[j] : 0.0;
  return std::max(1.0, std::ceil(most));
}

}  // namespace

double grid_step_count(double duration, const StepPlanOptions& options) {
  if (!(duration > 0.0)) return 0.0;
  if (options.step_count > 0) return options.step_count;
  return std::max(1.0, std::ceil(duration / options.step_size - 1e-9));
}

StepPlan plan_steps(const Trajectory& trajectory, const StepPlanOptions& options) {
  const Eigen::VectorXd increment = checked_increments(trajectory, options);
  const double t0 = trajectory.start_time();
  const double t1 = trajectory.end_time();
  StepPlan plan;
  if (!(t1 > t0)) {
    plan.times = {t0};
    plan.grid_index = {0};
    return plan;
  }
  if (grid_step_count(t1 - t0, options) > options.max_total_steps) {
    throw std::runtime_error("plan_steps: the step grid has more than max_total_steps steps");
  }
  const UserGrid grid(t0, t1, options);
  plan.grid_index.reserve(static_cast<std::size_t>(grid.count()) + 1);
  plan.times.push_back(grid.time(0));
  plan.grid_index.push_back(0);
  for (int k = 0; k < grid.count(); ++k) {
    const double a = grid.time(k), b = grid.time(k + 1);
    const double m = substeps(trajectory, increment, a, b);
    if (static_cast<double>(plan.times.size() - 1) + m > options.max_total_steps) {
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

StepCount count_steps(const Trajectory& trajectory, const StepPlanOptions& options) {
  const Eigen::VectorXd increment = checked_increments(trajectory, options);
  const double t0 = trajectory.start_time();
  const double t1 = trajectory.end_time();
  StepCount count;
  if (!(t1 > t0)) return count;
  const double grid_steps = grid_step_count(t1 - t0, options);
  if (grid_steps > options.max_total_steps) {
    count.steps = options.max_total_steps + 1LL;
    count.exceeded = true;
    count.grid_exceeded = true;
    count.interval_start = t0;
    count.interval_end = t1;
    return count;
  }
  const UserGrid grid(t0, t1, options);
  double steps = 0.0;
  for (int k = 0; k < grid.count(); ++k) {
    const double a = grid.time(k), b = grid.time(k + 1);
    int joint = -1;
    double peak = 0.0;
    const double m = substeps(trajectory, increment, a, b, &joint, &peak);
    if (steps + m > options.max_total_steps) {
      count.steps = options.max_total_steps + 1LL;
      count.exceeded = true;
      count.interval_start = a;
      count.interval_end = b;
      count.joint = joint;
      count.peak_speed = peak;
      count.substeps = m;
      return count;
    }
    steps += m;
  }
  count.steps = static_cast<long long>(steps);
  return count;
}

}  // namespace wiresim
