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
