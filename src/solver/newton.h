// Newton-Raphson for one step of a cable: load or displacement control.
#pragma once

#include <array>
#include <functional>
#include <limits>

#include <Eigen/Core>

#include "solver/band_matrix.h"
#include "solver/band_solver.h"
#include "solver/bordered_solve.h"
#include "solver/cable_system.h"
#include "solver/constraints.h"

namespace wiresim {

struct NewtonSettings {
  static constexpr int kMaxIterations = 10000;
  int max_iterations = 30;  // 1 ... kMaxIterations
  // Converged when, after an update, the free residual is below residual_tolerance times the
  // force scale of the step AND the update itself was below increment_tolerance (positions
  // relative to the cable length, tangents absolute). The force scale is the largest of the
  // dead-load vector, the support reactions and EI/L^2 (all in the norm of weighted_norm()), so
  // the tolerance means the same for a 1 mm signal cable and a 60 mm dress pack.
  double residual_tolerance = 1e-8;
  double increment_tolerance = 1e-6;
  // Increment limiting (thesis 6.2): an update that moves a node or element midpoint by more than
  // this is scaled down to it, so the cable cannot jump through a body between two iterations.
  // It applies to every update, the displacement-control predictor included (the rest of the
  // prescribed motion is then applied by the next iterations).
  // kAutomatic (the default) takes the smallest feature size of the contact bodies plus the
  // cable radius at each solve (no limit without contact); +infinity turns limiting off.
  static constexpr double kAutomatic = -1.0;
  double max_increment_m = kAutomatic;
  // Backtracking (Armijo) on the total energy, for iterations without prescribed increments of a
  // cable in contact while the residual is still large (see newton.cc).
  bool line_search = true;
  // Where the free tangent is indefinite (past a limit point, a loop snapping through), shift
  // it to positive definite (Levenberg-Marquardt) so the update descends the energy towards a
  // stable equilibrium. Off by default: a benchmark may want to converge to an unstable one.
  bool stabilise = false;
  // Count negative eigenvalues of the free tangent at the converged state (one extra
  // factorisation per step).
  bool check_stability = true;
};

enum class NewtonOutcome {
  kConverged,
  kMaxIterations,
  kNonFinite,
  kSingular,
  kOutOfDomain,
  kIndefinite  // the tangent stayed indefinite for the iterations allowed (see solve())
};

const char* describe(NewtonOutcome outcome);

struct NewtonReport {
  NewtonOutcome outcome = NewtonOutcome::kMaxIterations;
  int iterations = 0;          // linear solves, predictor included
  int limited_iterations = 0;  // iterations whose increment was scaled down
  int line_searches = 0;       // iterations whose update the line search shortened
  // Uzawa updates of the contact multipliers (augmented Lagrangian): each one restarts the
  // iterations from the converged state; `iterations` counts those that follow it too.
  int augmentations = 0;
  int negative_eigenvalues = 0;  // at the converged state; -1 unknown, 0 stable
  // Iterations whose tangent had a negative eigenvalue before any stabilising shift.
  int indefinite_iterations = 0;
  double force_scale_N = 0.0;
  // Relative free residual after each of the first kHistory updates: history[0] after the
  // predictor.
  static constexpr int kHistory = 64;
  std::array<double, kHistory> history{};
  // Size of each of those updates (max norm; positions relative to the cable length).
  std::array<double, kHistory> increments{};
  double relative_residual = 0.0;  // after the last update
  [[nodiscard]] bool converged() const { return outcome == NewtonOutcome::kConverged; }
};

// Sets up the problem at path parameter tau (time, or load factor): the constraints, and through
// the caller's own objects the loads and body poses (see solver/step_control.h).
using StepSetup = std::function<void(double tau, Constraints& constraints)>;

// The outcome of follow_path().
struct PathReport {
  // False when the path cannot be followed by continuation here: tau moves a prescribed DOF (a
  // displacement-controlled phase), the cable has sliding attachments, or the start is not a
  // stable equilibrium.
  bool applicable = true;
  bool converged = false;         // reached the target and converged there
  int iterations = 0;             // linear solves along the path and at the target
  int path_steps = 0;             // converged arc-length steps
  int limit_points = 0;           // where tau turned back (the load passed a maximum or minimum)
  int indefinite_iterations = 0;  // as NewtonReport's, over the path and the final solve
  // Bifurcations the path crossed (the count of negative eigenvalues grew between two points
  // without a turn in tau), each followed by a switch onto the branch the loads push towards;
  // the first one lies between the load factors critical_from and critical_to.
  int bifurcations = 0;
  double critical_from = std::numeric_limits<double>::quiet_NaN();
  double critical_to = std::numeric_limits<double>::quiet_NaN();
  NewtonReport last;  // the final solve at the target (or the last corrector's)
};

// Reaction of the supports on the cable at a constrained node, global frame.
struct NodeReaction {
  int node = 0;
  Vec3 force_N = Vec3::Zero();
  // Bending moment plus the torque about the unit nodal tangent (torque_Nm times it; 0 for the
  // torsion-free model or a node whose twist is free).
  Vec3 moment_Nm = Vec3::Zero();
  double torque_Nm = 0.0;
};

// Solves r(u) = 0 on the free DOFs of one cable with the constraints of the step.
//
// The first iteration is the displacement-control predictor: it applies the whole prescribed
// increment (targets minus current values, in the nodes' bases) and solves the free DOFs with
// K_ff du_f = -r_f - K_fp du_p. Later iterations keep the prescribed DOFs. Work arrays are
// allocated once in the constructor: solve() never allocates.
class NewtonSolver {
 public:
  NewtonSolver(CableSystem& system, const NewtonSettings& settings);

