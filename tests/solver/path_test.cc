// Arc-length continuation through a bifurcation (NewtonSolver::follow_path, StepController):
// the Euler column past its buckling load, against the closed-form elastica.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "beam/dof_layout.h"
#include "solver/step_control.h"

namespace wiresim {
namespace {

constexpr double kLength = 1.0, kEI = 1.0, kEA = 1e6;
constexpr int kElements = 32;
const double kEulerLoad = std::numbers::pi * std::numbers::pi * kEI / (4.0 * kLength * kLength);

// The column clamped at the origin along +x, a tip force (-factor P_E, lean factor P_E 1e-6, 0)
// ramped in five load steps with the run's settings.
struct Column {
  CableModel model{Section::from_stiffness(kEA, kEI, 0.01), kLength, kElements};
  CableSystem system{model};
  NewtonSolver newton;
  StepController stepper;
  Constraints constraints{model.nodes()};
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  Loads loads;

  Column(double factor, double lean, const StepControlSettings& control)
      : newton(system, stabilised()), stepper(newton, model.dofs(), control) {
    constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
    system.reset_references(u);
    const double p = factor * kEulerLoad;
    loads.point_forces.push_back({kElements, Vec3(-p, lean * 1e-6 * p, 0.0)});
  }
  static NewtonSettings stabilised() {
    NewtonSettings s;
    s.stabilise = true;
    return s;
  }
  static StepControlSettings run_control() {
    StepControlSettings s;
    s.snap_iterations = 1000;
    return s;
  }
  // Ramps the load; the outcomes of the steps summed, converged only when all are.
  StepOutcome ramp() {
    const StepSetup setup = [&](double tau, Constraints&) { system.set_loads(loads, tau); };
    StepOutcome total;
    total.converged = true;
    for (int k = 1; k <= 5; ++k) {
      const StepOutcome step = stepper.advance(u, 0.2 * (k - 1), 0.2 * k, setup, constraints);
      total.iterations += step.iterations;
      total.followed_paths += step.followed_paths;
      if (total.bifurcations == 0 && step.bifurcations > 0) {
        total.critical_from = step.critical_from;
        total.critical_to = step.critical_to;
      }
      total.bifurcations += step.bifurcations;
      total.last = step.last;
      if (!step.converged) {
        total.converged = false;
        break;
      }
    }
    return total;
  }
  [[nodiscard]] Vec3 tip() const { return u.segment<3>(position_dof(kElements)); }
};

// Inextensible closed form: L sqrt(P/EI) = K(k); tip (2E/K - 1) L along, 2 k L / K across.
Eigen::Vector2d closed_form_tip(double factor) {
  const double wave = kLength * std::sqrt(factor * kEulerLoad / kEI);
  double lo = 0.0, hi = 1.0 - 1e-15;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::comp_ellint_1(mid) < wave ? lo : hi) = mid;
  }
  const double k = 0.5 * (lo + hi), first = std::comp_ellint_1(k);
  return {(2.0 * std::comp_ellint_2(k) / first - 1.0) * kLength, 2.0 * k * kLength / first};
}

TEST(PathFollowing, TheColumnBucklesOntoTheStableBranchTheImperfectionLeansTo) {
  for (double factor : {1.5, 3.0}) {
    Column column(factor, 1.0, Column::run_control());
    const StepOutcome outcome = column.ramp();
    ASSERT_TRUE(outcome.converged) << factor;
    EXPECT_GE(outcome.followed_paths, 1);
    EXPECT_EQ(outcome.bifurcations, 1);
    // The switch happened between two path points that span the critical load factor 1/factor.
    EXPECT_LT(outcome.critical_from, 1.0 / factor);
    EXPECT_GE(outcome.critical_to, 1.0 / factor);
    EXPECT_EQ(outcome.last.negative_eigenvalues, 0);
    const Eigen::Vector2d exact = closed_form_tip(factor);
    // Extensibility (P / EA < 1e-5) and the 1e-6 imperfection move the tip by a few 1e-6 L.
    EXPECT_NEAR(column.tip().x(), exact.x(), 1e-5) << factor;
    EXPECT_NEAR(column.tip().y(), exact.y(), 1e-5) << factor;
    EXPECT_NEAR(column.tip().z(), 0.0, 1e-12);
  }
}

TEST(PathFollowing, TheOtherImperfectionBucklesItTheOtherWay) {
  Column column(1.5, -1.0, Column::run_control());
  ASSERT_TRUE(column.ramp().converged);
  EXPECT_NEAR(column.tip().y(), -closed_form_tip(1.5).y(), 1e-5);
}

TEST(PathFollowing, StabilisedLoadControlAloneGetsThereInTinySteps) {
  // Without the path, the Levenberg-Marquardt shift scaled to the lowest eigenvalue lets load
  // control reach the buckled branch too, but only after many halvings of the critical step.
  StepControlSettings control = Column::run_control();
  control.follow_path_after_cutbacks = -1;
  Column column(1.5, 1.0, control);
  Column followed(1.5, 1.0, Column::run_control());
  const StepOutcome alone = column.ramp();
  const StepOutcome path = followed.ramp();
  ASSERT_TRUE(alone.converged);
  ASSERT_TRUE(path.converged);
  EXPECT_EQ(alone.followed_paths, 0);
  EXPECT_NEAR((column.tip() - followed.tip()).norm(), 0.0, 1e-6);
  EXPECT_LT(path.iterations, alone.iterations);
}

TEST(PathFollowing, APrescribedMotionIsNotFollowed) {
  Column column(0.5, 1.0, Column::run_control());
  column.newton.save_history();
  const Eigen::VectorXd start = column.u;
  const StepSetup push = [&](double tau, Constraints& c) {
    c.release(kElements);
    c.pin(kElements, Vec3(kLength - 0.1 * tau, 0.0, 0.0));
  };
  const PathReport path =
      column.newton.follow_path(column.u, 0.0, 1.0, 0.1, push, column.constraints);
  EXPECT_FALSE(path.applicable);
  EXPECT_FALSE(path.converged);
  EXPECT_EQ(path.iterations, 0);
  EXPECT_EQ((column.u - start).norm(), 0.0);
}

}  // namespace
}  // namespace wiresim
