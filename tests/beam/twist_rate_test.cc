#include "beam/twist_rate.h"

#include <algorithm>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "beam/autodiff_hessian.h"
#include "beam/material_triad.h"

namespace wiresim {
namespace {

// The closed-form gradient and Hessian of omega_SR against nested forward-mode AutoDiff of the
// scalar-generic smallest_rotation_twist_rate, at random non-unit, strongly curved inputs.
TEST(TwistRate, ClosedFormDerivativesMatchAutoDiff) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst_gradient = 0.0, worst_hessian = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    TwistRateInputs x;
    for (int i = 0; i < 9; ++i) x[i] = u(rng);
    x.segment<3>(0) += Eigen::Vector3d(1.5, 0.0, 0.0);  // t_1 and r' away from antiparallel
    x.segment<3>(3) += Eigen::Vector3d(1.2, 0.0, 0.0);
    const auto omega = [](const auto& v) {
      using S = typename std::decay_t<decltype(v)>::Scalar;
      return smallest_rotation_twist_rate<S>(v.template segment<3>(0), v.template segment<3>(3),
                                             v.template segment<3>(6));
    };
    TwistRateInputs g_ad, g;
    TwistRateHessian h_ad, h;
    const double value_ad = value_gradient_hessian<9>(omega, x, g_ad, &h_ad);
    const double value = smallest_rotation_twist_rate_derivatives(x, g, &h);
    EXPECT_NEAR(value, value_ad, 1e-15 * (1.0 + std::abs(value_ad)));
    EXPECT_LT((g - g_ad).norm(), 1e-13 * g_ad.norm()) << "trial " << trial;
    EXPECT_LT((h - h_ad).norm(), 1e-13 * h_ad.norm()) << "trial " << trial;
    EXPECT_LT((h - h.transpose()).norm(), 1e-15 * h.norm());
    TwistRateInputs g_only;
    EXPECT_EQ(smallest_rotation_twist_rate_derivatives(x, g_only, nullptr), value);
    EXPECT_EQ(g_only, g);
    worst_gradient = std::max(worst_gradient, (g - g_ad).norm() / g_ad.norm());
    worst_hessian = std::max(worst_hessian, (h - h_ad).norm() / h_ad.norm());
  }
  std::printf("[ measured ] omega_SR closed form vs AutoDiff: gradient %.2e, Hessian %.2e\n",
              worst_gradient, worst_hessian);
}

}  // namespace
}  // namespace wiresim