  [[nodiscard]] const NewtonSettings& settings() const { return settings_; }
  void set_max_increment(double max_increment_m) { settings_.max_increment_m = max_increment_m; }

  // Iterates from u (overwritten with the result), at most settings().max_iterations times, or
  // iteration_limit times when that is given (1 ... kMaxIterations). On failure u holds the
  // last iterate; the caller restores it (the step controller does).
  NewtonReport solve(Eigen::VectorXd& u, const Constraints& constraints);
  NewtonReport solve(Eigen::VectorXd& u, const Constraints& constraints, int iteration_limit);
  // As above, but gives up (kIndefinite) once indefinite_limit iterations met a tangent with a
  // negative eigenvalue: a load step whose path the caller can follow instead
  // (load_controlled()) need not spend its whole budget where no equilibrium is near.
  NewtonReport solve(Eigen::VectorXd& u, const Constraints& constraints, int iteration_limit,
                     int indefinite_limit);
  // Whether the step set up in constraints only changes loads from u: no prescribed DOF moves
  // and no attachment slides, so follow_path() can take it.
  [[nodiscard]] bool load_controlled(const Eigen::VectorXd& u, const Constraints& constraints);

  // Arc-length continuation (solver/newton_path.cc) of a load-controlled path: from u, converged
  // at tau, along the equilibrium path r(u, tau) = 0 in steps of the arc length
  // sqrt(|du|^2 + dtau^2) (positions relative to the cable length, tangents and twists absolute),
  // each a predictor along the path's tangent and Newton corrections in the plane normal to it,
  // until tau reaches target; there it solves by load control. Where load control has no nearby
  // equilibrium -- a column just past its buckling load, whose deflection grows like the square
  // root of the excess load, or a load that passes a maximum -- the path goes around. first_arc
  // is the first step's arc length. setup(tau) must change only loads and contact (no prescribed
  // motion). Uses the history's path slot; on failure the caller restores u and its history
  // (restore_history()), as after a failed solve().
  PathReport follow_path(Eigen::VectorXd& u, double tau, double target, double first_arc,
                         const StepSetup& setup, Constraints& constraints);

  // The history of the state (the system's reference triads, the sliding unknowns): save with a
  // state the caller may restore, restore with it.
  void save_history() {
    system_.save_references(HistorySlot::kStep);
    saved_sliding_ = sliding_;
  }
  void restore_history() {
    system_.restore_references(HistorySlot::kStep);
    sliding_ = saved_sliding_;
  }

  // The unknowns of the sliding attachments (solver/sliding.h), one per
  // Constraints::sliding(k): set them when the sliding starts (their arc lengths, multipliers
  // and stops as a first guess); solve() updates them with u.
  void set_sliding(const std::vector<SlidingUnknowns>& unknowns);
  [[nodiscard]] const std::vector<SlidingUnknowns>& sliding() const { return sliding_; }
  // The terms of each sliding attachment at the state of the last solve(): the support force on
  // the cable is -multiplier_effective.head<3>(); at a stop, -residual_sigma / |tangent_W| is
  // the stop's force along the cable (residual_sigma is per unit of reference arc length).
  [[nodiscard]] const std::vector<SlidingTerms>& sliding_terms() const { return sliding_terms_; }

