#include "verify/b2.h"

#include <cmath>

#include <gtest/gtest.h>

namespace wiresim {
namespace {

TEST(B2, IterationsPerStepAndQuadraticConvergence) {
  for (int elements : {4, 8, 16}) {
    const B2Row row = run_b2(elements);
    ASSERT_TRUE(row.converged);
    EXPECT_LE(row.newton_iterations / 40.0, 3.5) << elements << " elements";
  }
  // Quadratic convergence: the last update is at most C times the square of the one before.
  const B2Row row = run_b2(16, 40, 1);
  const auto& d = row.increment_history;
  ASSERT_GE(d.size(), 3u);
  const double last = d[d.size() - 1], before = d[d.size() - 2];
  EXPECT_LT(last, 10.0 * before * before);
  EXPECT_LT(last, 1e-6);
}

TEST(B2, MidpointConvergesUnderRefinement) {
  const B2Row m16 = run_b2(16), m32 = run_b2(32), m64 = run_b2(64);
  const double d1 = (m32.midpoint_m - m16.midpoint_m).norm();
  const double d2 = (m64.midpoint_m - m32.midpoint_m).norm();
  EXPECT_LT(d2, d1 / 8.0);  // at least third order
  EXPECT_LT(d2, 1e-3);      // m, on a displacement of about 60 m
}

}  // namespace
}  // namespace wiresim
