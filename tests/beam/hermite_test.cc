#include "beam/hermite.h"

#include <gtest/gtest.h>

namespace wiresim {
namespace {

// The Hermite basis interpolates node values and node slopes (with respect to s).
TEST(Hermite, InterpolatesEndValuesAndSlopes) {
  const double l = 2.5;
  const HermiteBasis left = hermite_basis(-1.0, l);
  const HermiteBasis right = hermite_basis(1.0, l);
  const double expected_left[4] = {1, 0, 0, 0};
  const double expected_right[4] = {0, 0, 1, 0};
  const double slope_left[4] = {0, 1, 0, 0};
  const double slope_right[4] = {0, 0, 0, 1};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(left.value[k], expected_left[k], 1e-15);
    EXPECT_NEAR(right.value[k], expected_right[k], 1e-15);
    EXPECT_NEAR(left.d_ds[k], slope_left[k], 1e-15);
    EXPECT_NEAR(right.d_ds[k], slope_right[k], 1e-15);
  }
}

// A straight line r(s) = a + b s and a cubic are reproduced exactly.
TEST(Hermite, ReproducesCubicsExactly) {
  const double l = 1.7;
  // f(s) = 1 + 2 s - 0.5 s^2 + 0.3 s^3 on s in [0, l].
  auto f = [](double s) { return 1.0 + 2.0 * s - 0.5 * s * s + 0.3 * s * s * s; };
  auto df = [](double s) { return 2.0 - s + 0.9 * s * s; };
  auto ddf = [](double s) { return -1.0 + 1.8 * s; };
  const double q[4] = {f(0.0), df(0.0), f(l), df(l)};
  for (double xi : {-1.0, -0.6, 0.0, 0.3, 0.9}) {
    const double s = 0.5 * l * (1.0 + xi);
    const HermiteBasis b = hermite_basis(xi, l);
    double v = 0.0, dv = 0.0, ddv = 0.0;
    for (int k = 0; k < 4; ++k) {
      v += b.value[k] * q[k];
      dv += b.d_ds[k] * q[k];
      ddv += b.d2_ds2[k] * q[k];
    }
    EXPECT_NEAR(v, f(s), 1e-13);
    EXPECT_NEAR(dv, df(s), 1e-13);
    EXPECT_NEAR(ddv, ddf(s), 1e-12);
  }
}

}  // namespace
}  // namespace wiresim
