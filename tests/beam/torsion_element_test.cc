#include "beam/torsion_element.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "beam/material_triad.h"
#include "beam/random_vectors.h"
#include "beam/smallest_rotation.h"

namespace wiresim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

ElementVector element_vector(const Vector3d& x1, const Vector3d& t1, double alpha1,
                             const Vector3d& x2, const Vector3d& t2, double alpha2) {
  ElementVector q = ElementVector::Zero();
  q.segment<3>(element_hermite_dof(0)) = x1;
  q.segment<3>(element_hermite_dof(1)) = t1;
  q.segment<3>(element_hermite_dof(2)) = x2;
  q.segment<3>(element_hermite_dof(3)) = t2;
  q[element_twist_dof(0)] = alpha1;
  q[element_twist_dof(1)] = alpha2;
  return q;
}

struct State {
  ElementVector q;
  ElementReferenceTriads references;
};

// A strongly deformed state: bent (tangents turned up to ~0.5 rad), stretched 1-5 %, twisted by
// up to +-3 rad between the nodes, reference triads turned away from the tangents.
State random_state(std::mt19937& rng, const TorsionElement& element) {
  std::uniform_real_distribution<double> u(-0.3, 0.3), stretch(1.01, 1.05), twist(-3.0, 3.0);
  const double l = element.length();
  for (;;) {
    const Vector3d t1 = stretch(rng) * Vector3d(1.0, u(rng), u(rng)).normalized();
    const Vector3d t2 = stretch(rng) * Vector3d(1.0, u(rng), u(rng)).normalized();
    const Vector3d x1(u(rng), u(rng), u(rng));
    const Vector3d x2 = x1 + stretch(rng) * l * Vector3d(1.0, u(rng), u(rng)).normalized();
    State state;
    for (int node = 0; node < 2; ++node) {
      const Vector3d t_ref =
          (Vector3d(1.0, 0.0, 0.0) + 1.5 * Vector3d(u(rng), u(rng), u(rng))).normalized();
      state.references[node] = {t_ref, random_normal_to(rng, t_ref)};
    }
    const double alpha1 = twist(rng);
    state.q = element_vector(x1, t1, alpha1, x2, t2, alpha1 + twist(rng));
    if (std::abs(element.relative_twist(state.q, state.references)) < 3.0) return state;
  }
}

struct Errors {
  double residual, tangent, symmetry;
};

Errors finite_difference_errors(const TorsionElement& element, const State& s) {
  ElementVector r, r_fd;
  ElementMatrix k, k_fd;
  element.internal_force(s.q, s.references, r, &k);
  const double h = 1e-6;
  for (int i = 0; i < kElementDofs; ++i) {
    ElementVector qp = s.q, qm = s.q;
    qp[i] += h;
    qm[i] -= h;
    r_fd[i] = (element.energy(qp, s.references) - element.energy(qm, s.references)) / (2 * h);
    ElementVector rp, rm;
    element.internal_force(qp, s.references, rp, nullptr);
    element.internal_force(qm, s.references, rm, nullptr);
    k_fd.col(i) = (rp - rm) / (2 * h);
  }
  return {(r - r_fd).norm() / r.norm(), (k - k_fd).norm() / k.norm(),
          (k - k.transpose()).norm() / k.norm()};
}

// Residual = gradient of the energy, tangent = gradient of the residual (central differences),
// for a realistic stiffness mix and for a torsion-dominated one (so torsion errors are not hidden
// behind the axial stiffness).
TEST(TorsionElement, ResidualAndTangentAreDerivativesOfTheEnergy) {
  const double l = 1.3;
  const TorsionElement mixed(Section::from_stiffness(50.0, 2.0, 0.01), 1.3, l, gauss_legendre(6));
  const TorsionElement torsion(Section::from_stiffness(1e-3, 1e-3, 0.01), 1.0, l, gauss_legendre(6),
                               AxialStrain::kStandard);
  std::mt19937 rng(7);
  Errors worst{0.0, 0.0, 0.0};
  for (int trial = 0; trial < 12; ++trial) {
    const TorsionElement& element = trial % 2 == 0 ? mixed : torsion;
    const State s = random_state(rng, element);
    const Errors e = finite_difference_errors(element, s);
    EXPECT_LT(e.residual, 1e-6) << "trial " << trial;
    EXPECT_LT(e.tangent, 1e-6) << "trial " << trial;
    EXPECT_LT(e.symmetry, 1e-10) << "trial " << trial;
    worst = {std::max(worst.residual, e.residual), std::max(worst.tangent, e.tangent),
             std::max(worst.symmetry, e.symmetry)};
    // The element's alpha_12 is the relative angle of its physical nodal triads.
    const auto triads = element.nodal_triads(s.q, s.references);
    EXPECT_NEAR(element.relative_twist(s.q, s.references),
                relative_twist_angle(triads[0], triads[1]), 1e-12);
  }
  std::printf("[ measured ] worst relative error: residual %.2e, tangent %.2e, asymmetry %.2e\n",
              worst.residual, worst.tangent, worst.symmetry);
}

