// The twist limits (max_twist_rate in the job's angle unit per metre, whatever the length unit;
// max_torque in N m), their per-cable overrides, and the twist colour field of the renderer.
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::kWorldJob;

constexpr double kPi = std::numbers::pi;

Job loaded(const std::string& yaml) {
  return parse_job(yaml, "good.yaml");
}

TEST(JobTwistLimits, TwistRateInDegreesPerMetreAndTorqueInNewtonMetres) {
  const Job job =
      loaded(std::string(kWorldJob) + "limits: {max_twist_rate: 90, max_torque: 2.5}\n");
  ASSERT_TRUE(job.limits.max_twist_rate_radpm);
  EXPECT_NEAR(*job.limits.max_twist_rate_radpm, kPi / 2, 1e-15);
  EXPECT_EQ(job.limits.max_torque_Nm, 2.5);
  // Every cable carries the job's.
  EXPECT_EQ(job.cables[0].limits.max_twist_rate_radpm, job.limits.max_twist_rate_radpm);
  EXPECT_EQ(job.cables[0].limits.max_torque_Nm, 2.5);
  EXPECT_FALSE(loaded(std::string(kWorldJob)).limits.max_twist_rate_radpm);
}

TEST(JobTwistLimits, TwistRateFollowsTheAngleUnitButStaysPerMetre) {
  EXPECT_EQ(
      loaded("units: {angle: rad}\n" + std::string(kWorldJob) + "limits: {max_twist_rate: 1.5}\n")
          .limits.max_twist_rate_radpm,
      1.5);
  // In a mm file a per-metre value stays per metre (as max_contact_force stays N/m), and the
  // torque N m.
  const std::string mm = "units: {length: mm}\n" +
                         test::with(test::with(test::with(kWorldJob, "radius: 0.01", "radius: 10"),
                                               "length: 2", "length: 2000"),
                                    "[1, 0, 0], tangent", "[1000, 0, 0], tangent") +
                         "limits: {max_twist_rate: 180, max_torque: 3, max_contact_force: 40}\n";
  const Job job = loaded(mm);
  EXPECT_NEAR(*job.limits.max_twist_rate_radpm, kPi, 1e-15);
  EXPECT_EQ(job.limits.max_torque_Nm, 3.0);
  EXPECT_EQ(job.limits.max_contact_force_N_m, 40.0);
}

TEST(JobTwistLimits, CableOverridesAndClears) {
  const Job job = loaded(std::string(kWorldJob) +
                         "    limits: {max_torque: off, max_twist_rate: 360}\n"
                         "limits: {max_torque: 2, max_twist_rate: 90}\n");
  EXPECT_EQ(job.limits.max_torque_Nm, 2.0);
  EXPECT_NEAR(*job.limits.max_twist_rate_radpm, kPi / 2, 1e-15);
  EXPECT_FALSE(job.cables[0].limits.max_torque_Nm);
  EXPECT_NEAR(*job.cables[0].limits.max_twist_rate_radpm, 2 * kPi, 1e-15);
}

TEST(JobTwistLimits, MustBePositiveAndFinite) {
  const std::string job(kWorldJob);
  expect_single_error(job + "limits: {max_twist_rate: -5}\n", 9, 26, "limits.max_twist_rate",
                      "must be positive, got -5");
  expect_single_error(job + "limits: {max_twist_rate: 0}\n", 9, 26, "limits.max_twist_rate",
                      "must be positive, got 0");
  expect_single_error(job + "limits: {max_twist_rate: .inf}\n", 9, 26, "limits.max_twist_rate",
                      "must be a finite number, got .inf");
  expect_single_error(job + "limits: {max_torque: 0}\n", 9, 22, "limits.max_torque",
                      "must be positive, got 0");
  expect_single_error(job + "limits: {max_torque: 2e12}\n", 9, 22, "limits.max_torque",
                      "must be at most 1e+12 N m, got 2e12");
  expect_single_error(job + "limits: {max_torque: ten}\n", 9, 22, "limits.max_torque",
                      "expected a number, got a string 'ten'");
  // In a cable's own limits, with its key path.
  expect_single_error(job + "    limits: {max_twist_rate: -1}\n", 9, 30,
                      "cables[0].limits.max_twist_rate", "must be positive, got -1");
}

TEST(JobTwistLimits, MisspeltLimitSuggestsTheTwistKeys) {
  expect_single_error(std::string(kWorldJob) + "limits: {max_twist_rat: 5}\n", 9, 10,
                      "limits.max_twist_rat", "did you mean 'max_twist_rate'?");
}

TEST(JobRenderField, TwistColoursTheCableByItsTwist) {
  EXPECT_EQ(loaded(std::string(kWorldJob) + "render: {field: twist}\n").render.field,
            ColourField::kTwist);
  EXPECT_EQ(loaded(std::string(kWorldJob) + "render: {field: contact_force}\n").render.field,
            ColourField::kContactForce);
  expect_single_error(std::string(kWorldJob) + "render: {field: twst}\n", 9, 17, "render.field",
                      "'twst' is not one of 'stress', 'bend_utilisation', 'axial_strain', "
                      "'contact_force' or 'twist' (did you mean 'twist'?)");
}

}  // namespace
}  // namespace wiresim
