#include "solver/cable_system.h"

#include <optional>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "beam/dof_layout.h"

namespace wiresim {
namespace {

// Residual = gradient of the total energy and tangent = gradient of the residual for a randomly
// deformed 5-element cable with a line load, a point force and a point moment (central
// differences, relative error < 1e-6). The moments have components along and across the cable:
// for the rod with torsion they exercise the triad law (solver/triad_moment.h) in the tangent and
// twist rows.
void expect_consistent_with_the_energy(const CableModel& model) {
  CableSystem system(model);
  Loads loads;
  loads.line_loads.push_back({[](double s) { return Vec3(0.1 * s, -2.0, 0.5 * std::sin(s)); }});
  loads.point_forces.push_back({3, Vec3(0.4, 0.2, -0.1)});
  loads.point_moments.push_back({5, Vec3(0.1, -0.3, 0.7)});
  loads.point_moments.push_back({2, Vec3(0.6, 0.4, 0.1)});  // mostly along (1, 0.5, 0.2)
  system.set_loads(loads, 0.8);

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-0.15, 0.15);
  Eigen::VectorXd u = model.straight_state(Vec3(0.1, -0.2, 0.3), Vec3(1.0, 0.5, 0.2));
  system.reset_references(u);
  for (Eigen::Index i = 0; i < u.size(); ++i) u[i] += noise(rng);

  Eigen::VectorXd r(model.dofs());
  SymmetricBandMatrix k(model.dofs(), kHalfBandwidth);
  system.assemble(u, r, &k);

  const double h = 1e-6;
  Eigen::VectorXd r_fd(model.dofs());
  Eigen::MatrixXd k_fd(model.dofs(), model.dofs());
  Eigen::VectorXd rp(model.dofs()), rm(model.dofs());
  for (int i = 0; i < model.dofs(); ++i) {
    Eigen::VectorXd up = u, um = u;
    up[i] += h;
    um[i] -= h;
    r_fd[i] = (system.energy(up) - system.energy(um)) / (2 * h);
    system.assemble(up, rp, nullptr);
    system.assemble(um, rm, nullptr);
    k_fd.col(i) = (rp - rm) / (2 * h);
  }
  Eigen::MatrixXd k_dense(model.dofs(), model.dofs());
  for (int i = 0; i < model.dofs(); ++i) {
    for (int j = 0; j < model.dofs(); ++j) k_dense(i, j) = k(i, j);
  }
  EXPECT_LT((r - r_fd).norm() / r.norm(), 1e-6);
  EXPECT_LT((k_dense - k_fd).norm() / k_dense.norm(), 1e-6);
  // Nothing outside the band of the DOF layout.
  for (int i = 0; i < model.dofs(); ++i) {
    for (int j = 0; j < model.dofs(); ++j) {
      if (std::abs(i - j) > kHalfBandwidth) {
        EXPECT_LT(std::abs(k_fd(i, j)), 1e-7);
      }
    }
  }
}

TEST(CableSystem, ResidualAndTangentAreConsistentWithTheEnergy) {
  expect_consistent_with_the_energy(CableModel(Section::from_stiffness(40.0, 1.5, 0.02), 2.0, 5));
}

// The same on a graded mesh (elements of 0.1 to 0.8 m, as a node at every clamp gives).
TEST(CableSystem, GradedMeshIsConsistentWithTheEnergy) {
  expect_consistent_with_the_energy(
      CableModel(Section::from_stiffness(40.0, 1.5, 0.02), {0.0, 0.1, 0.5, 1.3, 1.7, 2.0}));
}

// With torsion: the twist DOFs (randomly perturbed too) couple to the tangents.
TEST(CableSystem, RodWithTorsionIsConsistentWithTheEnergy) {
  expect_consistent_with_the_energy(CableModel(Section::from_stiffness(40.0, 1.5, 0.02),
                                               {0.0, 0.3, 0.7, 1.2, 1.6, 2.0}, 6,
                                               AxialStrain::kMinimallyConstrained, 1.1));
}

// The triad law loads the twist rows of the rod with torsion with the moment's component along the
// cable (in the start state exactly M . t_hat); the torsion-free model's twist rows take none.
TEST(CableSystem, PointMomentAlongTheCableTwistsTheRodWithTorsion) {
  const Vec3 direction = Vec3(1.0, 0.5, 0.2).normalized();
  const Vec3 moment(0.6, 0.4, 0.1);
  for (const bool torsion : {false, true}) {
    const CableModel model(Section::from_stiffness(40.0, 1.5, 0.02), 2.0, 5, 6,
                           AxialStrain::kMinimallyConstrained,
                           torsion ? std::optional<double>(1.1) : std::nullopt);
    CableSystem system(model);
    Loads loads;
    loads.point_moments.push_back({2, moment});
    system.set_loads(loads, 1.0);
    Eigen::VectorXd u = model.straight_state(Vec3::Zero(), direction);
    system.reset_references(u);
    Eigen::VectorXd r(model.dofs());
    system.assemble(u, r, nullptr);
    // Straight and untwisted: only the moment loads the cable.
    EXPECT_NEAR(r[twist_dof(2)], torsion ? -moment.dot(direction) : 0.0, 1e-12);
    // Tangent rows (|t| = 1): the triad law's -M x t_hat (a variation dt turns the triad by
    // t_hat x dt); the tangent law's -M x t_hat / |t_hat normal to M|^2.
    const double normal2 = 1.0 - std::pow(moment.normalized().dot(direction), 2);
    const Vec3 expected = -moment.cross(direction) / (torsion ? 1.0 : normal2);
    EXPECT_LT((r.segment<3>(tangent_dof(2)) - expected).norm(), 1e-12) << torsion;
  }
}

// set_loads with the same moment directions keeps the triad law's axis and tracking; a moment that
// changes from zero to non-zero, or turns, takes its new axis (straight along e1: the residual is
// -M x e1 in the tangent rows, -M . e1 in the twist row).
TEST(CableSystem, TriadLawFollowsChangedMoments) {
  const CableModel model(Section::from_stiffness(40.0, 1.5, 0.02), 2.0, 4, 6,
                         AxialStrain::kMinimallyConstrained, 1.1);
  CableSystem system(model);
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  system.reset_references(u);
  Eigen::VectorXd r(model.dofs());
  for (const Vec3& moment :
       {Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.0, 0.5), Vec3(0.7, 0.0, 0.0), Vec3(-0.3, 0.0, 0.0)}) {
    Loads loads;
    loads.point_moments.push_back({4, moment});
    for (const double factor : {0.5, 1.0}) {
      system.set_loads(loads, factor);
      system.assemble(u, r, nullptr);
      EXPECT_NEAR(r[twist_dof(4)], -factor * moment.x(), 1e-14) << moment.transpose();
      EXPECT_NEAR(r[tangent_dof(4, 1)], -factor * moment.z(), 1e-14) << moment.transpose();
    }
  }
}

TEST(CableSystem, DeadLoadIsTheConsistentNodalForce) {
  // Total of the consistent nodal forces of a constant line load equals w L.
  const CableModel model(Section::circular(1e7, 0.02), 4.0, 16);
  CableSystem system(model);
  Loads loads;
  loads.line_loads.push_back({[](double) { return Vec3(0.0, 0.0, -57.0); }});
  system.set_loads(loads, 0.5);
  double total_z = 0.0;
  for (int i = 0; i < model.nodes(); ++i) total_z += system.dead_load()[position_dof(i, 2)];
  EXPECT_NEAR(total_z, -0.5 * 57.0 * 4.0, 1e-10);
}

}  // namespace
}  // namespace wiresim
