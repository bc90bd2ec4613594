#include <memory>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "beam/dof_layout.h"
#include "contact/box.h"
#include "contact/capsule.h"
#include "contact/cylinder.h"
#include "contact/mesh_shapes.h"
#include "contact/penalty_contact.h"
#include "contact/plane.h"
#include "contact/sphere.h"
#include "contact/triangle_mesh.h"

namespace wiresim {
namespace {

constexpr int kElements = 4;
constexpr double kLength = 1.0;
constexpr double kCableRadius = 0.01;

// A 4-element cable along x from (-0.5, 0, height), slightly perturbed so no symmetry hides an
// error. Laid out as in beam/dof_layout.h.
Eigen::VectorXd cable_state(double height, unsigned seed) {
  Eigen::VectorXd u(cable_dofs(kElements + 1));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-2e-3, 2e-3);
  for (int i = 0; i <= kElements; ++i) {
    const double x = -0.5 * kLength + kLength * i / kElements;
    u.segment<3>(position_dof(i)) = Vec3(x + noise(rng), noise(rng), height + noise(rng));
    u.segment<3>(tangent_dof(i)) = Vec3(1.0 + noise(rng), 5 * noise(rng), 5 * noise(rng));
  }
  return u;
}

struct Assembled {
  Eigen::VectorXd residual;
  Eigen::MatrixXd tangent;
};

Assembled assemble(PenaltyContact& contact, const Eigen::VectorXd& u) {
  Assembled out{Eigen::VectorXd::Zero(u.size()), Eigen::MatrixXd::Zero(u.size(), u.size())};
  contact.begin_assembly(u);
  for (int e = 0; e < kElements; ++e) {
    ElementVector r_e = ElementVector::Zero();
    ElementMatrix k_e = ElementMatrix::Zero();
    const int i0 = element_first_dof(e);
    contact.add_element(e, u.segment<kElementDofs>(i0), r_e, &k_e);
    out.residual.segment<kElementDofs>(i0) += r_e;
    out.tangent.block<kElementDofs, kElementDofs>(i0, i0) += k_e;
  }
  return out;
}

// Central differences: residual vs the energy, tangent vs the residual (h = 1e-7 m).
void expect_consistent(const ContactBody& body, double height, double smoothing_m = 0.0) {
  ContactSettings settings;
  settings.penalty_N_m2 = 1e5;
  settings.cable_radius_m = kCableRadius;
  settings.smoothing_m = smoothing_m;
  PenaltyContact contact(kElements, kLength / kElements, settings);
  contact.set_bodies({&body});
  const Eigen::VectorXd u = cable_state(height, 7);
  const Assembled exact = assemble(contact, u);
  std::vector<ContactSample> samples;
  contact.collect_samples(u, samples);
  ASSERT_GE(samples.size(), 3u) << body.kind() << ": the test needs points in contact";

  const double h = 1e-7;
  Eigen::VectorXd r_fd(u.size());
  Eigen::MatrixXd k_fd(u.size(), u.size());
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    Eigen::VectorXd up = u, um = u;
    up[i] += h;
    um[i] -= h;
    r_fd[i] = (contact.energy(up) - contact.energy(um)) / (2 * h);
    k_fd.col(i) = (assemble(contact, up).residual - assemble(contact, um).residual) / (2 * h);
  }
  EXPECT_LT((exact.residual - r_fd).norm() / exact.residual.norm(), 1e-6) << body.kind();
  EXPECT_LT((exact.tangent - k_fd).norm() / exact.tangent.norm(), 1e-6) << body.kind();
  EXPECT_LT((exact.tangent - exact.tangent.transpose()).norm(), 1e-12 * exact.tangent.norm());
}

TEST(PenaltyContact, PlaneIsConsistent) {
  const Plane floor(Vec3::Zero(), Vec3::UnitZ());
  expect_consistent(floor, kCableRadius - 0.004);
}

TEST(PenaltyContact, SphereIsConsistent) {
  const Sphere sphere(Vec3::Zero(), 0.3);
  expect_consistent(sphere, 0.3 + kCableRadius - 0.006);
}

TEST(PenaltyContact, CylinderIsConsistent) {
  const Cylinder cylinder(Vec3(0.0, -0.5, 0.0), Vec3(0.0, 0.5, 0.0), 0.3);
  expect_consistent(cylinder, 0.3 + kCableRadius - 0.006);
}

TEST(PenaltyContact, CylinderRimIsConsistent) {
  // Axis along z below the cable: the cable crosses the top cap and both rims (torus regions).
  const Cylinder cylinder(Vec3(0.0, 0.0, -0.4), Vec3(0.0, 0.0, 0.0), 0.25);
  expect_consistent(cylinder, kCableRadius - 0.004);
}

TEST(PenaltyContact, CapsuleIsConsistent) {
  const Capsule capsule(Vec3(0.0, -0.2, 0.0), Vec3(0.0, 0.2, 0.0), 0.25);
  expect_consistent(capsule, 0.25 + kCableRadius - 0.005);
}

