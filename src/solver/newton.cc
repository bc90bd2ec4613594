#include "solver/newton.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

#include "beam/dof_layout.h"
#include "contact/penalty_contact.h"

namespace wiresim {

namespace {
constexpr int kMaxBacktracks = 8;
// The stabilising shift's search (stabilising_shift()): the first rung, relative to the largest
// diagonal entry (a few hundred ulps of it, above the factorisation's round-off); the number of
// tenfold rungs (up to 10^3 of that entry); the ratio to which the bracket of -lambda_min is
// narrowed; and the factor on the bracket's top that is applied.
constexpr double kShiftFloor = 1e-13;
constexpr int kShiftRungs = 17;
constexpr double kShiftBracket = 1.25;
constexpr double kShiftMargin = 1.6;
constexpr double kArmijo = 1e-4;
constexpr double kLineSearchAbove = 1e-4;  // relative residual
// Uzawa updates of the contact multipliers start once the relative residual is below this.
constexpr double kAugmentBelow = 1e-2;

// Coordinates carry a relative error of one ulp each; the residual floor allows this many.
constexpr double kRoundoffUlps = 64.0;

double coordinate_scale(const Eigen::VectorXd& u) {
  double largest = 0.0;
  const int nodes = static_cast<int>(u.size()) / kDofsPerNode;
  for (int a = 0; a < nodes; ++a) {
    largest = std::max(largest, u.segment<3>(position_dof(a)).cwiseAbs().maxCoeff());
  }
  return largest;
}

// Whether any of the three node-local DOFs from `offset` (a position or tangent block) is
// prescribed.
bool any_prescribed(const NodeConstraint& c, int offset) {
  return c.prescribed[offset] || c.prescribed[offset + 1] || c.prescribed[offset + 2];
}

bool has_rotated_basis(const NodeConstraint& c) {
  return !c.position_basis.isIdentity(0.0) || !c.tangent_basis.isIdentity(0.0);
}

// Node-local DOFs from the node's constraint bases to global; a DOF outside the position and
// tangent blocks keeps its direction.
NodeMatrix node_transform(const NodeConstraint& c) {
  NodeMatrix t = NodeMatrix::Identity();
  t.block<3, 3>(kPositionOffset, kPositionOffset) = c.position_basis;
  t.block<3, 3>(kTangentOffset, kTangentOffset) = c.tangent_basis;
  return t;
}

// The energy at a trial state, +infinity outside the elements' domain (a tangent turned by half a
// turn), which the line search then backs away from.
double energy_or_infinity(const CableSystem& system, const Eigen::VectorXd& u) {
  try {
    return system.energy(u);
  } catch (const std::domain_error&) {
    return std::numeric_limits<double>::infinity();
  }
}

}  // namespace

const char* describe(NewtonOutcome outcome) {
  switch (outcome) {
    case NewtonOutcome::kConverged:
      return "converged";
    case NewtonOutcome::kMaxIterations:
      return "no convergence within the iteration limit";
    case NewtonOutcome::kNonFinite:
      return "the residual became non-finite (NaN or infinity)";
    case NewtonOutcome::kSingular:
      return "the tangent matrix is singular";
    case NewtonOutcome::kOutOfDomain:
      return "a nodal tangent turned by half a turn within one iteration (element domain left)";
    case NewtonOutcome::kIndefinite:
      return "the tangent stayed indefinite (a critical point: the step is taken along the path)";
  }
  return "unknown";
}

NewtonSolver::NewtonSolver(CableSystem& system, const NewtonSettings& settings)
    : system_(system),
      settings_(settings),
      tangent_(system.model().dofs(), kHalfBandwidth),
      solver_(system.model().dofs(), kHalfBandwidth),
      residual_(Eigen::VectorXd::Zero(system.model().dofs())),
      local_residual_(residual_),
      prescribed_step_(residual_),
      product_(residual_),
      step_(residual_),
      trial_(residual_),
      right_hand_side_(residual_),
      load_rate_(residual_),
      rate_solution_(residual_),
      path_tangent_u_(residual_),
      previous_tangent_u_(residual_),
      path_start_(residual_) {
  if (settings.max_iterations < 1 || settings.max_iterations > NewtonSettings::kMaxIterations) {
    throw std::invalid_argument("newton: max_iterations must be in 1..10000");
  }
}

void NewtonSolver::to_local(const Constraints& constraints) {
  constexpr int n = kDofsPerNode;
  local_residual_ = residual_;
  const int nodes = constraints.nodes();
  for (int a = 0; a < nodes; ++a) {
    const NodeConstraint& c = constraints.node(a);
    if (!has_rotated_basis(c)) continue;
    const NodeMatrix t = node_transform(c);
    const int i0 = node_first_dof(a);
    local_residual_.segment<n>(i0) = t.transpose() * residual_.segment<n>(i0);
    NodeMatrix diagonal;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) diagonal(i, j) = tangent_(i0 + i, i0 + j);
    }
    const NodeMatrix rotated = t.transpose() * diagonal * t;
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) tangent_.set(i0 + i, i0 + j, rotated(i, j));
    }
    if (a > 0) {  // rows of node a, columns of node a - 1: left-multiply by T_a^T
      const int j0 = node_first_dof(a - 1);
      NodeMatrix block;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) block(i, j) = tangent_(i0 + i, j0 + j);
      }
      block = (t.transpose() * block).eval();
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) tangent_.set(i0 + i, j0 + j, block(i, j));
      }
    }
    if (a + 1 < nodes) {  // rows of node a + 1, columns of node a: right-multiply by T_a
      const int k0 = node_first_dof(a + 1);
      NodeMatrix block;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) block(i, j) = tangent_(k0 + i, i0 + j);
      }
      block = (block * t).eval();
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) tangent_.set(k0 + i, i0 + j, block(i, j));
      }
    }
  }
}

