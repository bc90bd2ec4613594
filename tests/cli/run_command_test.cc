// `wiresim run` and `wiresim validate` as a user calls them: exit codes and what lands on disk.
#include "support/run_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using wiresim::test_support::CommandRun;
using wiresim::test_support::wiresim;

const char* kRope = R"(name: rope
cables:
  - name: rope
    length: 1.2
    radius: 0.005
    axial_stiffness: 1.0e7
    bending_stiffness: 1.0e-4
    weight_per_length: 10
    elements: 16
    attachments:
      - {name: a, position: [0, 0, 0]}
      - {name: b, position: [1, 0, 0]}
    contact: {enabled: false}
solver: {init_steps: 10, weight_steps: 10%s}
)";

class RunCommand : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_cli_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write_job(const std::string& name, const std::string& solver_extra) {
    char text[2048];
    std::snprintf(text, sizeof text, kRope, solver_extra.c_str());
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  fs::path dir_;
};

TEST_F(RunCommand, SuccessWritesResultsAndCsv) {
  const fs::path job = write_job("rope.yaml", "");
  const fs::path out = dir_ / "out";
  const CommandRun r = wiresim("run -q " + job.string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("Newton iterations"), std::string::npos);
  EXPECT_NE(r.out.find("solve wall time"), std::string::npos);
  std::ifstream in(out / "results.json");
  const nlohmann::json results = nlohmann::json::parse(in);
  EXPECT_EQ(results["schema"], "wiresim.results/2");
  EXPECT_EQ(results["summary"]["status"], "ok");
  EXPECT_EQ(results["cables"][0]["name"], "rope");
  EXPECT_EQ(results["steps"].back()["cables"][0]["nodes"].size(), 17u);
  EXPECT_TRUE(fs::exists(out / "steps.csv"));
}