// A rigid rotation Q and translation c of positions, tangents and reference triads leaves the
// energy and rotates residual and tangent: r' = T r, K' = T K T^T, T = diag(Q, Q, 1, Q, Q, 1).
TEST(TorsionElement, ObjectiveUnderRigidMotion) {
  const TorsionElement element(Section::from_stiffness(50.0, 2.0, 0.01), 1.3, 1.1,
                               gauss_legendre(6));
  std::mt19937 rng(17);
  for (int trial = 0; trial < 8; ++trial) {
    const State s = random_state(rng, element);
    const Matrix3d rotation = random_rotation(rng);
    const Vector3d shift = 2.0 * random_unit(rng);
    ElementMatrix transform = ElementMatrix::Identity();
    for (int k = 0; k < kHermiteShapes; ++k) {
      transform.block<3, 3>(element_hermite_dof(k), element_hermite_dof(k)) = rotation;
    }
    State moved{transform * s.q, {}};
    moved.q.segment<3>(element_hermite_dof(0)) += shift;
    moved.q.segment<3>(element_hermite_dof(2)) += shift;
    for (int node = 0; node < 2; ++node) {
      moved.references[node] = {rotation * s.references[node].tangent_W,
                                rotation * s.references[node].director_W};
    }
    const double energy = element.energy(s.q, s.references);
    EXPECT_NEAR(element.energy(moved.q, moved.references), energy, 1e-12 * energy);
    ElementVector r, r_moved;
    ElementMatrix k, k_moved;
    element.internal_force(s.q, s.references, r, &k);
    element.internal_force(moved.q, moved.references, r_moved, &k_moved);
    EXPECT_LT((r_moved - transform * r).norm(), 1e-10 * r.norm());
    EXPECT_LT((k_moved - transform * k * transform.transpose()).norm(), 1e-10 * k.norm());
  }
}

// A straight unstressed element along any axis, node 2 twisted by phi: Pi = GJ phi^2 / (2 l), end
// torques -+GJ phi / l; equal twists are a rigid roll and store nothing.
TEST(TorsionElement, PureTorsionOfAStraightElement) {
  const double l = 1.7, gj = 0.8;
  const TorsionElement element(Section::from_stiffness(50.0, 2.0, 0.01), gj, l, gauss_legendre(6));
  std::mt19937 rng(23);
  double worst = 0.0;
  for (const double phi : {0.3, -1.7, 3.0}) {
    const Vector3d axis = random_unit(rng);
    const Vector3d director = random_normal_to(rng, axis);
    const ElementReferenceTriads references{ReferenceTriad{axis, director},
                                            ReferenceTriad{axis, director}};
    const Vector3d x1 = random_unit(rng);
    const double alpha1 = 0.9;
    const ElementVector q = element_vector(x1, axis, alpha1, x1 + l * axis, axis, alpha1 + phi);
    const double energy = 0.5 * gj * phi * phi / l;
    const double torque = gj * phi / l;
    const double torque_tolerance = 1e-12 * std::abs(torque);
    EXPECT_NEAR(element.energy(q, references), energy, 1e-12 * energy) << "phi " << phi;
    ElementVector r;
    ElementMatrix k;
    element.internal_force(q, references, r, &k);
    EXPECT_NEAR(r[element_twist_dof(1)], torque, torque_tolerance);
    EXPECT_NEAR(r[element_twist_dof(0)], -torque, torque_tolerance);
    EXPECT_NEAR(k(element_twist_dof(1), element_twist_dof(1)), gj / l, 1e-12 * gj / l);
    EXPECT_NEAR(element.evaluate(q, references, 0.3).torque_Nm, torque, torque_tolerance);
    worst = std::max({worst, std::abs(element.energy(q, references) - energy) / energy,
                      std::abs(r[element_twist_dof(1)] - torque) / std::abs(torque)});

    const ElementVector rolled = element_vector(x1, axis, alpha1, x1 + l * axis, axis, alpha1);
    EXPECT_LT(element.torsion_energy(rolled, references), 1e-28);
  }
  std::printf("[ measured ] pure torsion: worst relative error %.2e\n", worst);
}