TEST(PenaltyContact, BoxEdgeIsConsistent) {
  // A box turned 45 degrees about y: the cable runs across its top edge and both faces.
  Box box(Vec3(0.2, 0.3, 0.2));
  box.set_pose(Eigen::Isometry3d(Eigen::AngleAxisd(0.25 * M_PI, Vec3::UnitY())));
  expect_consistent(box, 0.2 * std::sqrt(2.0) + kCableRadius - 0.1);
}

TEST(PenaltyContact, MeshFacesAndEdgesAreConsistent) {
  const TriangleMesh prism(make_cylinder_mesh(Vec3(0.0, -0.5, 0.0), Vec3(0.0, 0.5, 0.0), 0.3, 12));
  expect_consistent(prism, 0.3 + kCableRadius - 0.04);
}

TEST(PenaltyContact, SmoothOnsetIsConsistentOnBothBranches) {
  // delta = 4 mm: along the cable some points are shallower than delta (quadratic force), some
  // deeper (linear); residual and tangent must match the energy on both and across.
  const Sphere sphere(Vec3::Zero(), 0.3);
  expect_consistent(sphere, 0.3 + kCableRadius - 0.006, 0.004);
  const Capsule capsule(Vec3(0.0, -0.2, 0.0), Vec3(0.0, 0.2, 0.0), 0.25);
  expect_consistent(capsule, 0.25 + kCableRadius - 0.005, 0.004);
}

TEST(PenaltyContact, SmoothOnsetForceLaw) {
  // A flat floor and a straight cable at constant penetration: the line force is eps g^2/(2 delta)
  // below delta and eps (-g - delta/2) beyond, continuous at g = -delta.
  const Plane floor(Vec3::Zero(), Vec3::UnitZ());
  ContactSettings settings;
  settings.penalty_N_m2 = 1e5;
  settings.cable_radius_m = kCableRadius;
  settings.smoothing_m = 0.004;
  PenaltyContact contact(kElements, kLength / kElements, settings);
  contact.set_bodies({&floor});
  for (double depth : {0.001, 0.004, 0.009}) {
    Eigen::VectorXd u(cable_dofs(kElements + 1));
    for (int i = 0; i <= kElements; ++i) {
      u.segment<3>(position_dof(i)) = Vec3(-0.5 + 0.25 * i, 0.0, kCableRadius - depth);
      u.segment<3>(tangent_dof(i)) = Vec3::UnitX();
    }
    std::vector<ContactSample> samples;
    contact.collect_samples(u, samples);
    ASSERT_FALSE(samples.empty());
    const double expected =
        depth < 0.004 ? 1e5 * depth * depth / (2 * 0.004) : 1e5 * (depth - 0.002);
    EXPECT_NEAR(samples.front().line_force_N_m, expected, 1e-9 * expected) << depth;
  }
}

TEST(PenaltyContact, WithoutTheCurvatureTermTheTangentIsOnlyApproximate) {
  // The thesis' tangent drops <g> dn/dr; on a curved body it then differs from the exact one.
  const Sphere sphere(Vec3::Zero(), 0.3);
  ContactSettings settings;
  settings.penalty_N_m2 = 1e5;
  settings.cable_radius_m = kCableRadius;
  PenaltyContact exact(kElements, kLength / kElements, settings);
  settings.curvature_term = false;
  PenaltyContact thesis(kElements, kLength / kElements, settings);
  exact.set_bodies({&sphere});
  thesis.set_bodies({&sphere});
  const Eigen::VectorXd u = cable_state(0.3 + kCableRadius - 0.006, 3);
  const Assembled a = assemble(exact, u);
  const Assembled b = assemble(thesis, u);
  EXPECT_LT((a.residual - b.residual).norm(), 1e-14 * a.residual.norm());
  EXPECT_GT((a.tangent - b.tangent).norm(), 1e-3 * a.tangent.norm());
}

TEST(PenaltyContact, BroadPhaseSkipsFarBodiesAndSamplesCarryTheForce) {
  // Two spheres, one far away: only the near one produces samples; the sum of the samples'
  // forces equals the residual's total force (the residual is the force on the cable, negated).
  const Sphere near(Vec3::Zero(), 0.3);
  const Sphere far(Vec3(0.0, 0.0, 50.0), 0.3);
  ContactSettings settings;
  settings.penalty_N_m2 = 1e5;
  settings.cable_radius_m = kCableRadius;
  PenaltyContact contact(kElements, kLength / kElements, settings);
  contact.set_bodies({&far, &near});
  const Eigen::VectorXd u = cable_state(0.3 + kCableRadius - 0.006, 5);
  std::vector<ContactSample> samples;
  contact.collect_samples(u, samples);
  ASSERT_FALSE(samples.empty());
  Vec3 force = Vec3::Zero();
  for (const ContactSample& s : samples) {
    EXPECT_EQ(s.body, 1);
    EXPECT_LT(s.gap_m, 0.0);
    EXPECT_DOUBLE_EQ(s.line_force_N_m, -settings.penalty_N_m2 * s.gap_m);
    force += s.weight_m * s.line_force_N_m * s.normal_W;
  }
  const Assembled a = assemble(contact, u);
  Vec3 residual_force = Vec3::Zero();
  for (int i = 0; i <= kElements; ++i) residual_force += a.residual.segment<3>(position_dof(i));
  EXPECT_LT((force + residual_force).norm(), 1e-12 * force.norm());
  EXPECT_GT(force.z(), 0.0);  // the sphere pushes the cable up, out of it
}