TEST_F(RunCommand, BadJobExitsTwoAndWritesNothing) {
  const fs::path job = write_job("bad.yaml", ", init_stpes: 3");
  const fs::path out = dir_ / "out_bad";
  const CommandRun r = wiresim("run " + job.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("bad.yaml:14:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("init_stpes"), std::string::npos);
  EXPECT_NE(r.out.find("did you mean"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(wiresim("validate " + job.string()).exit_code, 2);
  EXPECT_EQ(wiresim("validate " + write_job("good.yaml", "").string()).exit_code, 0);
}

TEST_F(RunCommand, SolverFailureExitsThreeAndKeepsConvergedSteps) {
  const fs::path job = write_job("fail.yaml", ", max_cutbacks: 0, snap_iterations: 0");
  const fs::path out = dir_ / "out_fail";
  const CommandRun r = wiresim("run -q " + job.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("did not converge"), std::string::npos);
  std::ifstream in(out / "results.json");
  const nlohmann::json results = nlohmann::json::parse(in);
  EXPECT_EQ(results["summary"]["status"], "failed");
  EXPECT_GT(results["steps"].size(), 0u);
  EXPECT_NE(results["summary"]["failure"].get<std::string>().find("step "), std::string::npos);
}

TEST_F(RunCommand, ExistingOutputIsReplacedOnlyByASuccessfulRunOrAFinishedFailure) {
  const fs::path out = dir_ / "out_replace";
  const fs::path good = write_job("good2.yaml", "");
  ASSERT_EQ(wiresim("run -q " + good.string() + " -o " + out.string()).exit_code, 0);
  std::ofstream(out / "old.txt") << "old";  // inside a wiresim output: replaced with it
  const fs::path bad = write_job("bad2.yaml", ", weight_steps: -1");
  EXPECT_EQ(wiresim("run -q " + bad.string() + " -o " + out.string()).exit_code, 2);
  EXPECT_TRUE(fs::exists(out / "old.txt"));  // a rejected job leaves the old results alone
  EXPECT_EQ(wiresim("run -q " + good.string() + " -o " + out.string()).exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "old.txt"));
  EXPECT_TRUE(fs::exists(out / "results.json"));
}

// A clamp 45 mm inside a ball (cable radius 5 mm) is a job problem the solver cannot see:
// `validate` and `run` say so, and the run still goes ahead.
TEST_F(RunCommand, AClampInsideABodyIsAWarning) {
  const fs::path job = dir_ / "ball.yaml";
  std::ofstream(job) << R"(name: ball
bodies:
  - {name: ball, sphere: {center: [0, 0, 0], radius: 0.1}}
cables:
  - name: rope
    length: 1.0
    radius: 0.005
    youngs_modulus: 1.0e9
    weight_per_length: 1
    attachments:
      - {name: a, position: [-0.6, 0, 0], tangent: [1, 0, 0]}
      - {name: b, position: [0, 0, 0.06]}
render: {enabled: false}
)";
  const std::string warning =
      "cable 'rope': attachment 'b' holds the cable 45.0 mm inside body 'ball' at t = 0.000 s";
  const CommandRun validate = wiresim("validate " + job.string());
  EXPECT_EQ(validate.exit_code, 0) << validate.out;
  EXPECT_NE(validate.out.find("warning: " + warning), std::string::npos) << validate.out;
  const fs::path out = dir_ / "out_ball";
  const CommandRun run = wiresim("run -q " + job.string() + " -o " + out.string());
  EXPECT_NE(run.out.find(warning), std::string::npos) << run.out;
  std::ifstream in(out / "report.md");
  const std::string report(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(report.find("## Warnings\n\n- " + warning), std::string::npos) << report;
}

// A cable of E = 1 Pa cannot carry its weight: the first step never converges. Nothing was
// judged, so no document may show a pass: every limit is "not evaluated", and exit 3.
TEST_F(RunCommand, AFirstStepThatCannotConvergeEvaluatesNoLimit) {
  const fs::path job = dir_ / "limp.yaml";
  std::ofstream(job) << R"(name: limp
cables:
  - name: rope
    length: 1.2
    radius: 0.005
    youngs_modulus: 1
    weight_per_length: 10
    attachments:
      - {name: a, position: [0, 0, 0], tangent: [1, 0, 0]}
      - {name: b, position: [1, 0, 0]}
    contact: {enabled: false}
limits: {min_bend_radius: 10d, max_stress: 1.0e7, max_clamp_force: 100}
render: {enabled: false}
)";
  const fs::path out = dir_ / "out_limp";
  const CommandRun r = wiresim("run -q " + job.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  for (const char* limit : {"min_bend_radius", "max_stress", "max_clamp_force"}) {
    EXPECT_NE(r.out.find(std::string("not evaluated cable 'rope' ") + limit + " (limit "),
              std::string::npos)
        << r.out;
  }
  EXPECT_EQ(r.out.find("pass cable"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("margin"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 of 3 limit checks passed, 3 not evaluated"), std::string::npos) << r.out;

  std::ifstream md_in(out / "report.md");
  const std::string md(std::istreambuf_iterator<char>(md_in), {});
  EXPECT_NE(md.find("**FAIL**"), std::string::npos) << md;
  EXPECT_NE(md.find("0 of 3 limit checks passed, 3 not evaluated"), std::string::npos) << md;
  EXPECT_EQ(md.find("| pass |"), std::string::npos) << md;
  EXPECT_NE(md.find("| not evaluated | rope | max_stress |"), std::string::npos) << md;

  std::ifstream json_in(out / "report.json");
  const nlohmann::json report = nlohmann::json::parse(json_in);
  EXPECT_FALSE(report["passed"].get<bool>());
  ASSERT_EQ(report["checks"].size(), 3u);
  for (const nlohmann::json& check : report["checks"]) {
    EXPECT_EQ(check["status"], "not_evaluated") << check;
    EXPECT_FALSE(check["passed"].get<bool>()) << check;
    EXPECT_TRUE(check["worst_value"].is_null()) << check;
    EXPECT_NE(check["reason"].get<std::string>().find("the run stopped at step 0"),
              std::string::npos)
        << check;
  }

  std::ifstream junit_in(out / "junit.xml");
  const std::string junit(std::istreambuf_iterator<char>(junit_in), {});
  size_t errors = 0;
  for (size_t at = junit.find("<error message=\"not evaluated"); at != std::string::npos;
       at = junit.find("<error message=\"not evaluated", at + 1)) {
    ++errors;
  }
  EXPECT_EQ(errors, 3u) << junit;
  EXPECT_EQ(junit.find("classname=\"rope\" name=\"max_stress\"></testcase>"), std::string::npos)
      << junit;
  EXPECT_NE(junit.find("tests=\"4\" failures=\"1\" errors=\"3\""), std::string::npos) << junit;
}

}  // namespace
