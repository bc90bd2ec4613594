// Arc-length continuation of a load-controlled path (NewtonSolver::follow_path): Riks' method
// with the constraint plane normal to the path's tangent, on the band factorisation of the free
// tangent (two back substitutions per iteration, the band kept).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "beam/dof_layout.h"
#include "solver/newton.h"

namespace wiresim {

namespace {
// Corrector iterations before an arc-length step is halved; steps that converge in at most
// kEasyCorrections iterations let the next one grow by kArcGrowth, up to kLongestArc (a quarter
// of the cable length in the path metric).
constexpr int kCorrections = 12;
constexpr int kEasyCorrections = 4;
constexpr double kArcGrowth = 1.5;
constexpr double kLongestArc = 0.25;
// Arc-length steps of one call, and halvings of one step, before the path is given up.
constexpr int kPathSteps = 400;
constexpr int kArcHalvings = 8;
// Step of tau for dr/dtau by a difference: the loads are linear in their factor, so the
// difference is exact up to round-off of a relative 1e-16 / kRateStep.
constexpr double kRateStep = 1e-4;
// Inverse iterations for the unstable mode at a bifurcation, and bifurcations switched at per call.
constexpr int kModeIterations = 6;
constexpr int kBifurcations = 4;
}  // namespace

double NewtonSolver::path_dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  // Positions relative to the cable length, as increment_size() measures them, and the mean over
  // the nodes, so that an arc length means the same move on a coarse and a fine mesh.
  const double inv_length_sq = 1.0 / (system_.model().length() * system_.model().length());
  double sum = 0.0;
  for (int n = 0; n < system_.model().nodes(); ++n) {
    const int x0 = position_dof(n);
    sum += inv_length_sq * a.segment<3>(x0).dot(b.segment<3>(x0));
    sum += a.segment<3>(tangent_dof(n)).dot(b.segment<3>(tangent_dof(n)));
    sum += a[twist_dof(n)] * b[twist_dof(n)];
  }
  return sum / system_.model().nodes();
}

bool NewtonSolver::load_rate(const Eigen::VectorXd& u, double tau, const StepSetup& setup,
                             Constraints& constraints) {
  // q = -dr/dtau = (r(tau) - r(tau + d)) / d; residual_ is left at tau.
  try {
    setup(tau + kRateStep, constraints);
    system_.assemble(u, load_rate_, nullptr);
    setup(tau, constraints);
    system_.assemble(u, residual_, nullptr);
  } catch (const std::domain_error&) {
    setup(tau, constraints);
    return false;
  }
  load_rate_ = (residual_ - load_rate_) / kRateStep;
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    const int x0 = position_dof(a);
    const int t0 = tangent_dof(a);
    load_rate_.segment<3>(x0) = c.position_basis.transpose() * load_rate_.segment<3>(x0);
    load_rate_.segment<3>(t0) = c.tangent_basis.transpose() * load_rate_.segment<3>(t0);
    for (int k = 0; k < kDofsPerNode; ++k) {
      if (c.prescribed[k]) load_rate_[node_dof(a, k)] = 0.0;
    }
  }
  return load_rate_.allFinite();
}

bool NewtonSolver::path_tangent(const Constraints& constraints) {
  // K du/dtau = q at the converged point (tangent_ factorised there), normalised; it continues
  // the previous tangent's direction (where the path turns back in tau, its tau part changes
  // sign but the path goes on).
  rate_solution_ = load_rate_;
  solver_.solve(rate_solution_);
  to_global(constraints, rate_solution_);
  const double norm = std::sqrt(path_dot(rate_solution_, rate_solution_) + 1.0);
  if (!std::isfinite(norm)) return false;
  path_tangent_u_ = rate_solution_ / norm;
  path_tangent_tau_ = 1.0 / norm;
  const double along =
      path_dot(path_tangent_u_, previous_tangent_u_) + path_tangent_tau_ * previous_tangent_tau_;
  if (along < 0.0) {
    path_tangent_u_ = -path_tangent_u_;
    path_tangent_tau_ = -path_tangent_tau_;
  }
  return true;
}

