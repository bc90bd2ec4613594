// contact.tolerance (augmented Lagrangian; length, `auto` or `off`) and the contact limits
// min_clearance (a length of either sign) and max_body_force (N).
#include <string>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::kWorldJob;

Job loaded(const std::string& yaml) {
  return parse_job(yaml, "good.yaml");
}

// kWorldJob in millimetres (radius 10 mm).
std::string in_mm() {
  return "units: {length: mm}\n" +
         test::with(test::with(test::with(kWorldJob, "radius: 0.01", "radius: 10"), "length: 2",
                               "length: 2000"),
                    "[1, 0, 0], tangent", "[1000, 0, 0], tangent");
}

TEST(JobContactTolerance, DefaultsToOnePercentOfTheRadius) {
  const Job job = loaded(std::string(kWorldJob));
  EXPECT_DOUBLE_EQ(job.cables[0].contact.tolerance_m, 0.01 * 0.01);
  EXPECT_DOUBLE_EQ(loaded(std::string(kWorldJob) + "    contact: {tolerance: auto}\n")
                       .cables[0]
                       .contact.tolerance_m,
                   1e-4);
}

TEST(JobContactTolerance, OffIsPurePenaltyAndALengthIsInTheFileUnit) {
  EXPECT_EQ(loaded(std::string(kWorldJob) + "    contact: {tolerance: off}\n")
                .cables[0]
                .contact.tolerance_m,
            0.0);
  EXPECT_DOUBLE_EQ(
      loaded(in_mm() + "    contact: {tolerance: 0.05}\n").cables[0].contact.tolerance_m, 5e-5);
}

TEST(JobContactTolerance, BadValuesAreReportedWhereTheyAre) {
  // The cable's keys start on line 3 of kWorldJob; contact is the 9th line.
  expect_single_error(std::string(kWorldJob) + "    contact: {tolerance: -1}\n", 9, 26,
                      "cables[0].contact.tolerance", "positive");
  expect_single_error(std::string(kWorldJob) + "    contact: {tolerance: 0}\n", 9, 26,
                      "cables[0].contact.tolerance", "positive");
  expect_single_error(std::string(kWorldJob) + "    contact: {tolerance: tight}\n", 9, 26,
                      "cables[0].contact.tolerance", "'auto', 'off' or a length");
}

TEST(JobContactLimits, ClearanceMayBeNegativeAndBodyForceIsNewtons) {
  const Job job = loaded(in_mm() + "limits: {min_clearance: -2, max_body_force: 150}\n");
  EXPECT_DOUBLE_EQ(job.limits.min_clearance_m.value_or(1.0), -0.002);
  EXPECT_EQ(job.limits.max_body_force_N, 150.0);
  EXPECT_EQ(job.cables[0].limits.min_clearance_m, job.limits.min_clearance_m);
  const Job cleared = loaded(std::string(kWorldJob) + "    limits: {min_clearance: off}\n" +
                             "limits: {min_clearance: 0.005}\n");
  EXPECT_DOUBLE_EQ(cleared.limits.min_clearance_m.value_or(-1.0), 0.005);
  EXPECT_FALSE(cleared.cables[0].limits.min_clearance_m);
  expect_single_error(std::string(kWorldJob) + "limits: {max_body_force: -3}\n", 9, 26,
                      "limits.max_body_force", "positive");
  expect_single_error(std::string(kWorldJob) + "limits: {min_clearance: near}\n", 9, 25,
                      "limits.min_clearance", "a length");
}

TEST(JobContactLimits, CableClearanceIsALengthOfEitherSignInTheFileUnit) {
  const Job job = loaded(in_mm() + "limits: {min_cable_clearance: -3}\n");
  EXPECT_DOUBLE_EQ(job.limits.min_cable_clearance_m.value_or(1.0), -0.003);
  EXPECT_EQ(job.cables[0].limits.min_cable_clearance_m, job.limits.min_cable_clearance_m);
  // A cable's own value overrides the job's; `off` switches it off for that cable.
  const Job own = loaded(in_mm() + "    limits: {min_cable_clearance: 5}\n" +
                         "limits: {min_cable_clearance: 0}\n");
  EXPECT_DOUBLE_EQ(own.limits.min_cable_clearance_m.value_or(1.0), 0.0);
  EXPECT_DOUBLE_EQ(own.cables[0].limits.min_cable_clearance_m.value_or(1.0), 0.005);
  const Job cleared = loaded(std::string(kWorldJob) + "    limits: {min_cable_clearance: off}\n" +
                             "limits: {min_cable_clearance: 0.005}\n");
  EXPECT_FALSE(cleared.cables[0].limits.min_cable_clearance_m);
  EXPECT_FALSE(loaded(std::string(kWorldJob)).limits.min_cable_clearance_m);
  expect_single_error(std::string(kWorldJob) + "limits: {min_cable_clearance: near}\n", 9, 31,
                      "limits.min_cable_clearance", "a length");
  expect_single_error(std::string(kWorldJob) + "limits: {min_cable_clearance: 1 m}\n", 9, 31,
                      "limits.min_cable_clearance", "a length");
}

}  // namespace
}  // namespace wiresim
