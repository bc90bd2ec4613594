#include "solver/step_control.h"

#include <gtest/gtest.h>

#include <numbers>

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
  StepController stepper(newton, model.dofs());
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
  const Vec3 tip = u.segment<3>(kDofsPerNode * 32);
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

}  // namespace
}  // namespace wiresim