// A planar circular arc (exact tangents at both nodes) with untwisted triads (director = the
// plane's normal at both nodes): the Hermite centreline stays in the plane, r' x r'' is normal to
// it and t_hat_1 lies in it, so omega_SR = 0; the transported director stays the normal, so
// alpha_12 = 0 and kappa_3 = 0.
TEST(TorsionElement, PlanarArcHasNoTorsion) {
  const double radius = 0.8, span = 1.0;
  const TorsionElement element(Section::from_stiffness(50.0, 2.0, 0.01), 1.0, radius * span,
                               gauss_legendre(6));
  std::mt19937 rng(29);
  const Matrix3d plane = random_rotation(rng);  // columns: in-plane axes and the normal
  const auto point = [&](double phi) -> Vector3d {
    return plane * Vector3d(radius * std::cos(phi), radius * std::sin(phi), 0.0);
  };
  const auto tangent = [&](double phi) -> Vector3d {
    return plane * Vector3d(-std::sin(phi), std::cos(phi), 0.0);
  };
  const Vector3d normal = plane.col(2);
  const ElementReferenceTriads references{ReferenceTriad{tangent(0.0), normal},
                                          ReferenceTriad{tangent(span), normal}};
  const ElementVector q =
      element_vector(point(0.0), tangent(0.0), 0.0, point(span), tangent(span), 0.0);
  double worst = 0.0;
  for (const double xi : {-1.0, -0.5, 0.0, 0.7, 1.0}) {
    worst = std::max(worst, std::abs(element.evaluate(q, references, xi).twist_curvature_radpm));
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_LT(element.torsion_energy(q, references), 1e-28);
  EXPECT_NEAR(element.energy(q, references), element.beam().energy(q), 1e-15);
  std::printf("[ measured ] planar arc: worst |kappa_3| %.2e rad/m\n", worst);
}

// A helix r(phi) = (R cos phi, R sin phi, h phi), arc length s = c phi with c = sqrt(R^2 + h^2),
// with the cross-section director along the principal normal N = (-cos phi, -sin phi, 0) at both
// nodes: the material frame is the Frenet frame (T, N, B), and Frenet-Serret N' = -kappa T +
// tau B gives its twist rate about T as N' . B = tau = h / c^2, constant. The element must
// reproduce kappa_3 = tau up to the interpolation error: the Hermite centreline is accurate to
// O(l^4) and alpha(s) linear, so kappa_3(s) - tau = O(l^2) pointwise and much smaller on average.
TEST(TorsionElement, HelixTwistIsTheFrenetTorsion) {
  const double radius = 1.0, pitch = 0.5;
  const double c = std::sqrt(radius * radius + pitch * pitch);
  const double tau = pitch / (c * c);
  const auto point = [&](double phi) -> Vector3d {
    return {radius * std::cos(phi), radius * std::sin(phi), pitch * phi};
  };
  const auto tangent = [&](double phi) -> Vector3d {
    return Vector3d(-radius * std::sin(phi), radius * std::cos(phi), pitch) / c;
  };
  const auto normal = [&](double phi) -> Vector3d { return {-std::cos(phi), -std::sin(phi), 0.0}; };
  double previous_error = 0.0;
  for (const double span : {0.4, 0.2, 0.1}) {
    const double phi1 = 0.3, phi2 = phi1 + span;
    const TorsionElement element(Section::from_stiffness(50.0, 2.0, 0.01), 1.0, c * span,
                                 gauss_legendre(6));
    const ElementReferenceTriads references{ReferenceTriad{tangent(phi1), normal(phi1)},
                                            ReferenceTriad{tangent(phi2), normal(phi2)}};
    const ElementVector q =
        element_vector(point(phi1), tangent(phi1), 0.0, point(phi2), tangent(phi2), 0.0);
    double worst = 0.0, mean = 0.0;
    const GaussRule rule = gauss_legendre(6);
    for (int g = 0; g < rule.count; ++g) {
      const double kappa_3 = element.evaluate(q, references, rule.points[g]).twist_curvature_radpm;
      worst = std::max(worst, std::abs(kappa_3 - tau) / tau);
      mean += 0.5 * rule.weights[g] * kappa_3;
    }
    const double mean_error = std::abs(mean - tau) / tau;
    std::printf("[ measured ] helix span %.2f: kappa_3 worst rel error %.2e, mean %.2e\n", span,
                worst, mean_error);
    EXPECT_LT(worst, 0.15 * span * span);  // measured 0.12 span^2
    EXPECT_LT(mean_error, 0.05 * span * span * span * span);
    if (previous_error > 0.0) {
      EXPECT_GT(previous_error / worst, 3.5);  // second order
    }
    previous_error = worst;
  }
}

// The reference triads are bookkeeping: two tangent paths, each resetting the references to the
// converged triads at every step (alpha back to 0), that end at the same tangents and physical
// triads give different parameters (alpha, references) but the same energy.
TEST(TorsionElement, EnergyIsIndependentOfTheReferencePath) {
  const double l = 1.2;
  const TorsionElement element(Section::from_stiffness(50.0, 2.0, 0.01), 1.1, l, gauss_legendre(6));
  std::mt19937 rng(31);
  const Vector3d start = Vector3d(1.0, 0.0, 0.0);
  const ReferenceTriad initial{start, Vector3d(0.0, 1.0, 0.0)};
  const std::array<Vector3d, 2> final_tangent{Vector3d(1.02, 0.3, -0.2),
                                              Vector3d(1.01, -0.25, 0.4)};
  // Target physical triads: the final tangents with some roll.
  std::array<Matrix3d, 2> target;
  for (int node = 0; node < 2; ++node) {
    target[node] = nodal_triad(final_tangent[node], 0.4 + node * 1.1, initial);
  }
  // Walk the reference of each node through intermediate tangents (with a twist at each step).
  const auto walk = [&](const std::array<Vector3d, 2>& detour) {
    ElementReferenceTriads references{initial, initial};
    for (int node = 0; node < 2; ++node) {
      for (const double f : {0.25, 0.5, 0.75}) {
        const Vector3d tangent =
            (1.0 - f) * start + f * final_tangent[node] + 4.0 * f * (1.0 - f) * detour[node];
        references[node] = reference_triad_of(nodal_triad(tangent, 0.3 * f, references[node]));
      }
    }
    ElementVector q = element_vector(Vector3d::Zero(), final_tangent[0], 0.0,
                                     Vector3d(l, 0.05, 0.02), final_tangent[1], 0.0);
    for (int node = 0; node < 2; ++node) {
      q[element_twist_dof(node)] = roll_angle(target[node], references[node]);
    }
    return State{q, references};
  };
  const State a = walk({Vector3d(0.0, 0.6, 0.3), Vector3d(0.0, -0.5, 0.5)});
  const State b = walk({Vector3d(0.1, -0.7, -0.4), Vector3d(0.2, 0.6, -0.5)});
  for (int node = 0; node < 2; ++node) {
    EXPECT_GT(std::abs(a.q[element_twist_dof(node)] - b.q[element_twist_dof(node)]), 0.05)
        << "the two paths must parametrise the triads differently";
    const Matrix3d triad_a = element.nodal_triads(a.q, a.references)[node];
    const Matrix3d triad_b = element.nodal_triads(b.q, b.references)[node];
    EXPECT_LT((triad_a - target[node]).norm(), 1e-14);
    EXPECT_LT((triad_b - target[node]).norm(), 1e-14);
  }
  const double energy = element.energy(a.q, a.references);
  EXPECT_GT(element.torsion_energy(a.q, a.references), 1e-3);
  EXPECT_NEAR(element.energy(b.q, b.references), energy, 1e-12 * energy);
  const double torsion = element.torsion_energy(a.q, a.references);
  EXPECT_NEAR(element.torsion_energy(b.q, b.references), torsion, 1e-12 * torsion);
  std::printf("[ measured ] path independence: relative difference, energy %.2e, torsion %.2e\n",
              std::abs(element.energy(b.q, b.references) - energy) / energy,
              std::abs(element.torsion_energy(b.q, b.references) - torsion) / torsion);
}

// Outside the smallest-rotation domain the element reports an error instead of NaNs.
TEST(TorsionElement, SmallestRotationSingularityIsReported) {
  const double l = 1.0;
  const TorsionElement element(Section::from_stiffness(50.0, 2.0, 0.01), 1.0, l, gauss_legendre(6));
  const Vector3d e(1.0, 0.0, 0.0);
  const ElementReferenceTriads references{ReferenceTriad{e, Vector3d(0.0, 1.0, 0.0)},
                                          ReferenceTriad{e, Vector3d(0.0, 1.0, 0.0)}};
  ElementVector r;
  ElementMatrix k;
  // Node 2's tangent reversed: antiparallel to node 1's and to its own reference.
  const ElementVector hairpin =
      element_vector(Vector3d::Zero(), e, 0.0, Vector3d(0.0, 0.3, 0.0), -e, 0.0);
  EXPECT_THROW(static_cast<void>(element.energy(hairpin, references)), std::domain_error);
  EXPECT_THROW(element.internal_force(hairpin, references, r, &k), std::domain_error);
  // Both nodal tangents fine, but the centreline reverses in between (a loop).
  const ElementVector loop =
      element_vector(Vector3d::Zero(), e, 0.0, Vector3d(-0.2 * l, 0.0, 0.0), e, 0.0);
  EXPECT_THROW(static_cast<void>(element.energy(loop, references)), std::domain_error);
}

TEST(TorsionElement, RejectsNonPositiveTorsionalStiffness) {
  EXPECT_THROW(
      TorsionElement(Section::from_stiffness(50.0, 2.0, 0.01), 0.0, 1.0, gauss_legendre(4)),
      std::invalid_argument);
  EXPECT_NEAR(default_torsional_stiffness(Section::from_stiffness(50.0, 3.0, 0.01)), 2.0, 1e-15);
}

}  // namespace
}  // namespace wiresim
