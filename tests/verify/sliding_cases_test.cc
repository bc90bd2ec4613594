// The sliding verification cases s2 and s3 (docs/verification.md): the measured numbers meet
// their bounds, and the runs on meshes the suite does not print do too.
#include "verify/sliding_cases.h"

#include <cmath>

#include <gtest/gtest.h>

#include "verify/verify_case.h"

namespace wiresim {
namespace {

// s2: the ring's force is normal to the cable, each leg keeps its first integral, and the legs
// carry one tension within the discretisation error of the point force.
TEST(S2, RingForceIsNormalAndTheLegsCarryOneTension) {
  const CaseResult result = verify_s2();
  ASSERT_EQ(result.json["rows"].size(), 4u);
  for (const auto& row : result.json["rows"]) {
    EXPECT_TRUE(row["converged"].get<bool>());
    EXPECT_LE(row["normal_error"].get<double>(), kS2NormalTolerance) << row["elements"];
    EXPECT_LE(row["tension_jump"].get<double>(), kS2JumpTolerance) << row["elements"];
    EXPECT_LE(row["tension_spread"].get<double>(), kS2SpreadTolerance) << row["elements"];
    // The ring moved towards the first clamp, so cable left that leg.
    EXPECT_LT(row["s"].get<double>(), 0.5);
    EXPECT_GT(row["ring_force"].get<double>(), 10.0);
  }
  EXPECT_TRUE(result.passed);
  // The finest mesh agrees with the others on where the ring ends up, to the mesh error.
  const double fine = result.json["rows"][3]["s"].get<double>();
  EXPECT_NEAR(result.json["rows"][0]["s"].get<double>(), fine, 1e-4);
}

// s3: slid to the end of its travel, the stop takes the whole load along the cable.
TEST(S3, StopHoldsAtTheEndOfTheTravel) {
  const CaseResult result = verify_s3();
  EXPECT_TRUE(result.passed);
  for (const int n : {4, 8, 10, 16, 32, 64}) {
    const StopRow row = run_s3(n);
    ASSERT_TRUE(row.converged) << n;
    EXPECT_EQ(row.stop, -1) << n;
    EXPECT_NEAR(row.slip_m, -0.1, 1e-12) << n;
    EXPECT_LE(row.force_error, kS3Tolerance) << n;
    EXPECT_LE(row.normal_force_N, kS3Tolerance) << n;
  }
}

}  // namespace
}  // namespace wiresim

namespace wiresim {
namespace {

// s1: the cable's force on the carriage is the pull, H - w z is one number along the whole
// cable, in the device too, and the shape converges with the mesh.
TEST(S1, RetractionDevicePullsWithItsForce) {
  const CaseResult result = verify_s1();
  ASSERT_EQ(result.json["rows"].size(), 5u);
  for (const auto& row : result.json["rows"]) {
    EXPECT_TRUE(row["converged"].get<bool>());
    EXPECT_LE(row["carriage_force_error"].get<double>(), kS1ForceTolerance) << row["elements"];
    EXPECT_LE(row["first_integral_spread"].get<double>(), kS1SpreadTolerance) << row["elements"];
    // The sagging cable takes more than the chord: the device pays out a little, within stroke.
    EXPECT_GT(row["s"].get<double>(), 1.0);
    EXPECT_LT(row["stroke"].get<double>(), 0.6);
    EXPECT_GT(row["sag"].get<double>(), 0.02);
  }
  EXPECT_GE(result.json["order"].get<double>(), kS1MinimumOrder);
  EXPECT_LE(result.json["rows"][4]["shape_error"].get<double>(), kS1ShapeTolerance);
  EXPECT_TRUE(result.passed);
}

}  // namespace
}  // namespace wiresim
