// The torsion verification cases t1 to t4 (docs/verification.md): the measured numbers meet
// their bounds.
#include "verify/torsion_cases.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "verify/verify_case.h"

namespace wiresim {
namespace {

// t1: torque +-GJ phi / L at both clamps and twist phi to 1e-10, past one and two full turns.
TEST(T1, PureTorsionTorqueAndTwist) {
  const CaseResult result = verify_t1();
  ASSERT_EQ(result.json["rows"].size(), 5u);
  for (const auto& row : result.json["rows"]) {
    EXPECT_TRUE(row["converged"].get<bool>());
    EXPECT_LE(row["torque_error"].get<double>(), kT1Tolerance) << "phi " << row["phi"];
    EXPECT_LE(row["twist_error"].get<double>(), kT1Tolerance) << "phi " << row["phi"];
    EXPECT_GT(row["torque_far"].get<double>(), 0.0);
    EXPECT_LT(row["torque_near"].get<double>(), 0.0);
  }
  EXPECT_GT(result.json["rows"][4]["phi"].get<double>(), 4.0 * std::numbers::pi);
  EXPECT_TRUE(result.passed);
}

// t2: the tip returns to the clamp at order >= 3.5, and the rod stays planar and untwisted.
TEST(T2, RollUpIntoAFullCircle) {
  const CaseResult result = verify_t2();
  ASSERT_EQ(result.json["rows"].size(), 4u);
  for (const auto& row : result.json["rows"]) {
    EXPECT_TRUE(row["converged"].get<bool>());
    EXPECT_LE(row["tip_error"].get<double>(), row["bound"].get<double>()) << row["elements"];
    EXPECT_LE(row["difference_torsion_free"].get<double>(), kT2TwistTolerance);
    EXPECT_LE(row["max_twist"].get<double>(), kT2TwistTolerance);
    EXPECT_LE(row["max_out_of_plane"].get<double>(), kT2TwistTolerance);
  }
  EXPECT_LT(result.json["rows"][3]["tip_error"].get<double>(), 1e-4);
  EXPECT_GE(result.json["order"].get<double>(), kT2MinimumOrder);
  EXPECT_TRUE(result.passed);
}

// t3: the tip of the cantilever under an end moment at 40 degrees to it meets the closed-form helix
// of the triad law to 1e-6 (position / L and frame, rad) at 32 elements, at order >= 3.5, with a
// clear twisting share of the moment.
TEST(T3, EndMomentAlongAndAcrossTheRod) {
  const CaseResult result = verify_t3();
  ASSERT_EQ(result.json["rows"].size(), 3u);
  for (const auto& row : result.json["rows"]) {
    EXPECT_TRUE(row["converged"].get<bool>());
    EXPECT_LE(row["fixed_point_residual"].get<double>(), kT3FixedPointTolerance);
    EXPECT_GE(row["along_cable"].get<double>(), 0.5) << row["elements"];
  }
  const auto& finest = result.json["rows"][2];
  EXPECT_EQ(finest["elements"].get<int>(), 32);
  EXPECT_LE(finest["tip_error"].get<double>(), kT3Tolerance);
  EXPECT_LE(finest["frame_error"].get<double>(), kT3Tolerance);
  EXPECT_GE(result.json["order"].get<double>(), kT3MinimumOrder);
  EXPECT_TRUE(result.passed);
}

TEST(T4, GreenhillRoot) {
  const double mu = greenhill_mu();
  EXPECT_NEAR(std::tan(0.5 * mu), 0.5 * mu, 1e-9);
  EXPECT_NEAR(mu, 8.986818916, 1e-8);
  EXPECT_NEAR(mu / std::numbers::pi, 2.8606, 1e-4);
}

// t4: the first negative pivot at phi_cr = mu EI / GJ within 1e-3 (16 and 32 elements), and a
// stable, clearly buckled shape at 1.2 phi_cr where the straight rod is unstable.
TEST(T4, CriticalTwistAndBuckledShape) {
  const CaseResult result = verify_t4();
  for (const auto& row : result.json["rows"]) {
    EXPECT_TRUE(row["converged"].get<bool>());
    EXPECT_LE(row["bracket_relative"].get<double>(), kT4Bracket);
    if (row["bounded"].get<bool>()) {
      EXPECT_LE(row["relative_error"].get<double>(), kT4Tolerance) << row["elements"];
    }
  }
  const auto& buckled = result.json["buckled"];
  EXPECT_TRUE(buckled["converged"].get<bool>());
  EXPECT_EQ(buckled["negative_eigenvalues"].get<int>(), 0);
  EXPECT_GT(buckled["negative_eigenvalues_straight"].get<int>(), 0);
  EXPECT_GE(buckled["max_deflection"].get<double>(), kT4MinimumDeflection);
  EXPECT_TRUE(result.passed);
}

}  // namespace
}  // namespace wiresim
