#include "beam/gauss_legendre.h"

#include <cmath>

#include <gtest/gtest.h>

namespace wiresim {
namespace {

// Exact integral of x^k over [-1, 1].
double monomial_integral(int k) {
  return (k % 2 == 1) ? 0.0 : 2.0 / (k + 1);
}

TEST(GaussLegendre, IntegratesPolynomialsOfDegree2nMinus1Exactly) {
  for (int n = 1; n <= GaussRule::kMaxPoints; ++n) {
    const GaussRule rule = gauss_legendre(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += rule.weights[i] * std::pow(rule.points[i], k);
      EXPECT_NEAR(sum, monomial_integral(k), 1e-14) << "n=" << n << " k=" << k;
    }
    // ... and not degree 2n (the rule is Gaussian, not better).
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += rule.weights[i] * std::pow(rule.points[i], 2 * n);
    EXPECT_GT(std::abs(sum - monomial_integral(2 * n)), 1e-8) << "n=" << n;
  }
}

TEST(GaussLegendre, KnownTwoAndThreePointRules) {
  const GaussRule two = gauss_legendre(2);
  EXPECT_NEAR(two.points[0], -1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(two.weights[0], 1.0, 1e-15);
  const GaussRule three = gauss_legendre(3);
  EXPECT_NEAR(three.points[2], std::sqrt(0.6), 1e-15);
  EXPECT_NEAR(three.weights[1], 8.0 / 9.0, 1e-15);
}

TEST(GaussLegendre, RejectsBadCounts) {
  EXPECT_THROW(gauss_legendre(0), std::invalid_argument);
  EXPECT_THROW(gauss_legendre(GaussRule::kMaxPoints + 1), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim
