#include "solver/step_control.h"

#include <numbers>

#include <gtest/gtest.h>

#include "beam/dof_layout.h"

namespace wiresim {
namespace {

// An end moment that rolls a cantilever into a full circle cannot be applied in one step with
// a tight iteration limit; the controller cuts the step and still reaches it.
TEST(StepControl, CutsBackAndReachesTheEnd) {
  const double length = 1.0, ei = 1.0;
  const CableModel model(Section::from_stiffness(1e4, ei, 0.01), length, 32);
  CableSystem system(model);
  Loads loads;
  loads.point_moments.push_back({32, Vec3(0.0, 0.0, 1.5 * std::numbers::pi * ei / length)});
  NewtonSettings settings;
  settings.max_iterations = 6;
  NewtonSolver newton(system, settings);
  StepControlSettings control;
  control.follow_path_after_cutbacks = -1;  // cutbacks only (path following: path_test.cc)
  StepController stepper(newton, model.dofs(), control);
  Constraints constraints(model.nodes());
  constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  const StepSetup setup = [&](double f, Constraints&) { system.set_loads(loads, f); };
  const StepOutcome outcome = stepper.advance(u, 0.0, 1.0, setup, constraints);
  ASSERT_TRUE(outcome.converged);
  EXPECT_GT(outcome.cutbacks, 0);
  EXPECT_GT(outcome.substeps, 1);
  // Three quarters of a circle of radius rho = L / (1.5 pi): the tip is at (-rho, rho).
  const double rho = length / (1.5 * std::numbers::pi);
  const Vec3 tip = u.segment<3>(position_dof(32));
  // (Hermite discretisation error at 0.15 rad per element is a few 1e-6.)
  EXPECT_NEAR(tip.x(), -rho, 1e-5);
  EXPECT_NEAR(tip.y(), rho, 1e-5);
}

TEST(StepControl, FailureRestoresTheLastConvergedState) {
  const CableModel model(Section::from_stiffness(1e4, 1.0, 0.01), 1.0, 8);
  CableSystem system(model);
  Loads loads;
  loads.point_moments.push_back({8, Vec3(0.0, 0.0, 1.5 * std::numbers::pi)});
  NewtonSettings settings;
  settings.max_iterations = 2;
  NewtonSolver newton(system, settings);
  StepControlSettings control;
  control.max_cutbacks = 1;
  control.follow_path_after_cutbacks = -1;
  StepController stepper(newton, model.dofs(), control);
  Constraints constraints(model.nodes());
  constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  const Eigen::VectorXd start = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  Eigen::VectorXd u = start;
  const StepSetup setup = [&](double f, Constraints&) { system.set_loads(loads, f); };
  const StepOutcome outcome = stepper.advance(u, 0.0, 1.0, setup, constraints);
  EXPECT_FALSE(outcome.converged);
  EXPECT_EQ(outcome.reached, 0.0);
  EXPECT_EQ(outcome.cutbacks, 1);
  EXPECT_EQ((u - start).norm(), 0.0);
}

// A clamped-clamped strip whose ends were pushed 10 % together stands as an arch. A downward
// force at its crown beyond the arch's limit load has no equilibrium near the arch: only the
// inverted one. Load control reaches the limit point, bisects to the finest level, and there the
// snap-through budget carries the strip across.
class SnapThrough : public ::testing::Test {
 protected:
  static constexpr int kElements = 16;
  static constexpr int kCrown = kElements / 2;

  SnapThrough() : model(Section::from_stiffness(1e4, 1.0, 0.01), 1.0, kElements), system(model) {
    settings.stabilise = true;
    constraints = Constraints(model.nodes());
    constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  }

  // Pushes the right end from x = 1 to x = 0.9 under a small upward imperfection load.
  Eigen::VectorXd arch(NewtonSolver& newton) {
    Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
    Loads up;
    up.line_loads.push_back({[](double) { return Vec3(0.0, 0.0, 0.01); }});
    StepController stepper(newton, model.dofs());
    const StepSetup push = [&](double tau, Constraints& c) {
      c.release(kElements);
      c.clamp(kElements, Vec3(1.0 - 0.1 * tau, 0.0, 0.0), Vec3::UnitX());
      system.set_loads(up, 1.0);
    };
    EXPECT_TRUE(stepper.advance(u, 0.0, 1.0, push, constraints).converged);
    return u;
  }

  StepOutcome press(NewtonSolver& newton, const StepControlSettings& control, Eigen::VectorXd& u) {
    Loads down;
    down.point_forces.push_back({kCrown, Vec3(0.0, 0.0, -kForce_N)});
    StepController stepper(newton, model.dofs(), control);
    const StepSetup setup = [&](double f, Constraints&) { system.set_loads(down, f); };
    StepOutcome total;
    for (int k = 1; k <= 10; ++k) {
      total = stepper.advance(u, 0.1 * (k - 1), 0.1 * k, setup, constraints);
      if (!total.converged) break;
      snaps += total.snap_throughs;
    }
    return total;
  }

  static constexpr double kForce_N = 400.0;  // EI / L^2 = 1 N
  CableModel model;
  CableSystem system;
  NewtonSettings settings;
  Constraints constraints;
  int snaps = 0;
};

TEST_F(SnapThrough, WithoutTheBudgetTheStepFailsAtTheLimitPoint) {
  NewtonSolver newton(system, settings);
  Eigen::VectorXd u = arch(newton);
  ASSERT_GT(u[position_dof(kCrown, 2)], 0.1);  // the arch stands about 0.2 m high
  StepControlSettings control;
  control.snap_iterations = 0;
  const StepOutcome outcome = press(newton, control, u);
  EXPECT_FALSE(outcome.converged);
  EXPECT_EQ(snaps, 0);
  // The arch carries some of the force (about 60 N) before its limit point.
  EXPECT_GT(outcome.reached, 0.1);
  EXPECT_LT(outcome.reached, 1.0);
  EXPECT_GT(u[position_dof(kCrown, 2)], 0.0);  // still the (last converged) arch
}

TEST_F(SnapThrough, TheBudgetCarriesTheStripToTheInvertedArch) {
  NewtonSolver newton(system, settings);
  Eigen::VectorXd u = arch(newton);
  StepControlSettings control;
  control.snap_iterations = 2000;
  const StepOutcome outcome = press(newton, control, u);
  ASSERT_TRUE(outcome.converged);
  EXPECT_EQ(snaps, 1);
  EXPECT_LT(u[position_dof(kCrown, 2)], -0.1);  // inverted
  // Equilibrium: the two clamps carry the whole crown force.
  std::vector<NodeReaction> reactions;
  newton.reactions(u, constraints, reactions);
  ASSERT_EQ(reactions.size(), 2U);
  EXPECT_NEAR(reactions[0].force_N.z() + reactions[1].force_N.z(), kForce_N, 1e-6 * kForce_N);
  // Symmetric about the crown.
  for (int i = 0; i <= kElements; ++i) {
    const Vec3 p = u.segment<3>(position_dof(i));
    const Vec3 mirror = u.segment<3>(position_dof(kElements - i));
    EXPECT_NEAR(p.z(), mirror.z(), 1e-6) << "node " << i;
  }
}

}  // namespace
}  // namespace wiresim
