#include "beam/gauss_legendre.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace wiresim {

GaussRule gauss_legendre(int n) {
  if (n < 1 || n > GaussRule::kMaxPoints) {
    throw std::invalid_argument("gauss_legendre: point count must be in 1.." +
                                std::to_string(GaussRule::kMaxPoints) + ", got " +
                                std::to_string(n));
  }
  GaussRule rule;
  rule.count = n;
  for (int i = 0; i < n; ++i) {
    // Chebyshev-like initial guess for the i-th root, refined by Newton on P_n.
    double x = -std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      const double pn = (n == 1) ? x : p1;
      const double pn_minus_1 = (n == 1) ? 1.0 : p0;
      dp = n * (x * pn - pn_minus_1) / (x * x - 1.0);
      const double step = pn / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.points[i] = x;
    rule.weights[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return rule;
}

}  // namespace wiresim
