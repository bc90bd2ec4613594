#include "solver/newton.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>

#include <gtest/gtest.h>

#include "beam/dof_layout.h"
#include "solver/step_control.h"

// Counts heap allocations while enabled, to check that the Newton loop allocates nothing.
// The replaced operator new and delete both use malloc/free; GCC's -Wmismatched-new-delete
// cannot see that once they are inlined into callers (seen in the -O2 sanitizer build).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace wiresim {
namespace {

struct Cantilever {
  CableModel model;
  CableSystem system;
  NewtonSolver newton;
  Constraints constraints;
  Loads loads;
  Eigen::VectorXd u;

  Cantilever(const Mat3& rotation, double force)
      : model(Section::from_stiffness(1e5, 1.0, 0.01), 1.0, 12),
        system(model),
        newton(system, NewtonSettings{}),
        constraints(model.nodes()) {
    constraints.clamp(0, Vec3(0.3, -0.2, 0.1), rotation * Vec3::UnitX());
    loads.point_forces.push_back({model.elements(), rotation * Vec3(0.0, -force, 0.0)});
    u = model.straight_state(Vec3(0.3, -0.2, 0.1), rotation * Vec3::UnitX());
  }

  bool solve(int steps) {
    StepController stepper(newton, model.dofs());
    const StepSetup setup = [&](double f, Constraints&) { system.set_loads(loads, f); };
    for (int k = 1; k <= steps; ++k) {
      if (!stepper.advance(u, double(k - 1) / steps, double(k) / steps, setup, constraints)
               .converged)
        return false;
    }
    return true;
  }
  Vec3 tip() const { return u.segment<3>(position_dof(model.elements())); }
};

// A clamp in an arbitrary direction gives the rotated solution of the clamp along +x (objectivity
// of the element and of the rotated nodal bases).
TEST(Newton, ClampInAnyDirectionIsObjective) {
  Cantilever reference(Mat3::Identity(), 3.0);
  ASSERT_TRUE(reference.solve(6));
  const Mat3 rotation =
      Eigen::AngleAxisd(1.1, Vec3(0.3, -0.7, 0.5).normalized()).toRotationMatrix();
  Cantilever rotated(rotation, 3.0);
  ASSERT_TRUE(rotated.solve(6));
  const Vec3 origin(0.3, -0.2, 0.1);
  EXPECT_LT((rotated.tip() - origin - rotation * (reference.tip() - origin)).norm(), 1e-9);
}

// The support reaction balances the applied load: force and moment about the clamp.
TEST(Newton, ReactionsBalanceTheLoad) {
  Cantilever c(Mat3::Identity(), 2.0);
  ASSERT_TRUE(c.solve(4));
  std::vector<NodeReaction> reactions;
  c.newton.reactions(c.u, c.constraints, reactions);
  ASSERT_EQ(reactions.size(), 1u);
  const Vec3 applied(0.0, -2.0, 0.0);
  EXPECT_LT((reactions[0].force_N + applied).norm(), 1e-7);
  const Vec3 arm = c.tip() - Vec3(0.3, -0.2, 0.1);
  EXPECT_LT((reactions[0].moment_Nm + arm.cross(applied)).norm(), 1e-7);
}

// Displacement control with clamps that turn: both ends and the middle node clamped on a circular
// arc of radius rho, reached in 10 steps from the straight cable. The exact solution is that arc
// (uniform moment, no force), whatever happened on the way.
TEST(Newton, TurningClampsReachTheCircularArc) {
  const double length = 2.0;
  const CableModel model(Section::from_stiffness(1e4, 1.0, 0.01), length, 16);
  CableSystem system(model);
  NewtonSolver newton(system, NewtonSettings{});
  StepController stepper(newton, model.dofs());
  Constraints constraints(model.nodes());
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  const double final_curvature = 1.2;  // 1/m: the arc turns by 2.4 rad
  auto arc = [](double kappa, double s) {
    if (kappa == 0.0) return Vec3(s, 0.0, 0.0);
    return Vec3(std::sin(kappa * s) / kappa, (1.0 - std::cos(kappa * s)) / kappa, 0.0);
  };
  const StepSetup setup = [&](double tau, Constraints& c) {
    const double kappa = tau * final_curvature;
    for (int node : {0, 8, 16}) {
      const double s = model.node_s(node);
      c.clamp(node, arc(kappa, s), Vec3(std::cos(kappa * s), std::sin(kappa * s), 0.0));
    }
  };
  for (int k = 1; k <= 10; ++k)
    ASSERT_TRUE(stepper.advance(u, (k - 1) / 10.0, k / 10.0, setup, constraints).converged);
  for (int node = 0; node < model.nodes(); ++node) {
    EXPECT_LT((u.segment<3>(position_dof(node)) - arc(final_curvature, model.node_s(node))).norm(),
              1e-6)
        << "node " << node;
  }
  // Hermite interpolation of a circle: curvature error O(h^2) at 0.15 rad per element.
  const BeamPoint p = model.element(2).evaluate(CableModel::element_dofs(u, 2), 0.3);
  EXPECT_NEAR(p.curvature_W.z(), final_curvature, 2e-3);
}

// Pinned-pinned beam under a small uniform load: mid-span deflection 5 w L^4 / (384 EI).
TEST(Newton, PinnedBeamMatchesLinearTheoryForSmallLoads) {
  const double length = 3.0, ei = 2.0, w = 1e-4;
  const CableModel model(Section::from_stiffness(1e6, ei, 0.01), length, 8);
  CableSystem system(model);
  Loads loads;
  loads.line_loads.push_back({[w](double) { return Vec3(0.0, -w, 0.0); }});
  system.set_loads(loads, 1.0);
  NewtonSolver newton(system, NewtonSettings{});
  Constraints constraints(model.nodes());
  constraints.pin(0, Vec3::Zero());
  constraints.fix_dof(8, local_position_dof(1), 0.0);
  constraints.fix_dof(8, local_position_dof(2), 0.0);
  constraints.fix_dof(4, local_tangent_dof(2),
                      0.0);  // out-of-plane rotation: nothing else holds it
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  ASSERT_TRUE(newton.solve(u, constraints).converged());
  const double expected = -5.0 * w * std::pow(length, 4) / (384.0 * ei);
  EXPECT_NEAR(u[position_dof(4, 1)] / expected, 1.0, 1e-4);
}

// Euler column: straight and compressed, stable below P_cr = pi^2 EI / L^2, unstable above.
TEST(Newton, ReportsUnstableEquilibriumAboveTheBucklingLoad) {
  const double length = 1.0, ei = 1.0;
  const double critical = std::numbers::pi * std::numbers::pi * ei / (length * length);
  for (double ratio : {0.5, 1.5}) {
    const CableModel model(Section::from_stiffness(1e5, ei, 0.01), length, 10);
    CableSystem system(model);
    Loads loads;
    loads.point_forces.push_back({10, Vec3(-ratio * critical, 0.0, 0.0)});
    system.set_loads(loads, 1.0);
    NewtonSolver newton(system, NewtonSettings{});
    Constraints constraints(model.nodes());
    constraints.pin(0, Vec3::Zero());
    constraints.fix_dof(10, local_position_dof(1), 0.0);
    constraints.fix_dof(10, local_position_dof(2), 0.0);
    constraints.fix_dof(0, local_tangent_dof(2),
                        0.0);  // no rigid spin about the column axis in the z tangent
    Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
    const NewtonReport report = newton.solve(u, constraints);
    ASSERT_TRUE(report.converged());
    if (ratio < 1.0) {
      EXPECT_EQ(report.negative_eigenvalues, 0);
    } else {
      EXPECT_GE(report.negative_eigenvalues, 1);
    }
  }
}

TEST(Newton, SolveAllocatesNothing) {
  Cantilever c(Mat3::Identity(), 1.0);
  c.system.set_loads(c.loads, 0.5);
  ASSERT_TRUE(c.newton.solve(c.u, c.constraints).converged());  // warm up
  c.system.set_loads(c.loads, 1.0);
  g_allocations = 0;
  g_counting = true;
  const NewtonReport report = c.newton.solve(c.u, c.constraints);
  g_counting = false;
  ASSERT_TRUE(report.converged());
  EXPECT_GT(report.iterations, 1);
  EXPECT_EQ(g_allocations.load(), 0);
}

// With sliding attachments the bordered solve too: a cable clamped at the origin along x, its
// free part hanging through a guide along x at (0.8, 0, -0.05) (solver/sliding.h), under its
// weight.
TEST(Newton, SolveWithASlidingGuideAllocatesNothing) {
  const CableModel model(Section::from_stiffness(1e5, 1.0, 0.01), 1.2, 12);
  CableSystem system(model);
  NewtonSettings settings;
  settings.stabilise = true;  // the bordered shifts and the Schur complement's inertia too
  NewtonSolver newton(system, settings);
  Constraints constraints(model.nodes());
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  constraints.set_sliding_count(1);
  SlidingConstraint& guide = constraints.sliding(0);
  guide.holds_direction = true;
  guide.axis_W = Vec3::UnitX();
  guide.s_min_m = 0.5;
  guide.s_max_m = 1.1;
  SlidingUnknowns start;
  start.s_m = 0.8;
  newton.set_sliding({start});
  Loads loads;
  loads.line_loads.push_back({[](double) { return Vec3(0.0, 0.0, -20.0); }});
  guide.p_W = Vec3(0.8, 0.0, -0.02);
  system.set_loads(loads, 0.5);
  ASSERT_TRUE(newton.solve(u, constraints).converged());  // warm up
  guide.p_W = Vec3(0.8, 0.0, -0.05);
  system.set_loads(loads, 1.0);
  g_allocations = 0;
  g_counting = true;
  const NewtonReport report = newton.solve(u, constraints);
  g_counting = false;
  ASSERT_TRUE(report.converged());
  EXPECT_GT(report.iterations, 1);
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(report.negative_eigenvalues, 0);
}

}  // namespace
}  // namespace wiresim
