#include "beam/beam_element.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "beam/dof_layout.h"

namespace wiresim {
namespace {

// A curved, stretched element: positions and tangents perturbed randomly from a straight one.
ElementVector random_state(std::mt19937& rng, double length) {
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  ElementVector q;
  q.setZero();
  q.segment<3>(element_hermite_dof(0)) = Vec3(u(rng), u(rng), u(rng));
  q.segment<3>(element_hermite_dof(1)) = Vec3(1.0 + u(rng), u(rng), u(rng));
  q.segment<3>(element_hermite_dof(2)) = Vec3(length + u(rng), u(rng), u(rng));
  q.segment<3>(element_hermite_dof(3)) = Vec3(1.0 + u(rng), u(rng), u(rng));
  return q;
}

// The element vector of nodal positions x1, x2 and tangents t1, t2.
ElementVector element_vector(const Vec3& x1, const Vec3& t1, const Vec3& x2, const Vec3& t2) {
  ElementVector q = ElementVector::Zero();
  q.segment<3>(element_hermite_dof(0)) = x1;
  q.segment<3>(element_hermite_dof(1)) = t1;
  q.segment<3>(element_hermite_dof(2)) = x2;
  q.segment<3>(element_hermite_dof(3)) = t2;
  return q;
}

// Residual = gradient of the energy, tangent = gradient of the residual: central differences,
// relative error < 1e-6 (the consistency required by the Newton solver).
TEST(BeamElement, ResidualAndTangentAreDerivativesOfTheEnergy) {
  const Section section = Section::from_stiffness(50.0, 2.0, 0.01);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 6; ++trial) {
    const AxialStrain variant =
        trial % 2 == 0 ? AxialStrain::kStandard : AxialStrain::kMinimallyConstrained;
    const BeamElement element(section, 1.3, gauss_legendre(6), variant);
    const ElementVector q = random_state(rng, 1.3);
    ElementVector r;
    ElementMatrix k;
    element.internal_force(q, r, &k);
    const double h = 1e-6;
    ElementVector r_fd;
    ElementMatrix k_fd;
    for (int i = 0; i < kElementDofs; ++i) {
      ElementVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      r_fd[i] = (element.energy(qp) - element.energy(qm)) / (2 * h);
      ElementVector rp, rm;
      element.internal_force(qp, rp, nullptr);
      element.internal_force(qm, rm, nullptr);
      k_fd.col(i) = (rp - rm) / (2 * h);
    }
    EXPECT_LT((r - r_fd).norm() / r.norm(), 1e-6) << "trial " << trial;
    EXPECT_LT((k - k_fd).norm() / k.norm(), 1e-6) << "trial " << trial;
    EXPECT_LT((k - k.transpose()).norm() / k.norm(), 1e-13) << "tangent must be symmetric";
  }
}

// A rigid motion of a straight unstressed element stores no energy; a uniform stretch stores
// EA/2 eps^2 l; a circular arc of radius rho (inextensible, tangents exact) stores about EI/2 l
// /rho^2.
TEST(BeamElement, EnergyOfStretchAndRigidRotation) {
  const Section section = Section::from_stiffness(100.0, 3.0, 0.01);
  const double l = 2.0;
  const BeamElement element(section, l, gauss_legendre(6), AxialStrain::kStandard);
  const BeamElement collocated(section, l, gauss_legendre(6), AxialStrain::kMinimallyConstrained);
  const Vec3 e = Vec3(1.0, 2.0, -0.5).normalized();
  const ElementVector q = element_vector(Vec3(0.1, 0.2, 0.3), e, Vec3(0.1, 0.2, 0.3) + l * e, e);
  EXPECT_NEAR(element.energy(q), 0.0, 1e-14);
  ElementVector r;
  element.internal_force(q, r, nullptr);
  EXPECT_LT(r.norm(), 1e-13);

  const double eps = 0.01;
  const ElementVector stretched =
      element_vector(Vec3::Zero(), (1 + eps) * e, (1 + eps) * l * e, (1 + eps) * e);
  EXPECT_NEAR(element.energy(stretched), 0.5 * 100.0 * eps * eps * l, 1e-12);
  // The interpolated strain of a uniform stretch is the same constant.
  EXPECT_NEAR(collocated.energy(stretched), 0.5 * 100.0 * eps * eps * l, 1e-12);
  EXPECT_NEAR(collocated.evaluate(stretched, -0.4).axial_strain, eps, 1e-14);

  const BeamPoint p = element.evaluate(stretched, 0.3);
  EXPECT_NEAR(p.axial_strain, eps, 1e-14);
  EXPECT_NEAR(p.axial_force_N, 100.0 * eps, 1e-12);
  EXPECT_NEAR(p.bending_moment_Nm, 0.0, 1e-12);
  EXPECT_TRUE(std::isinf(p.bend_radius_m));
}

// A parabola r(s) = (s, c s^2, 0) is represented exactly by a cubic Hermite element, so its
// curvature kappa_z = r' x r'' / |r'|^2 = 2c / (1 + 4 c^2 s^2) is known in closed form.
TEST(BeamElement, PostProcessingOfAParabola) {
  const Section section = Section::circular(2e9, 0.005);
  const double l = 0.4, c = 0.7;
  const BeamElement element(section, l, gauss_legendre(6), AxialStrain::kStandard);
  const ElementVector q =
      element_vector(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(l, c * l * l, 0), Vec3(1, 2 * c * l, 0));
  for (double xi : {-0.7, 0.0, 0.4}) {
    const double s = 0.5 * l * (1 + xi);
    const BeamPoint p = element.evaluate(q, xi);
    EXPECT_NEAR(p.position_W.y(), c * s * s, 1e-15);
    const double stretch = std::sqrt(1 + 4 * c * c * s * s);
    EXPECT_NEAR(p.axial_strain, stretch - 1, 1e-14);
    EXPECT_NEAR(p.curvature_W.z(), 2 * c / (stretch * stretch), 1e-13);
    EXPECT_NEAR(p.curvature_W.head<2>().norm(), 0.0, 1e-15);
    EXPECT_NEAR(p.bend_radius_m * p.curvature_W.norm(), 1.0, 1e-14);
    const double ei = section.bending_stiffness_Nm2;
    EXPECT_NEAR(p.bending_moment_Nm, ei * 2 * c / (stretch * stretch), 1e-12);
    const double sigma_b = p.bending_moment_Nm * 0.005 / section.second_moment_m4;
    const double sigma_a = section.axial_stiffness_N * (stretch - 1) / section.area_m2;
    EXPECT_NEAR(p.bending_stress_Pa / sigma_b, 1.0, 1e-12);
    EXPECT_NEAR(p.axial_stress_Pa / sigma_a, 1.0, 1e-12);
    EXPECT_NEAR(p.max_stress_Pa / (std::abs(sigma_a) + sigma_b), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace wiresim