double NewtonSolver::weighted_norm(const Eigen::VectorXd& v, const Constraints& constraints,
                                   bool free) const {
  // Tangent rows are conjugate to a unitless tangent (N m); dividing by an element length puts
  // them in newtons like the position rows.
  const double inv_h = 1.0 / system_.model().mean_element_length();
  double sum = 0.0;
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    for (int k = 0; k < kDofsPerNode; ++k) {
      if (c.prescribed[k] == free) continue;
      const double x = v[node_dof(a, k)] * (is_position_dof(k) ? 1.0 : inv_h);
      sum += x * x;
    }
  }
  return std::sqrt(sum);
}

double NewtonSolver::increment_limit() const {
  if (settings_.max_increment_m >= 0.0) return settings_.max_increment_m;
  // A Gauss point is in contact within the cable radius of a surface, so the region it must
  // not jump across is the body grown by the radius: a slab of half thickness h is 2 (h + r)
  // thick, and a step below h + r cannot carry a point past its middle. (The body's feature
  // size alone made a 23 mm flange disc hold a 40 mm cable to 11.5 mm steps.)
  const PenaltyContact* contact = system_.contact();
  return contact != nullptr ? contact->smallest_feature_size() + contact->settings().cable_radius_m
                            : std::numeric_limits<double>::infinity();
}

double NewtonSolver::largest_midpoint_move(const Eigen::VectorXd& v) const {
  const CableModel& model = system_.model();
  double largest = 0.0;
  for (int i = 0; i < model.nodes(); ++i) {
    largest = std::max(largest, v.segment<3>(position_dof(i)).norm());
  }
  for (int e = 0; e < model.elements(); ++e) {
    // r(xi = 0) = (x1 + x2) / 2 + l (t1 - t2) / 8
    const Vec3 mid = 0.5 * (v.segment<3>(position_dof(e)) + v.segment<3>(position_dof(e + 1))) +
                     (model.element_length(e) / 8.0) *
                         (v.segment<3>(tangent_dof(e)) - v.segment<3>(tangent_dof(e + 1)));
    largest = std::max(largest, mid.norm());
  }
  return largest;
}

double NewtonSolver::limit_increment() {
  const double limit = increment_limit();
  if (!std::isfinite(limit)) return 1.0;
  const double largest = largest_midpoint_move(step_);
  if (largest <= limit) return 1.0;
  const double scale = limit / largest;
  step_ *= scale;
  return scale;
}

void NewtonSolver::shift_free_diagonal(const Constraints& constraints, double delta) {
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    for (int k = 0; k < kDofsPerNode; ++k) {
      if (!c.prescribed[k]) tangent_.add(node_dof(a, k), node_dof(a, k), delta);
    }
  }
}

double NewtonSolver::largest_diagonal() const {
  double largest = 0.0;
  for (int i = 0; i < system_.model().dofs(); ++i) {
    largest = std::max(largest, std::abs(tangent_(i, i)));
  }
  return largest;
}

