// Fine meshes converge at default settings: the residual's round-off floor includes bending
// (newton.cc), which dominates once elements are shorter than the section's radius.
#include <cstdio>

#include <gtest/gtest.h>

#include "beam/dof_layout.h"
#include "solver/cable_system.h"
#include "solver/newton.h"
#include "solver/step_control.h"

namespace wiresim {
namespace {

constexpr double kLength_m = 4.0, kWeight_N_m = 57.0;
constexpr int kLoadSteps = 20;

struct HangingResult {
  bool converged = true;
  int iterations = 0;
  Vec3 tip_m = Vec3::Zero();
  Vec3 clamp_force_N = Vec3::Zero();
};

// A heavy cantilever (r = 20 mm, E = 1e7 Pa: EI = 1.26 N m^2, qL^3/EI = 2900) clamped
// horizontally at the origin and loaded with its weight in 20 equal steps.
HangingResult hang(int elements) {
  const CableModel model(Section::circular(1e7, 0.02), kLength_m, elements);
  CableSystem system(model);
  Loads loads;
  loads.line_loads.push_back({[](double) { return Vec3(0.0, 0.0, -kWeight_N_m); }});
  NewtonSolver newton(system, NewtonSettings{});
  StepController stepper(newton, model.dofs());
  Constraints constraints(model.nodes());
  constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  const StepSetup setup = [&](double factor, Constraints&) { system.set_loads(loads, factor); };
  HangingResult result;
  for (int k = 1; k <= kLoadSteps && result.converged; ++k) {
    const StepOutcome step =
        stepper.advance(u, double(k - 1) / kLoadSteps, double(k) / kLoadSteps, setup, constraints);
    result.iterations += step.iterations;
    result.converged = step.converged;
  }
  result.tip_m = u.segment<3>(position_dof(elements));
  std::vector<NodeReaction> reactions;
  newton.reactions(u, constraints, reactions);
  if (!reactions.empty()) result.clamp_force_N = reactions.front().force_N;
  return result;
}

TEST(LongCable, TenThousandElementsConvergeAtDefaultSettings) {
  const HangingResult coarse = hang(1000);
  const HangingResult fine = hang(10000);
  ASSERT_TRUE(coarse.converged);
  ASSERT_TRUE(fine.converged);
  // The cable hangs almost straight down from the clamp (qL^3/EI = 2900): the tip is far below.
  EXPECT_LT(fine.tip_m.z(), -0.8 * kLength_m);
  // Mesh convergence: cubic Hermite positions converge like h^4, so 1000 and 10 000 elements
  // agree far below a micrometre; what is left is the solver's tolerance.
  const double difference_m = (fine.tip_m - coarse.tip_m).norm();
  EXPECT_LT(difference_m, 1e-6 * kLength_m);
  // Equilibrium: the clamp carries the whole weight, to the residual tolerance.
  const double weight_N = kWeight_N_m * kLength_m;
  EXPECT_NEAR(fine.clamp_force_N.z(), weight_N, 1e-6 * weight_N);
  EXPECT_NEAR(fine.clamp_force_N.x(), 0.0, 1e-6 * weight_N);
  std::printf(
      "[ measured ] 10 000 elements: %d Newton iterations in %d load steps, tip %.9f %.9f m "
      "(1000 elements: %.9f %.9f m, difference %.2e m), clamp force %.9f N of %.3f N\n",
      fine.iterations, kLoadSteps, fine.tip_m.x(), fine.tip_m.z(), coarse.tip_m.x(),
      coarse.tip_m.z(), difference_m, fine.clamp_force_N.z(), weight_N);
}

}  // namespace
}  // namespace wiresim
