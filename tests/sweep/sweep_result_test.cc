// A variant's result: its verdict from the exit code, its checks from report.json, the worst
// margin, and why it did not pass from its log.
#include "sweep/sweep_result.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace wiresim::sweep {
namespace {

namespace fs = std::filesystem;

ProcessOutcome exited(int code) {
  ProcessOutcome o;
  o.started = true;
  o.exit_code = code;
  return o;
}

TEST(SweepResult, VerdictsFollowTheExitCodes) {
  EXPECT_EQ(verdict_of(exited(0)), Verdict::kPassed);
  EXPECT_EQ(verdict_of(exited(1)), Verdict::kLimitViolated);
  EXPECT_EQ(verdict_of(exited(2)), Verdict::kInvalid);
  EXPECT_EQ(verdict_of(exited(3)), Verdict::kSolverFailure);
  EXPECT_EQ(verdict_of(exited(4)), Verdict::kOutputError);
  EXPECT_EQ(verdict_of(exited(127)), Verdict::kCrashed);
  ProcessOutcome killed = exited(-1);
  killed.signal = 9;
  EXPECT_EQ(verdict_of(killed), Verdict::kCrashed);
  EXPECT_EQ(verdict_of(ProcessOutcome{}), Verdict::kCrashed);
  EXPECT_STREQ(verdict_name(Verdict::kLimitViolated), "limit_violated");
}

class RunFolder : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_sweep_result_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  fs::path dir_;
};

TEST_F(RunFolder, ChecksAndTheWorstMarginComeFromReportJson) {
  write("report.json", R"({"schema": "wiresim.report/1", "status": "ok", "failure": "",
    "checks": [
      {"cable": "c", "limit": "max_stress", "unit": "Pa", "limit_value": 5e6,
       "worst_value": 3e6, "margin": 0.4, "status": "passed", "step": 7, "time": 1.5,
       "s": 0.25, "where": "a", "reason": ""},
      {"cable": "c", "limit": "min_bend_radius", "unit": "m", "limit_value": 0.4,
       "worst_value": 0.1, "margin": -0.75, "status": "failed", "step": 9, "time": 2.0,
       "s": 1.0, "where": "b", "reason": ""},
      {"cable": "c", "limit": "max_torque", "unit": "N m", "limit_value": 1,
       "worst_value": null, "margin": null, "status": "not_evaluated", "step": -1,
       "time": 0, "s": 0, "where": "", "reason": "torsion-free"}]})");
  write("log.txt", "summary\nwiresim: a limit is violated (see report.md)\n");
  VariantResult v;
  v.process = exited(1);
  v.verdict = verdict_of(v.process);
  read_run(dir_, v);
  ASSERT_TRUE(v.has_report);
  ASSERT_EQ(v.checks.size(), 3u);
  EXPECT_EQ(v.checks[1].limit, "min_bend_radius");
  EXPECT_EQ(v.checks[1].worst_value, 0.1);
  EXPECT_EQ(v.checks[1].step, 9);
  EXPECT_FALSE(v.checks[2].margin.has_value());
  EXPECT_EQ(v.checks[2].reason, "torsion-free");
  EXPECT_EQ(v.worst_margin, -0.75);
  EXPECT_EQ(v.worst_check, "c min_bend_radius");
  EXPECT_EQ(v.report_status, "ok");
}

TEST_F(RunFolder, WithoutAReportTheLogSaysWhy) {
  write("log.txt",
        "variants/v001.yaml:12:5: cables[0].elements: must be at least 1\n"
        "wiresim: the job was rejected; nothing was written\n");
  VariantResult v;
  v.process = exited(2);
  v.verdict = verdict_of(v.process);
  read_run(dir_, v);
  EXPECT_FALSE(v.has_report);
  EXPECT_EQ(v.message, "variants/v001.yaml:12:5: cables[0].elements: must be at least 1");
  write("report.json", "{ broken");
  VariantResult w;
  w.process = exited(1);
  w.verdict = verdict_of(w.process);
  read_run(dir_, w);
  EXPECT_FALSE(w.has_report);
  EXPECT_NE(w.message.find("report.json is unreadable"), std::string::npos) << w.message;
}

TEST(SweepResult, CountsAndCheckKeys) {
  SweepResult r;
  VariantResult a, b;
  a.verdict = Verdict::kPassed;
  CheckResult check;
  check.cable = "c";
  check.limit = "max_stress";
  check.status = "passed";
  a.checks = {check};
  b.verdict = Verdict::kInvalid;
  r.variants = {a, b};
  EXPECT_EQ(describe(count_verdicts(r)), "2 variants: 1 passed, 1 invalid");
  const std::vector<CheckKey> keys = check_keys(r);
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_NE(find_check(r.variants[0], keys[0]), nullptr);
  EXPECT_EQ(find_check(r.variants[1], keys[0]), nullptr);
}

}  // namespace
}  // namespace wiresim::sweep