template <class ShiftIsStable>
bool NewtonSolver::stabilising_shift(const Constraints& constraints, ShiftIsStable&& is_stable) {
  // K + mu I on the free DOFs with mu just above -lambda_min (Levenberg-Marquardt scaled to the
  // lowest eigenvalue). Sylvester's law makes the search cheap: K + mu I is positive definite
  // exactly when its LDL^T has no negative pivot, so a ladder of tenfold shifts brackets
  // -lambda_min and a geometric bisection narrows the bracket to kShiftBracket. The step with
  // mu = kShiftMargin times the bracket's top then sees the unstable mode with a curvature of
  // 0.2 ... 0.5 |lambda_min| and grows it two- to fivefold per iteration, away from the saddle and
  // down to the stable branch, while the stiff modes take nearly Newton steps. (A shift tied to
  // the largest diagonal, EA/h, is orders above a buckling mode's |lambda| near its critical load:
  // the updates then crawl like gradient descent and a column past its Euler load never buckles.)
  const double largest = largest_diagonal();
  tangent_shift_ = 0.0;
  const auto try_shift = [&](double mu) {
    shift_free_diagonal(constraints, mu - tangent_shift_);
    tangent_shift_ = mu;
    return is_stable();
  };
  double unstable = 0.0;
  double stable = -1.0;
  double mu = kShiftFloor * largest;
  for (int rung = 0; rung < kShiftRungs; ++rung, mu *= 10.0) {
    if (try_shift(mu)) {
      stable = mu;
      break;
    }
    unstable = mu;
  }
  if (stable < 0.0) return false;
  while (unstable > 0.0 && stable > kShiftBracket * unstable) {
    const double middle = std::sqrt(unstable * stable);
    if (try_shift(middle)) {
      stable = middle;
    } else {
      unstable = middle;
    }
  }
  return try_shift(kShiftMargin * stable);
}

bool NewtonSolver::shift_to_positive_definite(const Constraints& constraints) {
  // Past a limit point -- a loop snapping through, a column past its buckling load -- plain
  // Newton has no nearby equilibrium to go to, or heads for the unstable one; the shifted steps
  // with the line search walk the energy down to a stable one instead.
  return stabilising_shift(constraints, [this] {
    return solver_.factorize(tangent_) && solver_.negative_eigenvalues() == 0;
  });
}

double NewtonSolver::line_search(const Eigen::VectorXd& u) {
  // The residual is the gradient of the total energy, so the Newton direction is a descent
  // direction wherever the free tangent is positive definite. Armijo backtracking on the energy
  // stops the cycles penalty contact otherwise falls into when a Gauss point enters and leaves
  // contact from one iteration to the next. The relative slack keeps round-off in the energy
  // near the solution from rejecting full (quadratically converging) steps.
  const double slope = residual_.dot(step_);
  if (!(slope < 0.0)) return 1.0;
  const double energy_0 = system_.energy(u);
  const double slack = 1e-12 * std::abs(energy_0);
  double alpha = 1.0;
  for (int k = 0; k < kMaxBacktracks; ++k) {
    trial_.noalias() = u + alpha * step_;
    if (energy_or_infinity(system_, trial_) <= energy_0 + kArmijo * alpha * slope + slack) break;
    alpha *= 0.5;
  }
  if (alpha < 1.0) step_ *= alpha;
  return alpha;
}

NewtonSolver::Scales NewtonSolver::scales(const Constraints& constraints) const {
  const CableModel& model = system_.model();
  Scales s;
  s.bending_N = model.section().bending_stiffness_Nm2 / (model.length() * model.length());
  s.dead_load_N = weighted_norm(system_.dead_load(), constraints, true);
  return s;
}

void NewtonSolver::turn_clamped_tangents(Eigen::VectorXd& u, const Constraints& constraints) {
  // Done on the state rather than through K_fp so the stretch stays free in the first iteration
  // and a large turn cannot shrink the tangent toward zero.
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    if (!c.clamp_direction) continue;
    const int t0 = tangent_dof(a);
    u.segment<3>(t0) = u.segment<3>(t0).norm() * c.tangent_basis.col(0);
  }
}

double NewtonSolver::twist_left(const Eigen::VectorXd& u, const NodeConstraint& c, int a) const {
  switch (c.twist_hold) {
    case NodeConstraint::TwistHold::kValue:
      return c.value[local_twist_dof()] - u[twist_dof(a)];
    case NodeConstraint::TwistHold::kKeep:
      return 0.0;
    case NodeConstraint::TwistHold::kDirector: {
      // The turn about the tangent that takes the current director to the target's part normal
      // to the tangent: the shortest one, so a clamp turning on and on winds the twist up.
      const Mat3 triad = system_.nodal_triad(u, a);
      const Vec3 axis = triad.col(0);
      const Vec3 target = c.director_W - c.director_W.dot(axis) * axis;
      return std::atan2(axis.dot(triad.col(1).cross(target)), triad.col(1).dot(target));
    }
  }
  return 0.0;
}

