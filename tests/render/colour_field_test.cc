// The `twist` colour field: |twist rate| relative to max_twist_rate when every cable has one (a
// utilisation whose range reaches at least the limit), else the rate in the job's angle unit.
#include "render/colour_field.h"

#include <numbers>

#include <gtest/gtest.h>

#include "support/twisted_cable.h"

namespace wiresim::render {
namespace {

SectionSample twisting(double rate_radpm) {
  SectionSample s;
  s.twist_rate_radpm = rate_radpm;
  return s;
}

TEST(ColourField, TwistRelativeToTheCablesLimit) {
  Job job = test_support::twisted_cable_job();
  job.render.field = ColourField::kTwist;
  job.cables[0].limits.max_twist_rate_radpm = 2.0;
  const FieldScale scale = field_scale(job, job.cables[0]);
  EXPECT_EQ(field_value(ColourField::kTwist, twisting(-3.0), scale), 1.5);  // |rate| / limit
  EXPECT_EQ(field_value(ColourField::kTwist, twisting(1.0), scale), 0.5);
  EXPECT_EQ(field_label(job), "twist utilisation |kappa_3|/max [-]");
  // The limit is the top colour until the run exceeds it.
  EXPECT_EQ(field_range_max(job, 0.25), 1.0);
  EXPECT_EQ(field_range_max(job, 1.5), 1.5);
}

TEST(ColourField, TwistWithoutALimitIsTheRateInTheJobsAngleUnit) {
  Job job = test_support::twisted_cable_job();
  job.render.field = ColourField::kTwist;
  EXPECT_DOUBLE_EQ(
      field_value(ColourField::kTwist, twisting(-1.0), field_scale(job, job.cables[0])),
      180.0 / std::numbers::pi);
  EXPECT_EQ(field_label(job), "twist rate |kappa_3| [deg/m]");
  EXPECT_EQ(field_range_max(job, 0.25), 0.25);  // the run's largest
  job.angles_in_degrees = false;
  EXPECT_EQ(field_value(ColourField::kTwist, twisting(-1.0), field_scale(job, job.cables[0])), 1.0);
  EXPECT_EQ(field_label(job), "twist rate |kappa_3| [rad/m]");
  // One cable without a limit: one colour bar cannot mix a ratio with a rate.
  job.cables.push_back(job.cables[0]);
  job.cables[0].limits.max_twist_rate_radpm = 2.0;
  EXPECT_EQ(field_value(ColourField::kTwist, twisting(3.0), field_scale(job, job.cables[0])), 3.0);
}

TEST(ColourField, TheOtherFieldsKeepTheirMeaning) {
  Job job = test_support::twisted_cable_job();
  job.cables[0].limits.min_bend_radius_m = 0.2;
  SectionSample s;
  s.stress_max_Pa = 3.0e6;
  s.bend_radius_m = 0.4;
  s.axial_strain = 0.002;
  const FieldScale scale = field_scale(job, job.cables[0]);
  EXPECT_EQ(field_value(ColourField::kStress, s, scale), 3.0);
  EXPECT_EQ(field_value(ColourField::kBendUtilisation, s, scale), 0.5);
  EXPECT_DOUBLE_EQ(field_value(ColourField::kAxialStrain, s, scale), 0.2);
  EXPECT_EQ(field_label(job), "combined stress [MPa]");
  EXPECT_EQ(field_range_max(job, 0.0), 1.0);
  job.cables[0].limits.min_bend_radius_m.reset();  // 10 d
  EXPECT_EQ(field_value(ColourField::kBendUtilisation, s, field_scale(job, job.cables[0])), 0.5);
}

}  // namespace
}  // namespace wiresim::render