bool NewtonSolver::correct_on_path(Eigen::VectorXd& u, double& tau, const Scales& scales,
                                   const StepSetup& setup, Constraints& constraints,
                                   NewtonReport& report) {
  // Newton on r(u, tau) = 0 with the update (du, dtau) normal to the path tangent:
  // du = du_r + dtau du_q with K du_r = -r, K du_q = q, and t_u . du + t_tau dtau = 0; q from
  // load_rate() at the path point.
  for (int iteration = 0; iteration < kCorrections; ++iteration) {
    setup(tau, constraints);
    if (!assemble_at(u, constraints)) return false;
    if (!residual_.allFinite()) return false;
    if (iteration > 0 && converged(u, constraints, scales, iteration, report)) return true;
    // q stays the path point's: the loads are linear in tau and, but for point moments and
    // contact, independent of u, so the corrector converges as fast and assembles half as often.
    fix_prescribed_rows(constraints);
    if (!solver_.factorize(tangent_)) return false;
    if (solver_.negative_eigenvalues() > 0) ++report.indefinite_iterations;
    step_ = -local_residual_;
    for (int a = 0; a < constraints.nodes(); ++a) {
      const NodeConstraint& c = constraints.node(a);
      for (int k = 0; k < kDofsPerNode; ++k) {
        if (c.prescribed[k]) step_[node_dof(a, k)] = 0.0;
      }
    }
    solver_.solve(step_);
    step_to_global(constraints);
    rate_solution_ = load_rate_;
    solver_.solve(rate_solution_);
    to_global(constraints, rate_solution_);
    const double denominator = path_dot(path_tangent_u_, rate_solution_) + path_tangent_tau_;
    if (!(std::abs(denominator) > 0.0)) return false;
    const double dtau = -path_dot(path_tangent_u_, step_) / denominator;
    step_ += dtau * rate_solution_;
    u += step_;
    tau += dtau;
    ++report.iterations;
  }
  return false;
}

bool NewtonSolver::unstable_mode(const Constraints& constraints) {
  // Inverse iteration with K + mu I, mu just above -lambda_min (stabilising_shift()), whose
  // inverse magnifies the unstable mode at least fourfold over every other; started from
  // K^-1 q, which the loads' imperfection already points along it.
  rate_solution_ = load_rate_;
  if (!(rate_solution_.squaredNorm() > 0.0)) rate_solution_.setOnes();
  if (!shift_to_positive_definite(constraints)) return false;
  for (int k = 0; k < kModeIterations; ++k) {
    solver_.solve(rate_solution_);
    for (int a = 0; a < constraints.nodes(); ++a) {
      const NodeConstraint& c = constraints.node(a);
      for (int i = 0; i < kDofsPerNode; ++i) {
        if (c.prescribed[i]) rate_solution_[node_dof(a, i)] = 0.0;
      }
    }
    const double norm = rate_solution_.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) return false;
    rate_solution_ /= norm;
  }
  to_global(constraints, rate_solution_);
  // The side: the one the path was already moving to before the bifurcation (the imperfection's
  // response grows along the mode as the load nears its critical value); past it, the state on the
  // unstable branch leans the other way, so neither its shape nor the loads' work along the
  // mode there tells the side. A perfect structure has no side: then the loads' push decides.
  const double along_path = path_dot(rate_solution_, previous_tangent_u_);
  const double side = along_path != 0.0 ? along_path : load_rate_.dot(rate_solution_);
  if (side < 0.0) rate_solution_ = -rate_solution_;
  path_tangent_u_ = rate_solution_ / std::sqrt(path_dot(rate_solution_, rate_solution_));
  path_tangent_tau_ = 0.0;
  return true;
}

