// Newton-Raphson for one step of a cable: load or displacement control.
#pragma once

#include <array>
#include <limits>

#include <Eigen/Core>

#include "solver/band_matrix.h"
#include "solver/band_solver.h"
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
  // kAutomatic (the default) takes the smallest feature size of the contact bodies at each
  // solve (no limit without contact); +infinity turns limiting off.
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

enum class NewtonOutcome { kConverged, kMaxIterations, kNonFinite, kSingular };

const char* describe(NewtonOutcome outcome);

struct NewtonReport {
  NewtonOutcome outcome = NewtonOutcome::kMaxIterations;
  int iterations = 0;            // linear solves, predictor included
  int limited_iterations = 0;    // iterations whose increment was scaled down
  int line_searches = 0;         // iterations whose update the line search shortened
  int negative_eigenvalues = 0;  // at the converged state; -1 unknown, 0 stable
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

// Reaction of the supports on the cable at a constrained node, global frame.
struct NodeReaction {
  int node = 0;
  Vec3 force_N = Vec3::Zero();
  Vec3 moment_Nm = Vec3::Zero();  // bending moment only: the model carries no torsion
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

  // Global residual at the last state solve() evaluated; at convergence the negated support
  // reactions are its prescribed rows.
  [[nodiscard]] const Eigen::VectorXd& residual() const { return residual_; }

  // Support reactions at every node with a prescribed DOF, from the residual at u (which must be
  // the state of the last solve()).
  void reactions(const Eigen::VectorXd& u, const Constraints& constraints,
                 std::vector<NodeReaction>& out) const;

 private:
  void to_local(const Constraints& constraints);
  double weighted_norm(const Eigen::VectorXd& v, const Constraints& constraints, bool free) const;
  double limit_increment();
  double line_search(const Eigen::VectorXd& u);
  bool shift_to_positive_definite(const Constraints& constraints);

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
};

}  // namespace wiresim
