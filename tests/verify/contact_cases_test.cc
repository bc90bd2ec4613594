// The contact benchmarks (B3, B4: thesis 5.4; docs/verification.md) and the mesh comparison,
// with issue #3's bounds.
#include "verify/contact_cases.h"

#include <cmath>

#include <gtest/gtest.h>

namespace wiresim {
namespace {

TEST(B3, GapIsExactWithTwoOrMoreContactPoints) {
  // Exact solution: g = -p / eps at every point (thesis 5.4.1). The bound sits just above the
  // round-off floor: the gap is 1e-6 m computed from positions of size R = 10 m (ulp 1.8e-15).
  for (int points = 2; points <= 6; ++points) {
    const B3Row row = run_b3(points);
    ASSERT_TRUE(row.converged);
    EXPECT_EQ(row.contact_points, 10 * points);
    EXPECT_LE(row.max_rel_gap_error, 1e-9) << points << " points";
  }
  // One point per element does not integrate the consistent load, so it cannot be exact.
  EXPECT_GT(run_b3(1).max_rel_gap_error, 1e-3);
}

TEST(B4, ConvergesToTheHelixWithOrderAboveThreePointThree) {
  const B4Row four = run_b4(4);
  const B4Row eight = run_b4(8);
  const B4Row sixteen = run_b4(16);
  const B4Row thirty_two = run_b4(32);
  for (const B4Row* row : {&four, &eight, &sixteen, &thirty_two}) ASSERT_TRUE(row->converged);
  const double order = std::log(four.l2_error / thirty_two.l2_error) / std::log(8.0);
  EXPECT_GE(order, 3.3);
  EXPECT_LT(thirty_two.l2_error, 1e-6);
  // Monotone in between.
  EXPECT_LT(eight.l2_error, four.l2_error);
  EXPECT_LT(sixteen.l2_error, eight.l2_error);
  // On the exact helix the gap is g0 everywhere; 32 elements reproduce it closely.
  EXPECT_LT(thirty_two.max_penetration_error, 1e-3);
}

TEST(B4, CurvatureTermKeepsNewtonAtFourIterationsPerStep) {
  const B4Row exact = run_b4(16, 100, true);
  const B4Row thesis = run_b4(16, 100, false);
  ASSERT_TRUE(exact.converged);
  EXPECT_LE(exact.newton_iterations, 4 * 100);
  // Dropping the term (the thesis' tangent) costs iterations: linear instead of quadratic.
  EXPECT_GT(thesis.newton_iterations, exact.newton_iterations);
}

TEST(Mesh, TessellatedCylinderConvergesToTheAnalyticOne) {
  const MeshRow coarse = run_mesh_vs_cylinder(16);
  const MeshRow fine = run_mesh_vs_cylinder(256);
  ASSERT_TRUE(coarse.converged);
  ASSERT_TRUE(fine.converged);
  EXPECT_LT(fine.difference, coarse.difference / 16.0);  // order > 1 in the facet count
  EXPECT_LT(fine.difference, 1e-3);
  EXPECT_NEAR(fine.contact_force_mesh_N, fine.contact_force_analytic_N,
              1e-3 * fine.contact_force_analytic_N);
}

TEST(Mesh, SphereContactForceBalancesReactionsAndLoad) {
  const SphereRow row = run_sphere_press();
  ASSERT_TRUE(row.converged);
  EXPECT_GT(row.contact_force_N, 0.1 * row.load_N);  // the sphere carries a real share
  EXPECT_LT(row.balance_error, 1e-8);
  EXPECT_LT(row.max_penetration_m, 0.01);  // less than the cable radius
}

}  // namespace
}  // namespace wiresim
