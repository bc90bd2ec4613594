// Adaptive stepping: cut a step that does not converge, grow back after easy steps.
#pragma once

#include <functional>
#include <limits>

#include <Eigen/Core>

#include "solver/constraints.h"
#include "solver/newton.h"

namespace wiresim {

struct StepControlSettings {
  int max_cutbacks = 10;    // halvings of one step before giving up (1/1024 of the step)
  int easy_iterations = 5;  // a sub-step converging in at most this many iterations is easy
  int easy_to_grow = 2;     // consecutive easy sub-steps before the sub-step size doubles
  // Start each sub-step from the previous sub-step's change, scaled to the new size (a secant
  // predictor along the path). On a smooth path the first Newton iterate is then second-order
  // accurate in the step size, which saves about one iteration per step.
  bool extrapolate = true;
  // A sub-step that still fails at the finest level is taken to be a limit point: past it there
  // is no equilibrium nearby and the cable snaps through to another one. Newton with
  // NewtonSettings::stabilise descends the energy towards it, but the way is long (a loop
  // travelling tens of centimetres), so that sub-step gets this many iterations. 0 turns this
  // off, as does a Newton solver without stabilise (its iterates need not descend).
  int snap_iterations = 0;
  // A sub-step of a load-controlled path (one whose setup moves no prescribed DOF) that failed
  // after this many halvings is taken along the equilibrium path by arc-length continuation
  // (NewtonSolver::follow_path) instead: past a critical point load control finds the stable
  // branch only in tiny steps, or not at all. -1 turns it off.
  int follow_path_after_cutbacks = 1;
  // On such a path, an attempt whose tangent was indefinite in this many iterations stops there
  // and the path is followed at once (load control heads for no equilibrium past a critical point).
  int indefinite_iterations_before_path = 5;
};

// StepSetup (solver/newton.h) is called with tau increasing, except after a cut, when it is
// called again with a smaller tau than the failed one, and along a followed path, where tau may
// turn back.

struct StepOutcome {
  bool converged = false;
  int iterations = 0;  // Newton iterations over all sub-steps, failed attempts included
  int substeps = 0;    // converged sub-steps
  int cutbacks = 0;
  // Uzawa updates of the contact multipliers over all sub-steps, failed attempts included (each
  // one's iterations are in `iterations`).
  int augmentations = 0;
  int snap_throughs = 0;  // sub-steps that converged only with the snap-through iteration budget
  // Sub-steps taken by arc-length continuation, their path steps and the limit points the path
  // passed (where the load turned back).
  int followed_paths = 0;
  int path_steps = 0;
  int limit_points = 0;
  // Bifurcations the paths crossed; the first lies between the path parameters critical_from
  // and critical_to (NaN: none).
  int bifurcations = 0;
  double critical_from = std::numeric_limits<double>::quiet_NaN();
  double critical_to = std::numeric_limits<double>::quiet_NaN();
  // Newton iterations whose tangent (before any stabilising shift) had a negative eigenvalue:
  // the step passed a critical point, or started from one.
  int indefinite_iterations = 0;
  double reached = 0.0;  // tau of the last converged sub-step
  NewtonReport last;     // the last Newton report (the failing one on failure)
};

// Advances a converged state u from tau = from to tau = to. When Newton fails on a sub-step, u
// is restored and the sub-step halved; after easy sub-steps it doubles again, up to the whole
// interval. At the finest level a failing sub-step gets one more, long attempt (a snap-through,
// see snap_iterations). On failure u is the last converged state, at tau = reached.
class StepController {
 public:
  StepController(NewtonSolver& newton, int dofs, const StepControlSettings& settings = {});

  StepOutcome advance(Eigen::VectorXd& u, double from, double to, const StepSetup& setup,
                      Constraints& constraints);

  // Forgets the previous sub-step, so the next one is not extrapolated: call it where the path
  // changes character (between the phases of a run) or after the state was changed from outside.
  void reset_history() { has_history_ = false; }

 private:
  NewtonSolver& newton_;
  StepControlSettings settings_;
  Eigen::VectorXd backup_;
  Eigen::VectorXd previous_change_;
  double previous_size_ = 0.0;
  bool has_history_ = false;
};

}  // namespace wiresim
