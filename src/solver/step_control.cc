#include "solver/step_control.h"

#include <algorithm>

namespace wiresim {

StepController::StepController(NewtonSolver& newton, int dofs, const StepControlSettings& settings)
    : newton_(newton),
      settings_(settings),
      backup_(Eigen::VectorXd::Zero(dofs)),
      previous_change_(Eigen::VectorXd::Zero(dofs)) {}

StepOutcome StepController::advance(Eigen::VectorXd& u, double from, double to,
                                    const StepSetup& setup, Constraints& constraints) {
  StepOutcome outcome;
  outcome.reached = from;
  const double full = to - from;
  double size = full;
  int level = 0;
  int easy_in_a_row = 0;
  bool path_tried = false;
  double tau = from;
  while (tau < to) {
    // Land exactly on `to`, and do not leave a sliver behind.
    double next = tau + size;
    if (next >= to - 1e-12 * std::abs(full)) next = to;
    setup(next, constraints);
    backup_ = u;
    newton_.save_history();
    // Asked before the extrapolation, which moves the prescribed DOFs along too.
    const bool followable = settings_.follow_path_after_cutbacks >= 0 && !path_tried &&
                            newton_.load_controlled(u, constraints);
    if (settings_.extrapolate && has_history_)
      u += ((next - tau) / previous_size_) * previous_change_;
    const int snaps_before = outcome.snap_throughs;
    NewtonReport report = newton_.solve(
        u, constraints, newton_.settings().max_iterations,
        followable ? settings_.indefinite_iterations_before_path : NewtonSettings::kMaxIterations);
    outcome.iterations += report.iterations;
    outcome.augmentations += report.augmentations;
    outcome.indefinite_iterations += report.indefinite_iterations;
    outcome.last = report;
    const bool finest = level == settings_.max_cutbacks;
    if (!report.converged() && finest && settings_.snap_iterations > 0 &&
        newton_.settings().stabilise) {
      u = backup_;
      newton_.restore_history();
      report = newton_.solve(u, constraints, settings_.snap_iterations);
      outcome.iterations += report.iterations;
      outcome.augmentations += report.augmentations;
      outcome.indefinite_iterations += report.indefinite_iterations;
      outcome.last = report;
      if (report.converged()) ++outcome.snap_throughs;
    }
    if (report.converged()) {
      previous_change_ = u - backup_;
      previous_size_ = next - tau;
      // A jump is no direction to extrapolate along.
      has_history_ = outcome.snap_throughs == snaps_before;
      tau = next;
      outcome.reached = tau;
      ++outcome.substeps;
      path_tried = false;
      easy_in_a_row = report.iterations <= settings_.easy_iterations ? easy_in_a_row + 1 : 0;
      if (level > 0 && easy_in_a_row >= settings_.easy_to_grow) {
        size *= 2.0;
        --level;
        easy_in_a_row = 0;
      }
      continue;
    }
    u = backup_;
    newton_.restore_history();
    // The path is followed once per sub-step: at once when the attempt saw an indefinite tangent
    // (a critical point between here and next), else after the configured halvings.
    const bool critical = report.indefinite_iterations > 0;
    if (!path_tried && settings_.follow_path_after_cutbacks >= 0 &&
        (critical || level >= settings_.follow_path_after_cutbacks)) {
      path_tried = true;
      const PathReport path =
          newton_.follow_path(u, tau, next, 0.5 * (next - tau), setup, constraints);
      outcome.iterations += path.iterations;
      outcome.augmentations += path.last.augmentations;
      outcome.path_steps += path.path_steps;
      outcome.limit_points += path.limit_points;
      if (outcome.bifurcations == 0 && path.bifurcations > 0) {
        outcome.critical_from = path.critical_from;
        outcome.critical_to = path.critical_to;
      }
      outcome.bifurcations += path.bifurcations;
      outcome.indefinite_iterations += path.indefinite_iterations;
      if (path.applicable) outcome.last = path.last;
      if (path.converged) {
        ++outcome.followed_paths;
        has_history_ = false;  // the path's last step is no direction to extrapolate along
        tau = next;
        outcome.reached = tau;
        ++outcome.substeps;
        easy_in_a_row = 0;
        path_tried = false;
        continue;
      }
      u = backup_;
      newton_.restore_history();
    }
    if (finest) {
      setup(tau, constraints);  // leave the constraints of the converged state
      return outcome;
    }
    ++level;
    ++outcome.cutbacks;
    size *= 0.5;
    easy_in_a_row = 0;
  }
  outcome.converged = true;
  return outcome;
}

}  // namespace wiresim
