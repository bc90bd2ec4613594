// The rod with torsion through the solver: clamps that hold the roll, the reaction torque, the
// twist accumulated over many steps, and path independence of the reference-triad bookkeeping.
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "beam/dof_layout.h"
#include "beam/smallest_rotation.h"
#include "solver/step_control.h"

namespace wiresim {
namespace {

constexpr double kLength = 1.3;
constexpr int kElements = 8;
constexpr double kTorsionalStiffness = 0.9;  // N m^2
const Section kSection = Section::from_stiffness(1e4, 1.5, 0.01);

// A straight rod along x, clamped at both ends; the far clamp's frame turns as frame(tau) says
// (position fixed at (L, 0, 0)), the near one stays. Solved in `steps` equal steps.
struct TurnedRod {
  CableModel model{kSection,           kLength, kElements, 6, AxialStrain::kMinimallyConstrained,
                   kTorsionalStiffness};
  CableSystem system{model};
  NewtonSolver newton{system, tight_settings()};
  StepController stepper{newton, model.dofs()};
  Constraints constraints{model.nodes()};
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());

  static NewtonSettings tight_settings() {
    NewtonSettings settings;
    settings.residual_tolerance = 1e-12;
    settings.increment_tolerance = 1e-12;
    return settings;
  }

  TurnedRod() { system.reset_references(u); }

  // Returns false when a step fails.
  bool turn(const std::function<Mat3(double tau)>& frame, int steps) {
    const StepSetup setup = [&](double tau, Constraints& c) {
      c.clamp(0, Vec3::Zero(), Vec3::UnitX());
      c.hold_roll(0, Vec3::UnitY());
      const Mat3 far = frame(tau);
      c.clamp(kElements, Vec3(kLength, 0.0, 0.0), far.col(0));
      c.hold_roll(kElements, far.col(1));
    };
    for (int k = 1; k <= steps; ++k) {
      if (!stepper.advance(u, double(k - 1) / steps, double(k) / steps, setup, constraints)
               .converged) {
        return false;
      }
    }
    return true;
  }

  // Twist from the first clamp to the second: the integral of kappa_3 along the rod, rad.
  [[nodiscard]] double twist_between_clamps() const {
    double twist = 0.0;
    for (int e = 0; e < model.elements(); ++e) {
      const ElementReferenceTriads references{system.references()[e], system.references()[e + 1]};
      twist += model.torsion_element(e).twist_from_start(CableModel::element_dofs(u, e), references,
                                                         1.0);
    }
    return twist;
  }

