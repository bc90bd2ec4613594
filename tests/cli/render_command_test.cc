// `wiresim render DIR` on results files it did not write, or (results of before
// wiresim.results/2, which need their job) whose job was edited after the run: each is refused
// with exit 2, a message naming the place, no crash and nothing written. And results of now,
// which render on their own: the same frames after the job and its STL file are gone.
// (CI runs these under ASan and UBSan, where a read past an array is a failure of its own.)
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "support/run_command.h"
#include "support/two_cable_job.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using wiresim::test_support::CommandRun;
using wiresim::test_support::kTwoCableJob;
using wiresim::test_support::replaced;
using wiresim::test_support::wiresim;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class RenderCommand : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_render_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    job_ = dir_ / "two.yaml";
    std::ofstream(job_) << kTwoCableJob;
    out_ = dir_ / "out";
    const CommandRun run = wiresim("run -q --no-render " + job_.string() + " -o " + out_.string());
    ASSERT_EQ(run.exit_code, 0) << run.out;
  }
  void TearDown() override { fs::remove_all(dir_); }

  [[nodiscard]] json results() const { return json::parse(read_text(out_ / "results.json")); }
  void write_results(const std::string& text) const {
    std::ofstream(out_ / "results.json", std::ios::binary) << text;
  }
  void write_results(const json& j) const { write_results(j.dump()); }
  // j as a wiresim.results/1 file (no world, render settings, cable limits or poses): rendering
  // it needs the job.
  [[nodiscard]] static json as_version_1(json j) {
    j["schema"] = "wiresim.results/1";
    j.erase("render");
    j.erase("world");
    for (json& c : j["cables"]) {
      c.erase("model");
      c.erase("limits");
    }
    for (json& step : j["steps"]) {
      step.erase("bodies");
      step.erase("links");
      step.erase("cable_clearance");  // added later than version 2, never in a version 1 file
    }
    return j;
  }
  void make_version_1() const { write_results(as_version_1(results())); }

  // Renders and expects exit 2 with `message` in the output, the output directory untouched.
  void expect_refused(const std::string& message) const {
    std::set<std::string> before;
    for (const auto& entry : fs::directory_iterator(out_)) {
      before.insert(entry.path().filename().string());
    }
    const std::string results_before = read_text(out_ / "results.json");
    const CommandRun r = wiresim("render " + out_.string());
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("rendered"), std::string::npos) << r.out;
    std::set<std::string> after;
    for (const auto& entry : fs::directory_iterator(out_)) {
      after.insert(entry.path().filename().string());
    }
    EXPECT_EQ(after, before);
    EXPECT_EQ(read_text(out_ / "results.json"), results_before);
  }
  // "DIR/results.json: LOCATION: " as the messages begin.
  [[nodiscard]] std::string at(const std::string& location) const {
    return (out_ / "results.json").string() + ": " + location + ": ";
  }

  fs::path dir_;
  fs::path job_;
  fs::path out_;
};

TEST_F(RenderCommand, RendersItsOwnRun) {
  const CommandRun r = wiresim("render " + out_.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("rendered 3 frames"), std::string::npos) << r.out;  // every 4th of 8, last
  EXPECT_TRUE(fs::exists(out_ / "frames" / "iso_00016.png"));
}

TEST_F(RenderCommand, StepsWithoutNodes) {
  json j = results();
  j["steps"][10]["cables"][0]["nodes"] = json::array();
  write_results(j);
  expect_refused(at("steps[10].cables[0].nodes") +
                 "expected 9 entries (one per node of cable 'hose': elements + 1), found 0");
}

TEST_F(RenderCommand, MoreCablesThanTheJob) {
  // A consistent file with a third cable: only the job can tell it is not this run's.
  json j = as_version_1(results());
  json spare = j["cables"][1];
  spare["name"] = "spare";
  j["cables"].push_back(spare);
  for (json& step : j["steps"]) step["cables"].push_back(step["cables"][1]);
  write_results(j);
  expect_refused(at("cables") + "3 cable(s) in the results, 2 in the job");
}

TEST_F(RenderCommand, FewerCablesThanTheJob) {
  json j = as_version_1(results());
  j["cables"].erase(1);
  for (json& step : j["steps"]) step["cables"].erase(1);
  write_results(j);
  expect_refused(at("cables") + "1 cable(s) in the results, 2 in the job");
}

TEST_F(RenderCommand, MoreCablesInAStepThanInTheFile) {
  json j = results();
  j["steps"][12]["cables"].push_back(j["steps"][12]["cables"][0]);
  write_results(j);
  expect_refused(at("steps[12].cables") +
                 "expected 2 entries (one per cable in \"cables\"), found 3");
}

