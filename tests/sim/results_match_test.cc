// check_results_match_job(): a job edited after its run no longer belongs to the results, and
// the check names what differs instead of letting the renderer read the results on the new
// job's meshes.
#include "sim/results_match.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "job/load_job.h"
#include "sim/run.h"
#include "support/two_cable_job.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;
using test_support::kTwoCableJob;
using test_support::replaced;

class ResultsMatch : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path path =
        fs::temp_directory_path() / ("wiresim_results_match_" + std::to_string(getpid()) + ".json");
    const Job job = parse_job(kTwoCableJob, "two.yaml");
    std::ofstream(path) << results_json(job, run_job(job));
    results_ = new ResultsFile(read_results(path));
    fs::remove(path);
  }
  static void TearDownTestSuite() { delete results_; }

  // The location check_results_match_job() names for the job `yaml`, and its message.
  static void expect_mismatch(const std::string& yaml, const std::string& location,
                              const std::string& what) {
    const Job edited = parse_job(yaml, "edited.yaml");
    try {
      check_results_match_job(*results_, edited);
      ADD_FAILURE() << "accepted; expected " << location << ": " << what;
    } catch (const ResultsError& e) {
      EXPECT_EQ(e.location(), location) << e.what();
      EXPECT_NE(e.problem().find(what), std::string::npos) << e.what();
      EXPECT_NE(e.problem().find("the job edited.yaml no longer matches these results"),
                std::string::npos)
          << e.what();
      EXPECT_EQ(e.file(), results_->path);
    }
  }

  static ResultsFile* results_;
};

ResultsFile* ResultsMatch::results_ = nullptr;

TEST_F(ResultsMatch, TheJobOfTheRunMatches) {
  EXPECT_NO_THROW(check_results_match_job(*results_, parse_job(kTwoCableJob, "two.yaml")));
  // What the results do not depend on may change: the render settings, a limit.
  EXPECT_NO_THROW(check_results_match_job(
      *results_, parse_job(replaced(kTwoCableJob, "every: 4", "every: 2"), "two.yaml")));
}

TEST_F(ResultsMatch, CablesAddedRemovedRenamedOrRemeshed) {
  const std::string job = kTwoCableJob;
  const size_t tether = job.find("  - name: tether");
  const size_t solver = job.find("solver:");
  const std::string tether_text = job.substr(tether, solver - tether);
  // A third cable (a copy of the tether under another name).
  expect_mismatch(replaced(job, tether_text,
                           tether_text + replaced(tether_text, "name: tether", "name: spare")),
                  "cables", "2 cable(s) in the results, 3 in the job");
  // The tether removed.
  expect_mismatch(replaced(job, tether_text, ""), "cables",
                  "2 cable(s) in the results, 1 in the job");
  expect_mismatch(replaced(job, "name: tether", "name: line"), "cables[1].name",
                  "cable 'tether' in the results, 'line' in the job");
  expect_mismatch(replaced(job, "    elements: 8\n", "    elements: 12\n"), "cables[0].elements",
                  "8 elements of cable 'hose' in the results, 12 in the job");
  expect_mismatch(replaced(job, "    radius: 5\n", "    radius: 6\n"), "cables[1].radius",
                  "radius of cable 'tether' 0.005 m in the results, 0.006 m in the job");
  expect_mismatch(replaced(job, "    length: 1000\n", "    length: 1100\n"), "cables[1].length",
                  "length of cable 'tether' 1 m in the results, 1.1 m in the job");
}

TEST_F(ResultsMatch, Attachments) {
  const std::string job = kTwoCableJob;
  expect_mismatch(replaced(job, "{name: b, s: 600,", "{name: b, s: 500,"),
                  "cables[1].attachments[1].s",
                  "attachment 'b' of cable 'tether' at s = 0.6 m in the results, 0.5 m");
  expect_mismatch(replaced(job, "{name: b, s: 600,", "{name: mid, s: 600,"),
                  "cables[1].attachments[1].name",
                  "attachment 'b' of cable 'tether' in the results, 'mid' in the job");
  expect_mismatch(replaced(job, "{name: pin, link: 1,", "{name: pin, link: 2,"),
                  "cables[0].attachments[0].link", "on link 1 in the results, 2 in the job");
  expect_mismatch(replaced(job, "position: [1000, 500, 500]}",
                           "position: [1000, 500, 500], tangent: [1, 0, 0]}"),
                  "cables[1].attachments[1].clamp", "is a pin in the results, a clamp in the job");
  expect_mismatch(replaced(job, "      - {name: b, s: 600, position: [1000, 500, 500]}\n", ""),
                  "cables[1].attachments", "3 attachment(s) of cable 'tether' in the results, 2");
}

TEST_F(ResultsMatch, TheRobotAndItsTrajectory) {
  const std::string job = kTwoCableJob;
  // The second waypoint moved: the motion steps' joint values are no longer the job's.
  expect_mismatch(
      replaced(job, "joints: [45, 200]", "joints: [40, 200]"), "steps[9].joints[0]",
      "joint 1 at t = 0.25 s is 1.9335937499999998 in the results, 1.7187499999999998 on "
      "the job's trajectory");
  expect_mismatch(
      replaced(job, "units: {angle: deg, length: mm}", "units: {angle: rad, length: mm}"),
      "job.angle_unit", "joint values in deg in the results, rad in the job");
  const std::string third = "    - {name: J3, d: 100, limits: [-90, 90], max_speed: 90}\n";
  std::string three = replaced(job, "limits: [0, 500]}\n", "limits: [0, 500]}\n" + third);
  three = replaced(three, "joints: [0, 100]", "joints: [0, 100, 0]");
  three = replaced(three, "joints: [45, 200]", "joints: [45, 200, 0]");
  expect_mismatch(three, "steps[0].joints", "2 joint value(s) in the results, 3 joint(s)");
}

TEST_F(ResultsMatch, BodiesTheContactResultsName) {
  const std::string job = kTwoCableJob;
  expect_mismatch(replaced(replaced(job, "{name: ball, sphere:", "{name: globe, sphere:"),
                           "contact: {bodies: [ball]}", "contact: {bodies: [globe]}"),
                  "steps[6].cables[1].contact[0].body",
                  "cable 'tether' touches body 'ball' in the results, which the job has no "
                  "contact with");
  expect_mismatch(
      replaced(job, "    contact: {bodies: [ball]}\n", "    contact: {enabled: false}\n"),
      "steps[6].cables[1].contact[0].body", "touches body 'ball'");
  expect_mismatch(replaced(job, "    contact: {bodies: [ball]}\n",
                           "    contact: {bodies: [ball], gauss_points: 4}\n"),
                  "steps[6].cables[1].contact[0].gauss_point",
                  "Gauss point 5 of cable 'tether', which has 4 per element in the job");
}

}  // namespace
}  // namespace wiresim