bool NewtonSolver::prescribe_increments(const Eigen::VectorXd& u, const Constraints& constraints) {
  const CableModel& model = system_.model();
  prescribed_step_.setZero();
  bool any_prescribed_step = false;
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    if (!c.any()) continue;
    const Vec3 x_local = c.position_basis.transpose() * u.segment<3>(position_dof(a));
    const Vec3 t_local = c.tangent_basis.transpose() * u.segment<3>(tangent_dof(a));
    for (int k = 0; k < kDofsPerNode; ++k) {
      if (!c.prescribed[k]) continue;
      const bool position = is_position_dof(k);
      // Reached up to round-off of the basis change: nothing is left to prescribe.
      double left = 0.0;
      if (position) {
        left = c.value[k] - x_local[k - kPositionOffset];
      } else if (is_tangent_dof(k)) {
        left = c.value[k] - t_local[k - kTangentOffset];
      } else {
        left = twist_left(u, c, a);
      }
      const double reached = 1e-13 * (position ? model.length() + std::abs(c.value[k]) : 1.0);
      const int i = node_dof(a, k);
      prescribed_step_[i] = std::abs(left) > reached ? left : 0.0;
      any_prescribed_step = any_prescribed_step || prescribed_step_[i] != 0.0;
    }
  }
  return any_prescribed_step;
}

void NewtonSolver::set_right_hand_side(const Constraints& constraints, bool any_prescribed_step) {
  if (any_prescribed_step) {
    tangent_.multiply(prescribed_step_, product_);
    step_ = -local_residual_ - product_;
  } else {
    step_ = -local_residual_;
  }
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    for (int k = 0; k < kDofsPerNode; ++k) {
      if (c.prescribed[k]) step_[node_dof(a, k)] = prescribed_step_[node_dof(a, k)];
    }
  }
}

void NewtonSolver::fix_prescribed_rows(const Constraints& constraints) {
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    for (int k = 0; k < kDofsPerNode; ++k) {
      if (c.prescribed[k]) tangent_.set_identity_row(node_dof(a, k));
    }
  }
}

bool NewtonSolver::factorize(const Constraints& constraints, bool may_shift) {
  tangent_shift_ = 0.0;
  const bool factorized = solver_.factorize(tangent_);
  indefinite_ = factorized && solver_.negative_eigenvalues() > 0;
  if (settings_.stabilise && may_shift && (!factorized || solver_.negative_eigenvalues() != 0)) {
    return shift_to_positive_definite(constraints);
  }
  return factorized;
}

void NewtonSolver::to_global(const Constraints& constraints, Eigen::VectorXd& v) {
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    if (!has_rotated_basis(c)) continue;
    const int x0 = position_dof(a);
    const int t0 = tangent_dof(a);
    v.segment<3>(x0) = c.position_basis * v.segment<3>(x0);
    v.segment<3>(t0) = c.tangent_basis * v.segment<3>(t0);
  }
}

bool NewtonSolver::wants_line_search(int iteration, const NewtonReport& report,
                                     bool any_prescribed_step) const {
  // Only with contact (the smooth beam energy alone converges quadratically without help, and
  // for very slender beams the energy differences are too close to round-off to steer by) and
  // only far from the solution, where entering and leaving contact makes Newton cycle.
  const bool far = iteration > 0 && report.relative_residual > kLineSearchAbove;
  const bool needs_search = system_.contact() != nullptr || settings_.stabilise;
  // Sliding attachments make the step a saddle point's (the multipliers), which the energy does
  // not measure.
  return settings_.line_search && needs_search && far && !any_prescribed_step && sliding_.empty();
}

double NewtonSolver::increment_size() const {
  const CableModel& model = system_.model();
  double increment = 0.0;
  for (int a = 0; a < model.nodes(); ++a) {
    increment = std::max(increment,
                         step_.segment<3>(position_dof(a)).cwiseAbs().maxCoeff() / model.length());
    increment = std::max(increment, step_.segment<3>(tangent_dof(a)).cwiseAbs().maxCoeff());
    increment = std::max(increment, std::abs(step_[twist_dof(a)]));
  }
  int offset = 0;
  for (const SlidingTerms& t : sliding_terms_) {
    increment = std::max(increment, std::abs(border_step_[offset]) / model.length());
    offset += 1 + t.rows;
  }
  return increment;
}

