// e1's reference and its column (verify/column_elastica.h, verify/buckling_cases.h).
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "verify/buckling_cases.h"
#include "verify/column_elastica.h"

namespace wiresim {
namespace {

const double kEuler = std::numbers::pi * std::numbers::pi / 4.0;  // L = 1, EI = 1

TEST(ColumnElastica, ShootingMeetsTheClosedFormWhenInextensibleAndPerfect) {
  for (double factor : {1.1, 1.5, 3.0, 8.0}) {
    const ColumnElastica shot = solve_column_elastica(1.0, 1.0, 1e15, factor * kEuler, 0.0, 8000);
    const ColumnElastica exact = column_elastica_closed_form(1.0, 1.0, factor * kEuler);
    EXPECT_NEAR((shot.tip_m - exact.tip_m).norm(), 0.0, 1e-9) << factor;
    EXPECT_NEAR(shot.tip_angle_rad, exact.tip_angle_rad, 1e-9) << factor;
    EXPECT_NEAR(shot.root_curvature_1_m, exact.root_curvature_1_m, 1e-8) << factor;
  }
}

TEST(ColumnElastica, TheMomentAtTheClampBalancesTheTipForce) {
  // EI theta'(0) is the moment of the tip force about the clamp: P y_tip - H x_tip.
  const double p = 1.5 * kEuler, h = 0.01 * p;
  const ColumnElastica c = solve_column_elastica(1.0, 1.0, 1e6, p, h, 4000);
  EXPECT_NEAR(c.root_curvature_1_m, p * c.tip_m.y() + h * c.tip_m.x(), 1e-10);
  EXPECT_GT(c.tip_m.y(), 0.0);  // the branch that leans towards +y
}

TEST(ColumnElastica, LoadsOutsideTheFirstModeAreRejected) {
  EXPECT_THROW(solve_column_elastica(1.0, 1.0, 1e6, 0.9 * kEuler, 0.0), std::invalid_argument);
  EXPECT_THROW(solve_column_elastica(1.0, 1.0, 1e6, 9.5 * kEuler, 0.0), std::invalid_argument);
  EXPECT_THROW(column_elastica_closed_form(1.0, 1.0, 0.5 * kEuler), std::invalid_argument);
}

TEST(CaseE1, TheColumnBucklesToTheElasticaAtDefaultSettings) {
  const ColumnRow row = run_column(1.5, 32);
  ASSERT_TRUE(row.converged);
  EXPECT_EQ(row.negative_eigenvalues, 0);
  EXPECT_LE((row.tip_m - row.reference_tip_m).norm(), 1e-5);
  EXPECT_EQ(row.first_indefinite_step, 4);  // the step from 0.9 to 1.2 P_E
  EXPECT_LT(row.critical_from, 1.0);
  EXPECT_GE(row.critical_to, 1.0);
}

}  // namespace
}  // namespace wiresim