  [[nodiscard]] NodeReaction reaction(int node) const {
    std::vector<NodeReaction> reactions;
    newton.reactions(u, constraints, reactions);
    for (const NodeReaction& r : reactions) {
      if (r.node == node) return r;
    }
    return {};
  }
};

Mat3 roll_about_x(double angle) {
  return rotation_about(Vec3::UnitX(), angle);
}

// t1: pure torsion. A straight rod whose end is turned by phi about its axis carries the uniform
// torque GJ phi / L, whatever phi (here up to a full turn and beyond, in steps of at most a
// quarter turn as a clamp on a robot wrist turns).
TEST(TorsionSolver, PureTorsionTorqueIsGjPhiOverL) {
  for (const double phi : {0.4, 2.5, 2.0 * std::numbers::pi, 7.5}) {
    TurnedRod rod;
    const int steps = static_cast<int>(std::ceil(phi / (0.25 * std::numbers::pi)));
    ASSERT_TRUE(rod.turn([phi](double tau) { return roll_about_x(tau * phi); }, steps))
        << "phi " << phi;
    const double torque = kTorsionalStiffness * phi / kLength;
    const NodeReaction far = rod.reaction(kElements);
    const NodeReaction near = rod.reaction(0);
    EXPECT_NEAR(far.torque_Nm, torque, 1e-10 * torque) << "phi " << phi;
    EXPECT_NEAR(near.torque_Nm, -torque, 1e-10 * torque) << "phi " << phi;
    // The torque is the whole support moment: nothing bends a straight rod.
    EXPECT_NEAR((far.moment_Nm - Vec3(torque, 0.0, 0.0)).norm(), 0.0, 1e-10 * torque);
    // The twist between the clamps is the turn, also past half a turn.
    EXPECT_NEAR(rod.twist_between_clamps(), phi, 1e-10 * phi) << "phi " << phi;
    EXPECT_NEAR(rod.u[twist_dof(kElements)] - rod.u[twist_dof(0)], phi, 1e-10 * phi);
    for (int i = 0; i <= kElements; ++i) {
      EXPECT_NEAR((rod.u.segment<3>(position_dof(i)) - Vec3(rod.model.node_s(i), 0, 0)).norm(), 0.0,
                  1e-12);
    }
  }
}

// Path independence: the far clamp swings through a closed loop of directions (and back to its
// start) while holding the roll. The rod returns to the straight, untwisted state: the twist DOFs
// measure from reference triads carried along the path, but the physics depends only on the
// physical frames.
TEST(TorsionSolver, ClosedLoopOfClampMotionReturnsTheSameState) {
  TurnedRod rod;
  const auto loop = [](double tau) {
    const double a = 2.0 * std::numbers::pi * tau;
    return Mat3(rotation_about(Vec3::UnitZ(), 0.5 * std::sin(a)) *
                rotation_about(Vec3::UnitY(), 0.4 * (1.0 - std::cos(a))));
  };
  ASSERT_TRUE(rod.turn(loop, 40));
  const Eigen::VectorXd straight = rod.model.straight_state(Vec3::Zero(), Vec3::UnitX());
  for (int i = 0; i <= kElements; ++i) {
    EXPECT_NEAR((rod.u.segment<3>(position_dof(i)) - straight.segment<3>(position_dof(i))).norm(),
                0.0, 1e-10);
    EXPECT_NEAR((rod.system.nodal_triad(rod.u, i).col(1) - Vec3::UnitY()).norm(), 0.0, 1e-10);
  }
  EXPECT_NEAR(rod.twist_between_clamps(), 0.0, 1e-10);
  EXPECT_NEAR(rod.reaction(kElements).moment_Nm.norm(), 0.0, 1e-9);
}

// A quarter of the way round the loop the rod is bent out of a plane and twisted by the swing
// alone (the clamp frames are not parallel-transported into each other): torque flows, so the
// test above is not trivial.
TEST(TorsionSolver, SwingingClampTwistsTheBentRod) {
  TurnedRod rod;
  const auto quarter_loop = [](double tau) {
    const double a = 0.5 * std::numbers::pi * tau;
    return Mat3(rotation_about(Vec3::UnitZ(), 0.5 * std::sin(a)) *
                rotation_about(Vec3::UnitY(), 0.4 * (1.0 - std::cos(a))));
  };
  ASSERT_TRUE(rod.turn(quarter_loop, 10));
  EXPECT_GT(std::abs(rod.reaction(kElements).torque_Nm), 1e-3);
}

// An end moment along a cantilever (triad law, solver/triad_moment.h) twists it uniformly by
// M L / GJ, here past a full half turn: the law's angle psi is continued past pi by tracking, so
// the line searches see the continuous energy -M theta + GJ theta^2 / (2 L), at equilibrium
// -M^2 L / (2 GJ).
TEST(TorsionSolver, EndMomentAlongTheRodTwistsItPastAHalfTurn) {
  TurnedRod rod;
  const double angle = 1.5 * std::numbers::pi + 0.5;
  const double moment = kTorsionalStiffness * angle / kLength;
  Loads loads;
  loads.point_moments.push_back({kElements, Vec3(moment, 0.0, 0.0)});
  rod.constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  rod.constraints.hold_roll(0, Vec3::UnitY());
  const StepSetup setup = [&](double factor, Constraints&) { rod.system.set_loads(loads, factor); };
  constexpr int kSteps = 12;
  for (int k = 1; k <= kSteps; ++k) {
    ASSERT_TRUE(
        rod.stepper
            .advance(rod.u, double(k - 1) / kSteps, double(k) / kSteps, setup, rod.constraints)
            .converged)
        << k;
  }
  EXPECT_NEAR(rod.twist_between_clamps(), angle, 1e-10);
  const Mat3 tip = rod.system.nodal_triad(rod.u, kElements);
  EXPECT_LT((tip - rotation_about(Vec3::UnitX(), angle)).norm(), 1e-10);
  EXPECT_NEAR(rod.system.energy(rod.u), -moment * moment * kLength / (2.0 * kTorsionalStiffness),
              1e-10);
}

}  // namespace
}  // namespace wiresim