double NewtonSolver::largest_position_move() const {
  double largest = 0.0;
  for (int a = 0; a < system_.model().nodes(); ++a) {
    largest = std::max(largest, step_.segment<3>(position_dof(a)).norm());
  }
  return largest;
}

bool NewtonSolver::wants_augmentation(int iteration, bool converged,
                                      double relative_residual) const {
  const PenaltyContact* contact = system_.contact();
  if (contact == nullptr || !contact->augmented()) return false;
  // Waiting for full convergence before each update would cost the iterations that converge
  // the residual a second time; near the solution the gaps are already what they will be.
  return converged || relative_residual <= kAugmentBelow ||
         (iteration > 0 && largest_position_move() <= contact->settings().tolerance_m);
}

bool NewtonSolver::converged(const Eigen::VectorXd& u, const Constraints& constraints,
                             const Scales& scales, int iteration, NewtonReport& report) const {
  const CableModel& model = system_.model();
  const double reaction_scale = weighted_norm(local_residual_, constraints, false);
  report.force_scale_N = std::max({scales.dead_load_N, reaction_scale, scales.bending_N});
  // The residual cannot be smaller than the elastic forces of a few ulps of the coordinates.
  // An ulp of |x|_max on a node of an element of length h strains it by ~ulp/h (a force EA ulp/h)
  // and bends it by ~ulp/h^2 (a moment EI ulp/h^2, nodal forces EI ulp/h^3): bending dominates
  // once h is below the section's radius of gyration, so a fine mesh of a thick cable has a far
  // higher floor than the axial term alone (at 10 000 elements of a 4 m, 20 mm cable, 5x). Over
  // the nodes the errors add like a random walk. Asking for less would stall at round-off.
  const double h = model.shortest_element_length();
  const Section& section = model.section();
  const double roundoff_floor =
      kRoundoffUlps * std::numeric_limits<double>::epsilon() * std::sqrt(double(model.nodes())) *
      coordinate_scale(u) *
      (section.axial_stiffness_N / h + section.bending_stiffness_Nm2 / (h * h * h));
  const double free_u = weighted_norm(local_residual_, constraints, true);
  const double free_residual = std::sqrt(free_u * free_u + sliding_residual_squared());
  const double relative_residual = free_residual / report.force_scale_N;
  report.relative_residual = relative_residual;
  const double increment = increment_size();
  if (iteration < NewtonReport::kHistory) {
    report.history[iteration] = relative_residual;
    report.increments[iteration] = increment;
  }
  const bool small_residual =
      relative_residual <= settings_.residual_tolerance || free_residual <= roundoff_floor;
  return small_residual && increment <= settings_.increment_tolerance && sliding_constraints_hold();
}

int NewtonSolver::count_negative_eigenvalues(const Constraints& constraints) {
  fix_prescribed_rows(constraints);
  if (!solver_.factorize(tangent_)) return -1;
  if (sliding_.empty() || solver_.negative_eigenvalues() < 0) return solver_.negative_eigenvalues();
  step_.setZero();
  if (!solve_border(constraints, 0.0)) return -1;
  return bordered_negative_eigenvalues();
}

int NewtonSolver::bordered_negative_eigenvalues() const {
  // Haynsworth: the bordered matrix has the inertia of A plus that of S. Each multiplier row
  // brings one negative eigenvalue of its own; the rest belong to the cable and its arc lengths.
  int multipliers = 0;
  for (const SlidingTerms& t : sliding_terms_) multipliers += t.rows;
  return solver_.negative_eigenvalues() + bordered_.schur_negative_eigenvalues() - multipliers;
}

bool NewtonSolver::solve_bordered(const Constraints& constraints, bool may_shift) {
  // As factorize() for the band alone, but the stability that decides a shift is that of the
  // whole system: the band block may be indefinite where the cable would buckle if it could not
  // slide (a leg pushed into a ring), while sliding lets it settle.
  right_hand_side_ = step_;
  double shift = 0.0;
  const auto solve_with_shift = [&] {
    if (!solver_.factorize(tangent_)) return false;
    step_ = right_hand_side_;
    solver_.solve(step_);
    return solve_border(constraints, shift);
  };
  tangent_shift_ = 0.0;
  const bool solved = solve_with_shift();
  indefinite_ =
      solved && (solver_.negative_eigenvalues() > 0 || bordered_negative_eigenvalues() > 0);
  if (!settings_.stabilise || !may_shift) return solved;
  if (solved && solver_.negative_eigenvalues() >= 0 && bordered_negative_eigenvalues() == 0) {
    return true;
  }
  // The arc lengths' diagonal in the border takes the same shift as the band's.
  return stabilising_shift(constraints, [&] {
    shift = tangent_shift_;
    return solve_with_shift() && solver_.negative_eigenvalues() >= 0 &&
           bordered_negative_eigenvalues() == 0;
  });
}