PathReport NewtonSolver::follow_path(Eigen::VectorXd& u, double tau, double target,
                                     double first_arc, const StepSetup& setup,
                                     Constraints& constraints) {
  PathReport path;
  setup(target, constraints);
  if (!sliding_.empty() || prescribe_increments(u, constraints)) {
    path.applicable = false;
    setup(tau, constraints);
    return path;
  }
  const Scales step_scales = scales(constraints);
  path_start_ = u;
  system_.save_references(HistorySlot::kPath);
  double start_tau = tau;
  const double limit = increment_limit();
  double arc = std::min(first_arc, kLongestArc);
  previous_tangent_u_.setZero();
  previous_tangent_tau_ = 1.0;  // the path starts towards larger tau
  int previous_negative = -1;
  double previous_tau = tau;
  bool branch_switch = false;
  int halvings = 0;
  while (path.path_steps < kPathSteps && halvings <= kArcHalvings) {
    // The tangent at the last converged point.
    setup(start_tau, constraints);
    if (!assemble_at(path_start_, constraints)) break;
    if (!load_rate(path_start_, start_tau, setup, constraints)) break;
    fix_prescribed_rows(constraints);
    if (!solver_.factorize(tangent_)) break;
    const int negative = solver_.negative_eigenvalues();
    if (path.path_steps == 0 && !branch_switch && negative != 0) {
      // The path is followed from a stable equilibrium only: from an unstable one (or an
      // inertia the LU fallback cannot tell) there is no stable branch to keep to.
      path.applicable = false;
      break;
    }
    // The tangent here, continuing the last one: where its tau part changed sign the path
    // passed a limit point (one eigenvalue crosses zero there too, but the path goes on).
    if (!branch_switch && !path_tangent(constraints)) break;
    if (!branch_switch && previous_negative >= 0 && negative > previous_negative &&
        path_tangent_tau_ * previous_tangent_tau_ > 0.0 && path.bifurcations < kBifurcations) {
      // The path crossed a bifurcation since the last point, without turning back: it went on
      // along the branch that turned unstable there (the straight column past its buckling
      // load), as load control would. Switch to the other branch: predict along the unstable
      // mode, and correct with its amplitude held and the load free (the branch's load at that
      // amplitude).
      if (path.bifurcations == 0) {
        path.critical_from = previous_tau;
        path.critical_to = start_tau;
      }
      ++path.bifurcations;
      if (!unstable_mode(constraints)) break;
      branch_switch = true;
      continue;
    }
    // No predictor may carry the cable through a body (increment_limit()).
    const double move = largest_midpoint_move(path_tangent_u_);
    const double step_arc = std::isfinite(limit) && move * arc > limit ? limit / move : arc;
    const bool reaches = !branch_switch && path_tangent_tau_ > 0.0 &&
                         start_tau + step_arc * path_tangent_tau_ >= target;
    if (reaches) {
      // The last step lands on the target by load control, from the path's prediction there.
      u = path_start_ + ((target - start_tau) / path_tangent_tau_) * path_tangent_u_;
      setup(target, constraints);
      path.last = solve(u, constraints);
      path.iterations += path.last.iterations;
      path.indefinite_iterations += path.last.indefinite_iterations;
      if (path.last.converged()) {
        path.converged = true;
        return path;
      }
    } else {
      u = path_start_ + step_arc * path_tangent_u_;
      tau = start_tau + step_arc * path_tangent_tau_;
      NewtonReport corrector;
      const bool corrected = correct_on_path(u, tau, step_scales, setup, constraints, corrector);
      path.iterations += corrector.iterations;
      path.indefinite_iterations += corrector.indefinite_iterations;
      path.last = corrector;
      if (corrected) {
        if (path_tangent_tau_ * previous_tangent_tau_ < 0.0) ++path.limit_points;
        previous_tangent_u_ = path_tangent_u_;
        previous_tangent_tau_ = path_tangent_tau_;
        previous_negative = branch_switch ? -1 : negative;
        previous_tau = start_tau;
        branch_switch = false;
        path_start_ = u;
        start_tau = tau;
        system_.save_references(HistorySlot::kPath);
        ++path.path_steps;
        halvings = 0;
        if (corrector.iterations <= kEasyCorrections) arc = std::min(kArcGrowth * arc, kLongestArc);
        continue;
      }
    }
    system_.restore_references(HistorySlot::kPath);
    arc = 0.5 * step_arc;
    ++halvings;
  }
  // Not reached: the caller returns to the state it saved (save_history()).
  return path;
}

}  // namespace wiresim