TEST_F(RenderCommand, JobEditedAfterTheRunElements) {
  make_version_1();
  std::ofstream(job_) << replaced(kTwoCableJob, "    elements: 10\n", "    elements: 14\n");
  expect_refused(at("cables[1].elements") + "10 elements of cable 'tether' in the results, 14 in " +
                 "the job: the job " + job_.string() + " no longer matches these results");
}

TEST_F(RenderCommand, JobEditedAfterTheRunACableAdded) {
  make_version_1();
  const std::string job = kTwoCableJob;
  const size_t tether = job.find("  - name: tether");
  const std::string tether_text = job.substr(tether, job.find("solver:") - tether);
  std::ofstream(job_) << replaced(job, tether_text,
                                  tether_text + replaced(tether_text, "name: tether", "name: b2"));
  expect_refused(at("cables") + "2 cable(s) in the results, 3 in the job");
}

TEST_F(RenderCommand, JobEditedAfterTheRunTrajectory) {
  make_version_1();
  std::ofstream(job_) << replaced(kTwoCableJob, "joints: [45, 200]", "joints: [30, 200]");
  expect_refused(at("steps[9].joints[0]") + "joint 1 at t = 0.25 s is");
}

TEST_F(RenderCommand, TruncatedJson) {
  const std::string text = read_text(out_ / "results.json");
  write_results(text.substr(0, text.size() / 2));
  expect_refused("results.json:");
  const CommandRun r = wiresim("render " + out_.string());
  EXPECT_NE(r.out.find(": not valid JSON: "), std::string::npos) << r.out;
  write_results(std::string());
  expect_refused("not valid JSON");
}

TEST_F(RenderCommand, NanAndStringsWhereNumbersBelong) {
  const std::string text = read_text(out_ / "results.json");
  write_results(replaced(text, "\"solve_seconds\":", "\"solve_seconds\":NaN,\"was\":"));
  expect_refused("results.json:4:");
  write_results(text);  // a valid file again
  json j = results();
  j["steps"][14]["cables"][1]["sections"][3]["stress_max"] = "12 MPa";
  write_results(j);
  expect_refused(at("steps[14].cables[1].sections[3].stress_max") +
                 "expected a number, found \"12 MPa\"");
  j = results();
  j["steps"][14]["cables"][1]["sections"][3]["stress_max"] = nullptr;
  write_results(j);
  expect_refused(at("steps[14].cables[1].sections[3].stress_max") +
                 "expected a number, found null");
}

TEST_F(RenderCommand, HugeCounts) {
  json j = results();
  j["cables"][0]["elements"] = 2147483647;
  write_results(j);
  expect_refused(at("cables[0].elements") +
                 "expected an integer from 1 to 100000, found 2147483647");
  j = results();
  j["cables"][0]["elements"] = 1e300;
  write_results(j);
  expect_refused(at("cables[0].elements") + "expected an integer, found 1e+300");
  j = results();
  j["summary"]["steps"] = 1000000000000;
  write_results(j);
  expect_refused(at("summary.steps") + "expected an integer from 0 to 2147483647");
}

TEST_F(RenderCommand, NegativeIndices) {
  json j = results();
  j["steps"][15]["cables"][1]["contact"][0]["element"] = -1;
  write_results(j);
  expect_refused(at("steps[15].cables[1].contact[0].element") +
                 "expected an integer from 0 to 9, found -1");
  j = results();
  j["steps"][15]["index"] = -15;
  write_results(j);
  expect_refused(at("steps[15].index") + "expected an integer from 0 to 2147483647, found -15");
  j = results();
  j["cables"][1]["attachments"][0]["link"] = -7;
  write_results(j);
  expect_refused(at("cables[1].attachments[0].link") + "expected an integer from -1 to");
}

TEST_F(RenderCommand, NoResultsFile) {
  fs::remove(out_ / "results.json");
  const CommandRun r = wiresim("render " + out_.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("results.json: cannot be read"), std::string::npos) << r.out;
}

// A waypoint 1e308 s away used to make the step times overflow to infinity and the run write
// "time": null, which its own render refused. The loader now rejects it at its key, before
// anything is solved or written (a non-finite step result still fails the run: see
// tests/sim/step_finiteness_test.cc).
TEST_F(RenderCommand, AWaypointTimeThatWouldOverflowIsRejectedBeforeTheRun) {
  const fs::path far = dir_ / "far.yaml";
  std::ofstream(far) << replaced(kTwoCableJob, "{time: 2, joints: [45, 200]}",
                                 "{time: 1e308, joints: [45, 200]}");
  const fs::path out = dir_ / "far";
  const CommandRun run = wiresim("run -q --no-render " + far.string() + " -o " + out.string());
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_NE(run.out.find(far.string() + ":"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("trajectory.waypoints[1].time: must be at most"), std::string::npos)
      << run.out;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