bool NewtonSolver::assemble_at(const Eigen::VectorXd& u, const Constraints& constraints) {
  try {
    system_.update_references(u);
    system_.assemble(u, residual_, &tangent_);
  } catch (const std::domain_error&) {
    return false;
  }
  add_sliding_terms(u, constraints);
  to_local(constraints);
  return true;
}

NewtonReport NewtonSolver::solve(Eigen::VectorXd& u, const Constraints& constraints) {
  return solve(u, constraints, settings_.max_iterations);
}

NewtonReport NewtonSolver::solve(Eigen::VectorXd& u, const Constraints& constraints,
                                 int iteration_limit) {
  return solve(u, constraints, iteration_limit, NewtonSettings::kMaxIterations);
}

bool NewtonSolver::load_controlled(const Eigen::VectorXd& u, const Constraints& constraints) {
  return sliding_.empty() && !prescribe_increments(u, constraints);
}

NewtonReport NewtonSolver::solve(Eigen::VectorXd& u, const Constraints& constraints,
                                 int iteration_limit, int indefinite_limit) {
  if (iteration_limit < 1 || iteration_limit > NewtonSettings::kMaxIterations) {
    throw std::invalid_argument("newton: iteration limit must be in 1..10000");
  }
  if (constraints.nodes() != system_.model().nodes())
    throw std::invalid_argument("newton: constraints of another cable");
  if (constraints.sliding_count() != static_cast<int>(sliding_.size()))
    throw std::invalid_argument("newton: sliding attachments without their unknowns (set_sliding)");
  NewtonReport report;
  const Scales step_scales = scales(constraints);
  turn_clamped_tangents(u, constraints);
  if (!assemble_at(u, constraints)) {
    report.outcome = NewtonOutcome::kOutOfDomain;
    return report;
  }
  for (int iteration = 0; iteration < iteration_limit; ++iteration) {
    const bool any_prescribed_step = prescribe_increments(u, constraints);
    set_right_hand_side(constraints, any_prescribed_step);
    fix_prescribed_rows(constraints);
    bool solved = false;
    if (sliding_.empty()) {
      solved = factorize(constraints, !any_prescribed_step);
      if (solved) solver_.solve(step_);
    } else {
      solved = solve_bordered(constraints, !any_prescribed_step);
    }
    if (!solved) {
      report.outcome = NewtonOutcome::kSingular;
      return report;
    }
    if (indefinite_ && ++report.indefinite_iterations >= indefinite_limit) {
      report.outcome = NewtonOutcome::kIndefinite;
      return report;
    }
    step_to_global(constraints);
    const double limited = limit_increment();
    if (limited < 1.0) {
      ++report.limited_iterations;
      border_step_ *= limited;
    }
    if (!sliding_.empty()) limit_to_travel(constraints);
    if (wants_line_search(iteration, report, any_prescribed_step) && line_search(u) < 1.0) {
      ++report.line_searches;
    }
    u += step_;
    update_sliding(constraints);
    report.iterations = iteration + 1;

    if (!assemble_at(u, constraints)) {
      report.outcome = NewtonOutcome::kOutOfDomain;
      return report;
    }
    if (!residual_.allFinite()) {
      report.outcome = NewtonOutcome::kNonFinite;
      return report;
    }
    // A stop that holds the cable the wrong way lets go, and the iterations go on.
    const bool done = converged(u, constraints, step_scales, iteration, report) &&
                      !release_stops(report.force_scale_N);
    // Augmented Lagrangian: once the gaps have settled (converged for the multipliers, or the
    // last update moved no node by more than the tolerance), update the multipliers (Uzawa) while
    // the deepest penetration is above the tolerance, and iterate on from here.
    if (wants_augmentation(iteration, done, report.relative_residual) &&
        system_.contact()->augment(u)) {
      ++report.augmentations;
      if (!assemble_at(u, constraints)) {
        report.outcome = NewtonOutcome::kOutOfDomain;
        return report;
      }
      continue;
    }
    if (done) {
      report.outcome = NewtonOutcome::kConverged;
      break;
    }
  }
  if (report.outcome == NewtonOutcome::kConverged && settings_.check_stability) {
    report.negative_eigenvalues = count_negative_eigenvalues(constraints);
  }
  return report;
}

