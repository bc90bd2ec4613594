// The twist limits on a hand-built run with known worsts (tests/support/twisted_cable.h): the
// worst value, its step, time, place and margin; the torsion-free model is never a pass by
// zeros; the stress check names what it measures.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "reports/documents.h"
#include "reports/twist_summary.h"
#include "support/twisted_cable.h"

namespace wiresim::reports {
namespace {

using test_support::kWorstTorque;
using test_support::kWorstTwistRate;

const LimitCheck* find(const std::vector<LimitCheck>& checks, const std::string& limit) {
  for (const LimitCheck& c : checks) {
    if (c.limit == limit) return &c;
  }
  return nullptr;
}

Job job_with_limits(double twist_rate, double torque) {
  Job job = test_support::twisted_cable_job();
  job.cables[0].limits.max_twist_rate_radpm = twist_rate;
  job.cables[0].limits.max_torque_Nm = torque;
  return job;
}

TEST(TwistLimits, AViolatedTwistRateAndTorqueNameTheirWorstPlaceAndTime) {
  const Job job = job_with_limits(3.0, 0.4);
  const RunResult run = test_support::twisted_cable_run();
  const Report report = make_report(job, run);
  ASSERT_EQ(report.checks.size(), 2u);
  EXPECT_EQ(report.checks[0].limit, "max_twist_rate");  // in the documented order
  const LimitCheck* rate = find(report.checks, "max_twist_rate");
  ASSERT_NE(rate, nullptr);
  EXPECT_EQ(rate->status, CheckStatus::kFailed);
  EXPECT_EQ(rate->unit, "rad/m");
  EXPECT_EQ(rate->worst_value, kWorstTwistRate);
  EXPECT_EQ(rate->step, 1);
  EXPECT_EQ(rate->time_s, 0.5);
  EXPECT_EQ(rate->s_m, 0.625);
  EXPECT_EQ(rate->where, "base - mid");
  EXPECT_DOUBLE_EQ(rate->margin, (3.0 - 4.0) / 3.0);
  const LimitCheck* torque = find(report.checks, "max_torque");
  ASSERT_NE(torque, nullptr);
  EXPECT_EQ(torque->status, CheckStatus::kFailed);
  EXPECT_EQ(torque->unit, "N m");
  EXPECT_EQ(torque->worst_value, kWorstTorque);
  EXPECT_EQ(torque->step, 2);
  EXPECT_EQ(torque->time_s, 1.0);
  EXPECT_EQ(torque->s_m, 1.5);
  EXPECT_EQ(torque->where, "mid - tool");
  EXPECT_EQ(describe(*torque),
            "FAIL cable 'rope' max_torque: worst 0.5 N m > limit 0.4 N m at step 2, t = 1.000 s, "
            "s = 1.500 m (mid - tool), margin -25.0 %");
}

TEST(TwistLimits, LimitsAboveTheWorstPass) {
  const Job job = job_with_limits(4.5, 0.6);
  const RunResult run = test_support::twisted_cable_run();
  const Report report = make_report(job, run);
  ASSERT_EQ(report.checks.size(), 2u);
  for (const LimitCheck& c : report.checks) EXPECT_EQ(c.status, CheckStatus::kPassed) << c.limit;
  EXPECT_DOUBLE_EQ(find(report.checks, "max_torque")->margin, (0.6 - 0.5) / 0.6);
}

TEST(TwistLimits, TheTorsionFreeModelIsNotEvaluatedNotPassed) {
  Job job = job_with_limits(4.5, 0.6);
  job.cables[0].model = CableModelKind::kTorsionFree;
  RunResult run = test_support::twisted_cable_run();
  const Report report = make_report(job, run);
  ASSERT_EQ(report.checks.size(), 2u);
  for (const LimitCheck& c : report.checks) {
    EXPECT_EQ(c.status, CheckStatus::kNotEvaluated) << c.limit;
    EXPECT_EQ(c.reason, "the cable's model is torsion-free: it computes no twist");
    EXPECT_EQ(c.step, -1);
    EXPECT_TRUE(std::isnan(c.worst_value));
  }
}

TEST(TwistLimits, TheStressCheckSaysItIsTheCombinedVonMisesStress) {
  Job job = test_support::twisted_cable_job();
  job.cables[0].limits.max_stress_Pa = 1.0e6;
  const RunResult run = test_support::twisted_cable_run();
  const Report report = make_report(job, run);
  ASSERT_EQ(report.checks.size(), 1u);
  EXPECT_EQ(report.checks[0].worst_value, 2.0e6);  // stress_max, not the shear alone
  EXPECT_EQ(
      describe(report.checks[0])
          .rfind("FAIL cable 'rope' max_stress: worst combined (von Mises) stress 2e+06 Pa > limit",
                 0),
      0u)
      << describe(report.checks[0]);
}

TEST(TwistDocuments, ReportJsonHoldsTheTwistEnvelopeAndWorsts) {
  const Job job = job_with_limits(3.0, 0.4);
  const RunResult run = test_support::twisted_cable_run();
  const Report report = make_report(job, run);
  const nlohmann::json j = report_json(report);
  const nlohmann::json& cable = j["cables"][0];
  EXPECT_EQ(cable["worst"]["max_twist_rate"]["value"], kWorstTwistRate);
  EXPECT_EQ(cable["worst"]["max_twist_rate"]["step"], 1);
  EXPECT_EQ(cable["worst"]["max_twist_rate"]["where"], "base - mid");
  EXPECT_EQ(cable["worst"]["max_torque"]["s"], 1.5);
  EXPECT_EQ(cable["worst"]["max_shear_stress"]["value"], 3.0e6);
  EXPECT_EQ(cable["worst"]["max_shear_stress"]["step"], 2);
  ASSERT_EQ(cable["steps"].size(), 3u);
  EXPECT_DOUBLE_EQ(cable["steps"][2]["end_to_end_twist"].get<double>(), 0.3 * 3 * 2.0);
  EXPECT_EQ(cable["steps"][0]["max_twist_rate"], 0.1);
}

TEST(TwistDocuments, TheHtmlReportPlotsTheTwistOnlyForTheRodWithTorsion) {
  Job job = job_with_limits(3.0, 0.4);
  const RunResult run = test_support::twisted_cable_run();
  const std::string html = report_html(make_report(job, run), "");
  for (const char* text :
       {"alt='max |twist rate|'", "alt='max |torque|'", "alt='twist base to tool'",
        "alt='twist angle'", "alt='max combined (von Mises) stress'",
        "twist along its length at step 1 (t = 0.500 s, its largest twist rate 229.2 deg/m at "
        "s = 0.625 m)",
        "tool (s = 2.000 m, swivel, world)"}) {
    EXPECT_NE(html.find(text), std::string::npos) << text;
  }
  job.cables[0].model = CableModelKind::kTorsionFree;
  const std::string free = report_html(make_report(job, run), "");
  EXPECT_EQ(free.find("alt='max |twist rate|'"), std::string::npos);
  EXPECT_EQ(free.find("twist along its length"), std::string::npos);
}

TEST(TwistSummary, NamesTheLargestTwistRateAndTorqueWithPlaceAndTime) {
  Job job = test_support::twisted_cable_job();
  const RunResult run = test_support::twisted_cable_run();
  EXPECT_EQ(twist_summary(make_report(job, run), 0),
            "    max twist rate      229.2 deg/m (step 1, t = 0.500 s, s = 0.625 m, base - mid)\n"
            "    max torque          0.5 N m (step 2, t = 1.000 s, s = 1.500 m, mid - tool)\n");
  job.angles_in_degrees = false;
  EXPECT_EQ(twist_summary(make_report(job, run), 0).rfind("    max twist rate      4 rad/m", 0),
            0u);
  job.cables[0].model = CableModelKind::kTorsionFree;
  EXPECT_EQ(twist_summary(make_report(job, run), 0), "");
}

// report.md names them too, also without a twist limit, and not for the torsion-free model.
TEST(TwistSummary, TheMarkdownReportListsTheLargestTwistRateAndTorque) {
  Job job = test_support::twisted_cable_job();
  const RunResult run = test_support::twisted_cable_run();
  const std::string md = report_markdown(make_report(job, run));
  EXPECT_NE(md.find("- max twist rate 229.2 deg/m (step 1, t = 0.500 s, s = 0.625 m, base - mid)\n"
                    "- max torque 0.5 N m (step 2, t = 1.000 s, s = 1.500 m, mid - tool)\n"),
            std::string::npos)
      << md;
  job.cables[0].model = CableModelKind::kTorsionFree;
  EXPECT_EQ(report_markdown(make_report(job, run)).find("max torque"), std::string::npos);
}

}  // namespace
}  // namespace wiresim::reports