// The memos (where each Gauss point was last projected) skip projections, never change a result:
// along a path that carries the cable from 20 cm above a mesh to 4 cm into it while the mesh
// slides and turns, with Uzawa updates on the way, the contact object that carries its history
// assembles, augments and measures exactly as a copy of it that has forgotten every projection.
TEST(PenaltyContact, ProjectionMemosNeverChangeAResult) {
  TriangleMesh moving(make_cylinder_mesh(Vec3(0.0, -0.5, 0.0), Vec3(0.0, 0.5, 0.0), 0.3, 12));
  ASSERT_TRUE(moving.distance_is_lipschitz());
  const Sphere far(Vec3(0.0, 0.0, 3.0), 0.2);
  ContactSettings settings;
  settings.penalty_N_m2 = 1e5;
  settings.cable_radius_m = kCableRadius;
  settings.tolerance_m = 1e-4;  // the multipliers' reach enters the skipping test
  PenaltyContact carried(kElements, kLength / kElements, settings);
  carried.set_bodies({&moving, &far});
  int updates = 0;
  for (int k = 0; k <= 40; ++k) {
    moving.set_pose(Eigen::Translation3d(0.002 * k, 0.0, 0.0) *
                    Eigen::AngleAxisd(0.01 * k, Vec3::UnitY()));
    carried.update_bounds();
    const Eigen::VectorXd u = cable_state(0.3 + kCableRadius + 0.2 - 0.006 * k, 11);
    PenaltyContact forgetful = carried;
    forgetful.forget_projections();
    const Assembled a = assemble(carried, u);
    const Assembled b = assemble(forgetful, u);
    ASSERT_EQ(a.residual, b.residual) << "state " << k;
    ASSERT_EQ(a.tangent, b.tangent) << "state " << k;
    EXPECT_EQ(carried.energy(u), forgetful.energy(u));
    EXPECT_EQ(carried.deepest_penetration(u), forgetful.deepest_penetration(u));
    std::vector<double> gap_a, s_a, gap_b, s_b;
    carried.clearances(u, gap_a, s_a);
    forgetful.clearances(u, gap_b, s_b);
    EXPECT_EQ(gap_a, gap_b);
    EXPECT_EQ(s_a, s_b);
    std::vector<ContactSample> samples_a, samples_b;
    carried.collect_samples(u, samples_a);
    forgetful.collect_samples(u, samples_b);
    ASSERT_EQ(samples_a.size(), samples_b.size());
    for (size_t i = 0; i < samples_a.size(); ++i)
      EXPECT_EQ(samples_a[i].line_force_N_m, samples_b[i].line_force_N_m);
    const bool updated = carried.augment(u);
    EXPECT_EQ(updated, forgetful.augment(u));
    EXPECT_EQ(carried.largest_multiplier(), forgetful.largest_multiplier());
    if (updated) {
      ++updates;
      EXPECT_EQ(assemble(carried, u).residual, assemble(forgetful, u).residual);
    }
  }
  EXPECT_GT(updates, 3);  // the path reached the multipliers
}

// A cable run deep into a solid: the clearance is the deepest point's gap, not that of the first
// element found inside (within the body's bounds no box distance bounds the gap from below).
TEST(PenaltyContact, ClearanceFindsTheDeepestPointInsideABody) {
  const Box block(Vec3(0.6, 0.6, 0.6));
  ContactSettings settings;
  settings.penalty_N_m2 = 1e5;
  settings.cable_radius_m = kCableRadius;
  PenaltyContact contact(kElements, kLength / kElements, settings);
  contact.set_bodies({&block});
  // From just under the top face at x = -0.5 down to the centre at x = +0.5.
  Eigen::VectorXd u = cable_state(0.0, 2);
  for (int i = 0; i <= kElements; ++i) {
    u[position_dof(i) + 2] = 0.55 - 0.55 * i / kElements;
    u.segment<3>(tangent_dof(i)) = Vec3(1.0, 0.0, -0.55).normalized() * 1.14;
  }
  std::vector<double> gap_m, s_m;
  contact.clearances(u, gap_m, s_m);
  std::vector<ContactSample> samples;  // every Gauss point is inside: all of them press
  contact.collect_samples(u, samples);
  ASSERT_EQ(samples.size(), static_cast<size_t>(kElements * settings.gauss_points));
  const auto deepest = std::min_element(
      samples.begin(), samples.end(),
      [](const ContactSample& a, const ContactSample& b) { return a.gap_m < b.gap_m; });
  EXPECT_EQ(gap_m[0], deepest->gap_m);
  EXPECT_EQ(s_m[0], deepest->s_m);
  // The first element reaches 0.2 m deep, the cable 0.41 m, near its middle.
  EXPECT_LT(gap_m[0], -0.4);
}

}  // namespace
}  // namespace wiresim