void NewtonSolver::set_sliding(const std::vector<SlidingUnknowns>& unknowns) {
  sliding_ = unknowns;
  saved_sliding_ = unknowns;
  sliding_terms_.assign(unknowns.size(), SlidingTerms{});
  border_step_.setZero(0);
  bordered_.resize(system_.model().dofs(), 0);
}

void NewtonSolver::add_sliding_terms(const Eigen::VectorXd& u, const Constraints& constraints) {
  if (sliding_.empty()) return;
  int m = 0;
  for (size_t k = 0; k < sliding_.size(); ++k) {
    const SlidingConstraint& c = constraints.sliding(static_cast<int>(k));
    SlidingTerms& t = sliding_terms_[k];
    t = wiresim::sliding_terms(system_.model(), u, c, sliding_[k]);
    const int e0 = element_first_dof(t.element);
    residual_.segment<kElementDofs>(e0) += t.residual_u;
    tangent_.add_block(e0, t.tangent_uu);
    m += 1 + t.rows;
  }
  if (bordered_.border_size() != m) {
    bordered_.resize(system_.model().dofs(), m);  // once: the rows of a constraint stay
    border_step_.setZero(m);
  }
}

bool NewtonSolver::solve_border(const Constraints& constraints, double shift) {
  Eigen::MatrixXd& border = bordered_.border();
  BorderMatrix& corner = bordered_.corner();
  border.setZero();
  corner.setZero();
  border_residual_.setZero(bordered_.border_size());
  int o = 0;
  for (size_t k = 0; k < sliding_.size(); ++k) {
    const SlidingTerms& t = sliding_terms_[k];
    const int m = t.rows;
    const int e0 = element_first_dof(t.element);
    if (sliding_[k].stop == 0) {
      border.block<kElementDofs, 1>(e0, o) = t.tangent_u_sigma;
      corner(o, o) = t.tangent_sigma_sigma + shift;
      corner.block(o + 1, o, m, 1) = t.tangent_sigma_lambda.head(m);
      corner.block(o, o + 1, 1, m) = t.tangent_sigma_lambda.head(m).transpose();
      border_residual_[o] = t.residual_sigma;
    } else {
      corner(o, o) = 1.0;  // a stop holds sigma: d sigma = 0
    }
    border.block(e0, o + 1, kElementDofs, m) = t.tangent_u_lambda.leftCols(m);
    border_residual_.segment(o + 1, m) = t.g.head(m);
    o += 1 + m;
  }
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    if (!has_rotated_basis(c)) continue;
    const NodeMatrix t = node_transform(c);
    const int i0 = node_first_dof(a);
    for (int j = 0; j < border.cols(); ++j) {
      border.block<kDofsPerNode, 1>(i0, j) = t.transpose() * border.block<kDofsPerNode, 1>(i0, j);
    }
  }
  // y = h - B^T A^-1 f with f the band rows' right-hand side; step_ holds A^-1 f, its prescribed
  // rows the prescribed increments, which enter the border rows through B.
  border_step_.noalias() = -border_residual_ - border.transpose() * step_;
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    for (int k = 0; k < kDofsPerNode; ++k) {
      if (c.prescribed[k]) border.row(node_dof(a, k)).setZero();
    }
  }
  // A cable may slide along at no cost (a straight cable along a guide, pulled along it by its
  // weight): its arc length's S(o, o) is then round-off of either sign. A floor of 1e-8 of the
  // arc length's own diagonal gives the long update downhill, which limit_to_travel() shortens;
  // any real sliding stiffness is far above it and untouched.
  BorderVector& floor = bordered_.floor();
  floor.setZero();
  o = 0;
  for (size_t k = 0; k < sliding_.size(); ++k) {
    if (sliding_[k].stop == 0) floor[o] = 1e-8 * std::abs(corner(o, o));
    o += 1 + sliding_terms_[k].rows;
  }
  return bordered_.solve(solver_, step_, border_step_);
}

