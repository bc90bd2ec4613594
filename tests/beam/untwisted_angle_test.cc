#include "beam/untwisted_angle.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <random>
#include <type_traits>

#include <gtest/gtest.h>

#include "beam/autodiff_hessian.h"
#include "beam/random_vectors.h"

namespace wiresim {
namespace {

// The closed-form gradient and Hessian of beta against nested forward-mode AutoDiff of the
// scalar-generic untwisted_relative_angle, for non-unit tangents turned up to ~1 rad from each
// other and from their references.
TEST(UntwistedAngle, ClosedFormDerivativesMatchAutoDiff) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  double worst_gradient = 0.0, worst_hessian = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    TangentPair x;
    x << 1.3 * (Eigen::Vector3d(1.0, u(rng), u(rng))), 0.9 * Eigen::Vector3d(1.0, u(rng), u(rng));
    std::array<ReferenceTriad, 2> references;
    for (auto& reference : references) {
      const Eigen::Vector3d t = (Eigen::Vector3d(1.0, u(rng), u(rng))).normalized();
      const Eigen::Vector3d v = random_unit(rng);
      reference = {t, (v - v.dot(t) * t).normalized()};
    }
    const auto beta = [&references](const auto& v) {
      using S = typename std::decay_t<decltype(v)>::Scalar;
      return untwisted_relative_angle<S>(v.template head<3>(), v.template tail<3>(), references[0],
                                         references[1]);
    };
    TangentPair g_ad, g;
    TangentPairHessian h_ad, h;
    const double value_ad = value_gradient_hessian<6>(beta, x, g_ad, &h_ad);
    const double value =
        untwisted_relative_angle_derivatives(x, references[0], references[1], g, &h);
    EXPECT_NEAR(value, value_ad, 1e-15);
    EXPECT_LT((g - g_ad).norm(), 1e-13 * g_ad.norm()) << "trial " << trial;
    EXPECT_LT((h - h_ad).norm(), 1e-13 * h_ad.norm()) << "trial " << trial;
    worst_gradient = std::max(worst_gradient, (g - g_ad).norm() / g_ad.norm());
    worst_hessian = std::max(worst_hessian, (h - h_ad).norm() / h_ad.norm());
  }
  std::printf("[ measured ] beta closed form vs AutoDiff: gradient %.2e, Hessian %.2e\n",
              worst_gradient, worst_hessian);
}

}  // namespace
}  // namespace wiresim