  // Global residual at the last state solve() evaluated; at convergence the negated support
  // reactions are its prescribed rows.
  [[nodiscard]] const Eigen::VectorXd& residual() const { return residual_; }

  // Support reactions at every node with a prescribed DOF, from the residual at u (which must be
  // the state of the last solve()).
  void reactions(const Eigen::VectorXd& u, const Constraints& constraints,
                 std::vector<NodeReaction>& out) const;

 private:
  // Force scales of a step, fixed while it iterates (see NewtonSettings::residual_tolerance).
  struct Scales {
    double dead_load_N = 0.0;  // weighted_norm() of the free dead-load rows
    double bending_N = 0.0;    // EI / L^2
  };

  // The steps of one solve(), in order. All work in the preallocated members; none allocates.
  // Reference triads to u, then residual and tangent at u (rotated to the nodes' bases). False
  // when u is outside the elements' domain (std::domain_error: a tangent turned antiparallel).
  [[nodiscard]] bool assemble_at(const Eigen::VectorXd& u, const Constraints& constraints);
  [[nodiscard]] Scales scales(const Constraints& constraints) const;
  // A clamp whose direction moved: turns the nodal tangent of u to the new direction, keeping its
  // magnitude (the free nodal stretch).
  static void turn_clamped_tangents(Eigen::VectorXd& u, const Constraints& constraints);
  // Rotates residual_ and tangent_ into the nodes' constraint bases (local_residual_, tangent_
  // in place).
  void to_local(const Constraints& constraints);
  // What is left of node a's prescribed twist at u (rad).
  [[nodiscard]] double twist_left(const Eigen::VectorXd& u, const NodeConstraint& c, int a) const;
  // prescribed_step_ = what is left between the targets and u, in the nodes' bases; true when
  // any of it is non-zero. The first iteration (the predictor) applies it all; later ones see
  // zero unless increment limiting cut an earlier update short, and then finish the motion.
  bool prescribe_increments(const Eigen::VectorXd& u, const Constraints& constraints);
  // step_ = -r_f - K_fp du_p on the free rows, du_p on the prescribed ones.
  void set_right_hand_side(const Constraints& constraints, bool any_prescribed_step);
  // Replaces the prescribed rows and columns of tangent_ by the identity's.
  void fix_prescribed_rows(const Constraints& constraints);
  // Factors tangent_; with settings().stabilise and may_shift, shifts it to positive definite
  // when it is singular or indefinite. False when no factorisation could be had.
  bool factorize(const Constraints& constraints, bool may_shift);
  bool shift_to_positive_definite(const Constraints& constraints);
  // Adds mu - tangent_shift_ to the free diagonal of tangent_ for growing and shrinking trial
  // shifts mu until is_stable() holds for one just above -lambda_min (see newton.cc); leaves
  // tangent_ shifted by tangent_shift_ and factorised. False when no shift up to 10^3 of the
  // largest diagonal entry is stable.
  template <class ShiftIsStable>
  bool stabilising_shift(const Constraints& constraints, ShiftIsStable&& is_stable);
  void shift_free_diagonal(const Constraints& constraints, double delta);
  [[nodiscard]] double largest_diagonal() const;
  // Rotates the solved step_ from the nodes' bases back to global coordinates.
  void step_to_global(const Constraints& constraints) { to_global(constraints, step_); }
  static void to_global(const Constraints& constraints, Eigen::VectorXd& v);
  // The largest node or element-midpoint move an update may make, m (+infinity: no limit).
  [[nodiscard]] double increment_limit() const;
  // Largest move of a node or element midpoint in the update v (global), m.
  [[nodiscard]] double largest_midpoint_move(const Eigen::VectorXd& v) const;
  // Path following (newton_path.cc): the metric of the arc length, q = -dr/dtau at (u, tau)
  // in the nodes' bases (prescribed rows 0; false outside the elements' domain), the path
  // tangent there, and the corrector of one path step.
  [[nodiscard]] double path_dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  [[nodiscard]] bool load_rate(const Eigen::VectorXd& u, double tau, const StepSetup& setup,
                               Constraints& constraints);
  [[nodiscard]] bool path_tangent(const Constraints& constraints);
  // At a point past a bifurcation: the unstable mode as the path tangent (tau part 0).
  [[nodiscard]] bool unstable_mode(const Constraints& constraints);
  [[nodiscard]] bool correct_on_path(Eigen::VectorXd& u, double& tau, const Scales& scales,
                                     const StepSetup& setup, Constraints& constraints,
                                     NewtonReport& report);
  // Scales step_ down to the increment limit; returns the factor (1 when not limited).
  double limit_increment();
  // Whether this iteration's update goes through line_search().
  [[nodiscard]] bool wants_line_search(int iteration, const NewtonReport& report,
                                       bool any_prescribed_step) const;
  // Armijo backtracking along step_ from u; shortens step_, returns the factor applied.
  double line_search(const Eigen::VectorXd& u);
  // Records the residual and update of `iteration` in report; true when both are within
  // tolerance.
  bool converged(const Eigen::VectorXd& u, const Constraints& constraints, const Scales& scales,
                 int iteration, NewtonReport& report) const;
  // Largest move of a node's position in step_, m.
  [[nodiscard]] double largest_position_move() const;
  // Whether to try an Uzawa update of the contact multipliers after `iteration` (see solve()).
  [[nodiscard]] bool wants_augmentation(int iteration, bool converged,
                                        double relative_residual) const;
  // Adds the sliding attachments' terms to residual_ and tangent_ (global coordinates).
  void add_sliding_terms(const Eigen::VectorXd& u, const Constraints& constraints);
  // The border of the sliding unknowns in the nodes' bases (shift added to the arc lengths'
  // diagonal), its residual border_residual_ and, after the band solve of step_, the bordered
  // solution: step_ and border_step_. False when the Schur complement is singular.
  [[nodiscard]] bool solve_border(const Constraints& constraints, double shift);
  // With sliding attachments: factorises tangent_ and solves the bordered system from the
  // right-hand side in step_; with settings().stabilise and may_shift, shifts the primal
  // diagonal until the whole system is stable. False when no solution could be had.
  [[nodiscard]] bool solve_bordered(const Constraints& constraints, bool may_shift);
  // Negative eigenvalues of the bordered system beyond its multipliers' own, after solve_border.
  [[nodiscard]] int bordered_negative_eigenvalues() const;
  // Shortens step_ and border_step_ so that no arc length passes its travel or slides by more
  // than an element.
  void limit_to_travel(const Constraints& constraints);
  // Applies border_step_ to the sliding unknowns, stopping at the travel bounds.
  void update_sliding(const Constraints& constraints);
  // A stop whose force pulls the cable off it lets go; true when one did.
  bool release_stops(double force_scale_N);
  // Sum of squares of the free sliding residuals (N^2), and whether every constraint holds.
  [[nodiscard]] double sliding_residual_squared() const;
  [[nodiscard]] bool sliding_constraints_hold() const;
  // Size of step_: max norm, positions relative to the cable length, tangents and twists absolute.
  [[nodiscard]] double increment_size() const;
  // Negative eigenvalues of the free tangent_ (-1 when singular).
  int count_negative_eigenvalues(const Constraints& constraints);
  [[nodiscard]] double weighted_norm(const Eigen::VectorXd& v, const Constraints& constraints,
                                     bool free) const;