void NewtonSolver::limit_to_travel(const Constraints& constraints) {
  // The whole update is shortened so that no arc length passes its travel, and none moves by
  // more than an element in one iteration: a cable that slides freely under a load (a straight
  // cable along a guide) has no stiffness along the slide, and its update may be arbitrarily
  // long; shortened, it is still a descent along the same line, and at the bound the stop takes
  // over.
  const double largest_slide = system_.model().mean_element_length();
  double scale = 1.0;
  int o = 0;
  for (size_t k = 0; k < sliding_.size(); ++k) {
    const SlidingConstraint& c = constraints.sliding(static_cast<int>(k));
    const SlidingUnknowns& x = sliding_[k];
    const double d = border_step_[o];
    o += 1 + c.rows();
    if (x.stop != 0 || d == 0.0) continue;
    const double room = d > 0.0 ? c.s_max_m - x.s_m : c.s_min_m - x.s_m;
    scale = std::min(scale, std::max(room / d, 0.0));
    scale = std::min(scale, largest_slide / std::abs(d));
  }
  if (scale < 1.0) {
    step_ *= scale;
    border_step_ *= scale;
  }
}

void NewtonSolver::update_sliding(const Constraints& constraints) {
  const double reached = 1e-12 * system_.model().length();
  int o = 0;
  for (size_t k = 0; k < sliding_.size(); ++k) {
    const SlidingConstraint& c = constraints.sliding(static_cast<int>(k));
    SlidingUnknowns& x = sliding_[k];
    const int m = c.rows();
    x.multiplier.head(m) += border_step_.segment(o + 1, m);
    if (x.stop == 0) {
      x.s_m += border_step_[o];
      if (x.s_m >= c.s_max_m - reached) {
        x.s_m = c.s_max_m;
        x.stop = 1;
      } else if (x.s_m <= c.s_min_m + reached) {
        x.s_m = c.s_min_m;
        x.stop = -1;
      }
    }
    o += 1 + m;
  }
}

bool NewtonSolver::release_stops(double force_scale_N) {
  // dL/dsigma at a stop is minus the stop's force along the cable; of the sign that would move
  // sigma back into the travel, the stop has nothing to hold.
  const double slack = settings_.residual_tolerance * force_scale_N;
  bool released = false;
  for (size_t k = 0; k < sliding_.size(); ++k) {
    SlidingUnknowns& x = sliding_[k];
    const double r = sliding_terms_[k].residual_sigma;
    if ((x.stop > 0 && r > slack) || (x.stop < 0 && r < -slack)) {
      x.stop = 0;
      released = true;
    }
  }
  return released;
}

double NewtonSolver::sliding_residual_squared() const {
  double sum = 0.0;
  for (size_t k = 0; k < sliding_.size(); ++k) {
    if (sliding_[k].stop != 0) continue;
    const double r = sliding_terms_[k].residual_sigma;
    sum += r * r;
  }
  return sum;
}

bool NewtonSolver::sliding_constraints_hold() const {
  const double position_tolerance = settings_.increment_tolerance * system_.model().length();
  for (const SlidingTerms& t : sliding_terms_) {
    if (t.g.head<3>().cwiseAbs().maxCoeff() > position_tolerance) return false;
    for (int i = 3; i < t.rows; ++i) {
      if (std::abs(t.g[i]) > settings_.increment_tolerance) return false;
    }
  }
  return true;
}

void NewtonSolver::reactions(const Eigen::VectorXd& u, const Constraints& constraints,
                             std::vector<NodeReaction>& out) const {
  out.clear();
  for (int a = 0; a < constraints.nodes(); ++a) {
    const NodeConstraint& c = constraints.node(a);
    if (!c.any()) continue;
    const int x0 = position_dof(a);
    const int t0 = tangent_dof(a);
    NodeReaction reaction;
    reaction.node = a;
    if (any_prescribed(c, kPositionOffset)) reaction.force_N = residual_.segment<3>(x0);
    if (any_prescribed(c, kTangentOffset)) {
      // The tangent rows carry g = (M x t) / |t|^2, so t x g is the bending part of M.
      reaction.moment_Nm = Vec3(u.segment<3>(t0)).cross(Vec3(residual_.segment<3>(t0)));
    }
    if (c.prescribed[local_twist_dof()] && system_.model().torsion()) {
      // The reference triads sit at the current tangents (assemble_at), where a virtual rotation
      // dtheta of the node's cross-section moves the tangent by dtheta x t and the twist by
      // dtheta . t_hat: the twist row is the moment's component along t_hat.
      reaction.torque_Nm = residual_[twist_dof(a)];
      reaction.moment_Nm += reaction.torque_Nm * Vec3(u.segment<3>(t0)).normalized();
    }
    out.push_back(reaction);
  }
}

}  // namespace wiresim
