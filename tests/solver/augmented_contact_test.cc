// Augmented Lagrangian contact (ContactSettings::tolerance_m): a cantilever pressed on a plane
// converges to the rigid-contact solution as the tolerance shrinks, whatever the penalty.
//
// A cantilever of length L = 1, EI = 1, clamped horizontally at the origin, under w = 20 N/m
// towards a plane h = 0.05 below its axis (the plane's surface is h + r below, r the radius).
// Beyond the touchdown point a the cable lies flat on the plane. For the inextensible elastica
// under a dead load the Hamiltonian H = EI theta'^2 / 2 - w y + F . (cos theta, sin theta) is a
// first integral along s; the horizontal force is zero (no horizontal load), theta = 0 at both
// the clamp and the touchdown, and the moment vanishes at the touchdown, so
// M_clamp^2 / (2 EI) = w h: M_clamp = sqrt(2 EI w h) = sqrt(2) N m exactly (not only for small
// deflections). Small-deflection theory puts the touchdown at a = (72 EI h / w)^(1/4) = 0.65.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "beam/dof_layout.h"
#include "contact/penalty_contact.h"
#include "contact/plane.h"
#include "solver/cable_system.h"
#include "solver/newton.h"
#include "solver/step_control.h"

namespace wiresim {

namespace {

constexpr double kLength = 1.0;
constexpr double kBending = 1.0;   // EI, N m^2
constexpr double kAxial = 1.0e8;   // EA, N: practically inextensible
constexpr double kLoad = 20.0;     // w, N/m towards the plane
constexpr double kGap = 0.05;      // h: clamped axis to plane, m
constexpr double kRadius = 0.005;  // r, m
const double kExactMoment = std::sqrt(2.0 * kBending * kLoad * kGap);
// The penalty no longer sets the solution, only how fast the Uzawa updates converge: they
// concentrate the touchdown's reaction on a zone of about (EI / eps)^(1/4), 18 mm here, and a
// softer penalty takes many more updates to do so (eps = 1e6: 9000 iterations at 1e-4 r).
constexpr double kPenalty = 1.0e7;

struct PressedCantilever {
  bool converged = false;
  double clamp_moment_Nm = 0.0;
  double deepest_penetration_m = 0.0;
  int iterations = 0;
  int augmentations = 0;
};

PressedCantilever press(int elements, double penalty_N_m2, double tolerance_m) {
  const CableModel model(Section::from_stiffness(kAxial, kBending, kRadius), kLength, elements);
  CableSystem system(model);
  Loads loads;
  loads.line_loads.push_back({[](double) { return Vec3(0.0, 0.0, -kLoad); }});
  Plane plane(Vec3(0.0, 0.0, -(kGap + kRadius)), Vec3::UnitZ());
  ContactSettings settings;
  settings.penalty_N_m2 = penalty_N_m2;
  settings.cable_radius_m = kRadius;
  settings.tolerance_m = tolerance_m;
  PenaltyContact contact(model.node_arc_lengths(), settings);
  contact.set_bodies({&plane});
  system.set_contact(&contact);
  NewtonSettings newton_settings;
  newton_settings.max_iterations = 100;
  NewtonSolver newton(system, newton_settings);
  StepController stepper(newton, model.dofs());
  Constraints constraints(model.nodes());
  constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  const StepSetup setup = [&](double f, Constraints&) { system.set_loads(loads, f); };
  PressedCantilever out;
  constexpr int kSteps = 20;
  for (int k = 0; k < kSteps; ++k) {
    const StepOutcome step =
        stepper.advance(u, double(k) / kSteps, double(k + 1) / kSteps, setup, constraints);
    out.iterations += step.iterations;
    out.augmentations += step.augmentations;
    if (!step.converged) return out;
  }
  out.converged = true;
  std::vector<NodeReaction> reactions;
  newton.reactions(u, constraints, reactions);
  for (const NodeReaction& r : reactions) {
    if (r.node == 0) out.clamp_moment_Nm = r.moment_Nm.norm();
  }
  out.deepest_penetration_m = contact.deepest_penetration(u);
  return out;
}

TEST(AugmentedContact, PressedCantileverReachesTheRigidClampMoment) {
  // At 1e-4 of the radius the clamp moment is the rigid-contact one to 1e-4 N m once the mesh
  // resolves the touchdown; the error falls with the mesh.
  double coarse_error = 0.0;
  for (const int elements : {32, 64, 128, 256}) {
    const PressedCantilever p = press(elements, kPenalty, 1e-4 * kRadius);
    ASSERT_TRUE(p.converged) << elements;
    EXPECT_LE(p.deepest_penetration_m, 1e-4 * kRadius) << elements;
    EXPECT_GT(p.augmentations, 0);
    const double error = std::abs(p.clamp_moment_Nm - kExactMoment);
    std::printf(
        "%d elements: clamp moment %.7f N m (exact %.7f), error %.2e, penetration %.2e m, "
        "%d iterations, %d augmentations\n",
        elements, p.clamp_moment_Nm, kExactMoment, error, p.deepest_penetration_m, p.iterations,
        p.augmentations);
    if (elements == 32) coarse_error = error;
    if (elements >= 128) {
      EXPECT_LT(error, 1e-4) << elements;
    }
    if (elements == 256) {
      EXPECT_LT(error, coarse_error) << elements;
    }
  }
}

TEST(AugmentedContact, ThePenetrationFollowsTheTolerance) {
  // eps = 1e6: pure penalty sinks 7e-5 m (1.4 % of r). Every tolerance holds, and the moment
  // error stays within a few 1e-3 N m; it is not proportional to the tolerance: near the touchdown
  // a gap within the tolerance still moves the reaction along the cable.
  for (const double fraction : {1e-2, 1e-3, 1e-4}) {
    const PressedCantilever p = press(128, 1.0e6, fraction * kRadius);
    ASSERT_TRUE(p.converged) << fraction;
    EXPECT_LE(p.deepest_penetration_m, fraction * kRadius) << fraction;
    const double error = std::abs(p.clamp_moment_Nm - kExactMoment);
    std::printf(
        "eps 1e6, tolerance %.0e r: clamp moment %.7f N m, error %.2e, penetration "
        "%.2e m, %d iterations, %d augmentations\n",
        fraction, p.clamp_moment_Nm, error, p.deepest_penetration_m, p.iterations, p.augmentations);
    EXPECT_LT(error, 2e-3) << fraction;
  }
}

TEST(AugmentedContact, ThePenaltyNoLongerDecides) {
  // Pure penalty: the cable sinks p / eps and the clamp moment follows the penalty.
  const PressedCantilever soft_penalty = press(128, 1.0e5, 0.0);
  const PressedCantilever stiff_penalty = press(128, 1.0e6, 0.0);
  ASSERT_TRUE(soft_penalty.converged);
  ASSERT_TRUE(stiff_penalty.converged);
  EXPECT_GT(soft_penalty.deepest_penetration_m, 3e-4);
  EXPECT_GT(std::abs(soft_penalty.clamp_moment_Nm - stiff_penalty.clamp_moment_Nm), 1e-3);
  EXPECT_EQ(soft_penalty.augmentations, 0);
  // Augmented: both penalties hold the tolerance and give the same moment.
  const double tolerance = 1e-3 * kRadius;
  const PressedCantilever soft = press(128, 1.0e5, tolerance);
  const PressedCantilever stiff = press(128, 1.0e6, tolerance);
  ASSERT_TRUE(soft.converged);
  ASSERT_TRUE(stiff.converged);
  EXPECT_LE(soft.deepest_penetration_m, tolerance);
  EXPECT_LE(stiff.deepest_penetration_m, tolerance);
  EXPECT_NEAR(soft.clamp_moment_Nm, stiff.clamp_moment_Nm, 2e-3);
}

TEST(AugmentedContact, FixedMultipliersKeepTheTangentConsistent) {
  // With multipliers the contact energy, force and tangent still belong together: central
  // differences of the element force match the tangent, and of the energy the force, at a state
  // pressed into the plane (smoothed law, points in both of its parts and just outside).
  const CableModel model(Section::from_stiffness(kAxial, kBending, kRadius), kLength, 4);
  Plane plane(Vec3(0.0, 0.0, -kRadius + 1e-4), Vec3::UnitZ());
  ContactSettings settings;
  settings.penalty_N_m2 = 1.0e6;
  settings.cable_radius_m = kRadius;
  settings.tolerance_m = 1e-6;
  settings.smoothing_m = 2e-4;
  PenaltyContact contact(model.node_arc_lengths(), settings);
  contact.set_bodies({&plane});
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  for (int a = 0; a < model.nodes(); ++a) u[position_dof(a) + 2] = -1e-4 * std::sin(a + 1.0);
  ASSERT_TRUE(contact.augment(u));
  EXPECT_GT(contact.largest_multiplier(), 0.0);
  // Move off the updated state so the multipliers are not those of u's gaps.
  for (int a = 0; a < model.nodes(); ++a) u[position_dof(a) + 2] += 3e-5 * std::cos(2.0 * a);
  contact.begin_assembly(u);
  const auto force = [&](int e, const ElementVector& q, ElementMatrix* k) {
    ElementVector r = ElementVector::Zero();
    contact.add_element(e, q, r, k);
    return r;
  };
  const double h = 1e-9;
  for (int e = 0; e < model.elements(); ++e) {
    const ElementVector q = CableModel::element_dofs(u, e);
    ElementMatrix k = ElementMatrix::Zero();
    const ElementVector r = force(e, q, &k);
    for (int i = 0; i < kElementDofs; ++i) {
      ElementVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const ElementVector column = (force(e, qp, nullptr) - force(e, qm, nullptr)) / (2.0 * h);
      for (int j = 0; j < kElementDofs; ++j) {
        EXPECT_NEAR(k(j, i), column[j], 1e-4 * (1.0 + k.cwiseAbs().maxCoeff())) << e << ": " << j;
      }
      (void)r;
    }
  }
  // The total force is the energy's gradient.
  Eigen::VectorXd g = Eigen::VectorXd::Zero(model.dofs());
  for (int e = 0; e < model.elements(); ++e) {
    g.segment<kElementDofs>(element_first_dof(e)) +=
        force(e, CableModel::element_dofs(u, e), nullptr);
  }
  for (int i = 0; i < model.dofs(); ++i) {
    Eigen::VectorXd up = u, um = u;
    up[i] += 1e-8;
    um[i] -= 1e-8;
    const double de = (contact.energy(up) - contact.energy(um)) / 2e-8;
    EXPECT_NEAR(g[i], de, 1e-5 * (1.0 + g.cwiseAbs().maxCoeff())) << i;
  }
}

}  // namespace
}  // namespace wiresim