  CableSystem& system_;
  NewtonSettings settings_;
  SymmetricBandMatrix tangent_;
  BandSolver solver_;
  Eigen::VectorXd residual_;  // global
  Eigen::VectorXd local_residual_;
  Eigen::VectorXd prescribed_step_;
  Eigen::VectorXd product_;
  Eigen::VectorXd step_;   // the linear solve's right-hand side, then its solution
  Eigen::VectorXd trial_;  // line search trial state
  std::vector<SlidingUnknowns> sliding_;
  std::vector<SlidingUnknowns> saved_sliding_;
  std::vector<SlidingTerms> sliding_terms_;
  BorderedSolver bordered_;
  BorderVector border_residual_;  // dL/dsigma and g per sliding attachment
  BorderVector border_step_;
  Eigen::VectorXd right_hand_side_;  // step_ before a bordered solve (shifts solve it again)
  double tangent_shift_ = 0.0;       // on the free diagonal of tangent_ (stabilising_shift())
  bool indefinite_ = false;          // the last factorize()'s tangent before any shift
  // Path following: -dr/dtau and K^-1 of it (global), the unit path tangent (u part, tau part),
  // the previous one, and the state at the last converged path point.
  Eigen::VectorXd load_rate_;
  Eigen::VectorXd rate_solution_;
  Eigen::VectorXd path_tangent_u_;
  double path_tangent_tau_ = 0.0;
  Eigen::VectorXd previous_tangent_u_;
  double previous_tangent_tau_ = 0.0;
  Eigen::VectorXd path_start_;
};

}  // namespace wiresim
