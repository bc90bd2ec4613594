// `wiresim run` and `wiresim compare` on jobs with sliding attachments, as a user calls them: the
// max_slip limit's exit codes and FAIL line, the retraction device's stroke check and event
// lines, and compare naming a ring whose largest slip changed.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "support/run_command.h"
#include "support/sliding_jobs.h"

namespace {

namespace fs = std::filesystem;
using wiresim::test_support::CommandRun;
using wiresim::test_support::retraction_job;
using wiresim::test_support::ring_job;
using wiresim::test_support::wiresim;

class SlidingCommand : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_sliding_cli_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Writes the job as DIR/<name>.yaml and runs it into DIR/<name>.
  CommandRun run(const std::string& name, const std::string& job) {
    const fs::path path = dir_ / (name + ".yaml");
    std::ofstream(path) << job;
    return wiresim("run -q --no-render " + path.string() + " -o " + (dir_ / name).string());
  }
  nlohmann::json report(const std::string& name) {
    std::ifstream in(dir_ / name / "report.json");
    return nlohmann::json::parse(in);
  }
  fs::path dir_;
};

TEST_F(SlidingCommand, MaxSlipPassesExitZeroAndFailsExitOneNamingTheRing) {
  const CommandRun pass = run("loose", ring_job("limits: {max_slip: 500}\n"));
  ASSERT_EQ(pass.exit_code, 0) << pass.out;
  EXPECT_NE(pass.out.find("pass cable 'c' max_slip: worst"), std::string::npos) << pass.out;
  EXPECT_NE(pass.out.find("ring 'r' on 'c': slip "), std::string::npos) << pass.out;
  // The limit under the run's largest slip (report.json's, as the results give it).
  const nlohmann::json loose = report("loose");
  const double worst_m = loose["sliding"][0]["max_abs_slip"]["value"].get<double>();
  const int step = loose["sliding"][0]["max_abs_slip"]["step"].get<int>();
  ASSERT_GT(worst_m, 0.05);
  const CommandRun fail =
      run("tight", ring_job("limits: {max_slip: " + std::to_string(0.9e3 * worst_m) + "}\n"));
  EXPECT_EQ(fail.exit_code, 1) << fail.out;
  const size_t line = fail.out.find("FAIL cable 'c' max_slip: worst");
  ASSERT_NE(line, std::string::npos) << fail.out;
  const std::string text = fail.out.substr(line, fail.out.find('\n', line) - line);
  EXPECT_NE(text.find("at step " + std::to_string(step) + ", t = "), std::string::npos) << text;
  EXPECT_NE(text.find("(r)"), std::string::npos) << text;
}

TEST_F(SlidingCommand, StrokeEndIsAFailureWithItsTimeAndAnEventLine) {
  const CommandRun held = run("held", retraction_job(200, "[50, 350]"));
  EXPECT_EQ(held.exit_code, 1) << held.out;
  EXPECT_NE(held.out.find("FAIL cable 'c' stroke: device 'device' at the end of its stroke (max, "
                          "0.35 m) from t = "),
            std::string::npos)
      << held.out;
  EXPECT_NE(held.out.find("  event              device 'device' at the end of its stroke"),
            std::string::npos)
      << held.out;
  EXPECT_NE(held.out.find(", stroke "), std::string::npos) << held.out;
  EXPECT_NE(held.out.find(" (limits 50 ... 350 mm), pull "), std::string::npos) << held.out;
  const CommandRun free = run("free", retraction_job(5, "[50, 600]"));
  EXPECT_EQ(free.exit_code, 0) << free.out;
  EXPECT_NE(free.out.find("pass cable 'c' stroke: device 'device' within its stroke"),
            std::string::npos)
      << free.out;
  EXPECT_EQ(free.out.find("event"), std::string::npos) << free.out;
}

TEST_F(SlidingCommand, CompareNamesTheRingWhoseLargestSlipGrew) {
  ASSERT_EQ(run("old", ring_job("", 350)).exit_code, 0);
  ASSERT_EQ(run("new", ring_job("", 300)).exit_code, 0);
  const double old_slip = report("old")["sliding"][0]["max_abs_slip"]["value"].get<double>();
  const double new_slip = report("new")["sliding"][0]["max_abs_slip"]["value"].get<double>();
  ASSERT_GT(new_slip, old_slip);  // the ring moves further: more cable slides through
  const CommandRun r =
      wiresim("compare " + (dir_ / "old").string() + " " + (dir_ / "new").string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("WORSE  cable 'c' 'r' max_abs_slip: "), std::string::npos) << r.out;
  // The same run against itself: nothing about the ring.
  const CommandRun same =
      wiresim("compare " + (dir_ / "old").string() + " " + (dir_ / "old").string());
  EXPECT_EQ(same.exit_code, 0) << same.out;
  EXPECT_EQ(same.out.find("'r'"), std::string::npos) << same.out;
}

}  // namespace
