// read_results() on a real run's file corrupted one way at a time: every kind of problem is
// refused with a ResultsError that names the JSON location of the offending value.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "job/load_job.h"
#include "sim/results_json.h"
#include "sim/run.h"
#include "support/two_cable_job.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test_support::kTwoCableJob;
using test_support::replaced;

class ReadResults : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Job job = parse_job(kTwoCableJob, "two.yaml");
    run_ = new RunResult(run_job(job));
    text_ = new std::string(results_json(job, *run_));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete text_;
  }
  void SetUp() override {
    path_ =
        fs::temp_directory_path() / ("wiresim_read_results_" + std::to_string(getpid()) + ".json");
  }
  void TearDown() override { fs::remove(path_); }

  static json doc() { return json::parse(*text_); }
  // The first step with contact on the tether (cable 1).
  static size_t contact_step() {
    for (size_t k = 0; k < run_->steps.size(); ++k) {
      if (!run_->steps[k].cables[1].contact.empty()) return k;
    }
    throw std::logic_error("no contact in the fixture");
  }

  void write(const std::string& text) const { std::ofstream(path_, std::ios::binary) << text; }
  // The error read_results() throws for `text`, or nullopt when it reads the file.
  std::optional<ResultsError> error_for(const std::string& text) const {
    write(text);
    try {
      (void)read_results(path_);
    } catch (const ResultsError& e) {
      return e;
    }
    return std::nullopt;
  }
  // Corrupts a copy of the valid document and expects `location` and a problem containing
  // `problem`; what() names the file, the location and the problem.
  void expect_error(const std::function<void(json&)>& corrupt, const std::string& location,
                    const std::string& problem) const {
    json j = doc();
    corrupt(j);
    const std::optional<ResultsError> e = error_for(j.dump());
    ASSERT_TRUE(e.has_value()) << "accepted; expected " << location << ": " << problem;
    EXPECT_EQ(e->location(), location) << e->what();
    EXPECT_NE(e->problem().find(problem), std::string::npos) << e->what();
    EXPECT_EQ(std::string(e->what()),
              path_.string() + ": " + (location.empty() ? "" : location + ": ") + e->problem());
  }

  static RunResult* run_;
  static std::string* text_;
  fs::path path_;
};

RunResult* ReadResults::run_ = nullptr;
std::string* ReadResults::text_ = nullptr;

TEST_F(ReadResults, TheRunsOwnFileReadsBackExactly) {
  write(*text_);
  const ResultsFile file = read_results(path_);
  EXPECT_EQ(file.path, path_);
  EXPECT_EQ(file.job_name, "two cables on an arm");
  EXPECT_EQ(file.job_path, "two.yaml");
  EXPECT_TRUE(file.angles_in_degrees);
  ASSERT_EQ(file.cables.size(), 2u);
  EXPECT_EQ(file.cables[1].name, "tether");
  EXPECT_EQ(file.cables[1].elements, 10);
  EXPECT_EQ(file.cables[1].node_s_m.size(), 11u);
  EXPECT_EQ(file.cables[1].node_s_m.back(), 1.0);
  ASSERT_EQ(file.cables[1].attachments.size(), 3u);
  EXPECT_EQ(file.cables[1].attachments[1].name, "b");
  EXPECT_EQ(file.cables[1].attachments[1].s_m, 0.6);
  EXPECT_FALSE(file.cables[1].attachments[1].clamp);
  EXPECT_TRUE(file.cables[1].attachments[2].clamp);
  EXPECT_EQ(file.cables[0].attachments[0].link, 1);
  ASSERT_EQ(file.run.steps.size(), run_->steps.size());
  EXPECT_EQ(file.run.summary.steps, run_->summary.steps);
  EXPECT_EQ(file.run.summary.motion_steps, run_->summary.motion_steps);
  for (size_t k = 0; k < run_->steps.size(); ++k) {
    const StepResult& a = run_->steps[k];
    const StepResult& b = file.run.steps[k];
    EXPECT_EQ(a.time_s, b.time_s);
    EXPECT_EQ(a.phase, b.phase);
    EXPECT_EQ(a.joints, b.joints);
    for (size_t c = 0; c < 2; ++c) {
      EXPECT_EQ(a.cables[c].nodes_W, b.cables[c].nodes_W);
      EXPECT_EQ(a.cables[c].tangents_W, b.cables[c].tangents_W);
      ASSERT_EQ(a.cables[c].contact.size(), b.cables[c].contact.size());
      for (size_t i = 0; i < a.cables[c].contact.size(); ++i) {
        EXPECT_EQ(a.cables[c].contact[i].line_force_N_m, b.cables[c].contact[i].line_force_N_m);
        EXPECT_EQ(a.cables[c].contact[i].body, b.cables[c].contact[i].body);
      }
      ASSERT_EQ(a.cables[c].sections.size(), b.cables[c].sections.size());
      for (size_t i = 0; i < a.cables[c].sections.size(); ++i) {
        EXPECT_EQ(a.cables[c].sections[i].stress_max_Pa, b.cables[c].sections[i].stress_max_Pa);
        EXPECT_EQ(a.cables[c].sections[i].bend_radius_m, b.cables[c].sections[i].bend_radius_m);
      }
      EXPECT_EQ(a.cables[c].reactions.size(), b.cables[c].reactions.size());
    }
  }
  EXPECT_GT(file.run.steps[contact_step()].cables[1].contact.size(), 0u);
}

TEST_F(ReadResults, NullIsAStraightSectionsBendRadiusAndOptionalKeysMayBeAbsent) {
  json j = doc();
  j["steps"][3]["cables"][0]["sections"][5]["bend_radius"] = nullptr;
  j["steps"][3].erase("snap_throughs");
  j["steps"][3].erase("progress");
  j["summary"].erase("unstable_steps");
  j.erase("embedded_attachments");
  write(j.dump());
  const ResultsFile file = read_results(path_);
  EXPECT_EQ(file.run.steps[3].cables[0].sections[5].bend_radius_m,
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(file.run.steps[3].phase_progress, 1.0);
}

TEST_F(ReadResults, AMissingFileIsNamed) {
  fs::remove(path_);
  try {
    (void)read_results(path_);
    FAIL() << "read a missing file";
  } catch (const ResultsError& e) {
    EXPECT_EQ(e.file(), path_);
    EXPECT_EQ(e.location(), "");
    EXPECT_NE(e.problem().find("cannot be read"), std::string::npos) << e.what();
  }
}

// A sparse file: 5 GiB long without using the disk; refused from its size alone.
TEST_F(ReadResults, AFileTooLargeIsRefusedBeforeItIsRead) {
  write("{}");
  fs::resize_file(path_, kMaxResultsFileBytes + 1);
  try {
    (void)read_results(path_);
    FAIL() << "read a 4 GiB file";
  } catch (const ResultsError& e) {
    EXPECT_NE(e.problem().find("more than the 4294967296 a results file may have"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ReadResults, TruncatedJsonNamesLineAndColumn) {
  // Cut in the middle of the third step's line: the input ends in column 200 of it.
  const size_t third = text_->find("\n{\"index\":2,");
  ASSERT_NE(third, std::string::npos);
  const std::optional<ResultsError> e = error_for(text_->substr(0, third + 200));
  ASSERT_TRUE(e.has_value());
  int line = 1;
  for (size_t i = 0; i < third + 1; ++i) line += (*text_)[i] == '\n' ? 1 : 0;
  EXPECT_EQ(e->line(), line) << e->what();
  EXPECT_EQ(e->column(), 200) << e->what();
  EXPECT_NE(e->problem().find("not valid JSON"), std::string::npos) << e->what();
  EXPECT_NE(
      std::string(e->what()).find(fmt::format("{}:{}:200: not valid JSON", path_.string(), line)),
      std::string::npos)
      << e->what();
  EXPECT_TRUE(error_for("").has_value());
}

TEST_F(ReadResults, NanLiteralsAndNumbersBeyondDoubleAreNotJson) {
  const std::string text = replaced(*text_, "\"solve_seconds\":", "\"solve_seconds\":1e400,\"x\":");
  const std::optional<ResultsError> e = error_for(text);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->line(), 4) << e->what();  // the summary's line
  EXPECT_NE(e->problem().find("number overflow parsing '1e400'"), std::string::npos) << e->what();
  const std::optional<ResultsError> nan =
      error_for(replaced(*text_, "\"solve_seconds\":", "\"solve_seconds\":NaN,\"x\":"));
  ASSERT_TRUE(nan.has_value());
  EXPECT_EQ(nan->line(), 4) << nan->what();
}

TEST_F(ReadResults, TheSchemaAndItsVersion) {
  expect_error([](json& j) { j = json::array(); }, "", "expected an object, found an array of 0");
  expect_error([](json& j) { j.erase("schema"); }, "schema", "is missing");
  expect_error([](json& j) { j["schema"] = "wiresim.report/1"; }, "schema",
               "not a wiresim results file");
  expect_error([](json& j) { j["schema"] = "wiresim.results/3"; }, "schema",
               "version 3 of the results format is not supported");
  expect_error([](json& j) { j["job"]["angle_unit"] = "grad"; }, "job.angle_unit",
               "expected \"deg\" or \"rad\", found \"grad\"");
  expect_error([](json& j) { j["job"].erase("path"); }, "job.path", "is missing");
}

TEST_F(ReadResults, TheSummary) {
  expect_error([](json& j) { j["summary"]["status"] = "maybe"; }, "summary.status",
               "expected \"ok\" or \"failed\"");
  expect_error([](json& j) { j["summary"]["status"] = "failed"; }, "summary.failure", "is missing");
  expect_error([](json& j) { j["summary"]["steps"] = 1000; }, "summary.steps",
               "1000, but \"steps\" holds 17");
  expect_error([](json& j) { j["summary"]["motion_steps"] = 9; }, "summary.motion_steps",
               "9, but \"steps\" holds 8 motion steps");
  expect_error([](json& j) { j["summary"]["cutbacks"] = -1; }, "summary.cutbacks",
               "expected an integer from 0 to 2147483647, found -1");
  expect_error([](json& j) { j["summary"]["solve_seconds"] = "fast"; }, "summary.solve_seconds",
               "expected a number, found \"fast\"");
  // Integers out of int range are errors, never a wrapped value (4294967296 used to read as 0)
  // or undefined behaviour in the cast (1e300); found by fuzzing.
  expect_error([](json& j) { j["summary"]["cutbacks"] = 4294967296; }, "summary.cutbacks",
               "expected an integer from 0 to 2147483647, found 4294967296");
  expect_error([](json& j) { j["summary"]["cutbacks"] = 1e300; }, "summary.cutbacks",
               "expected an integer, found 1e+300");
  expect_error([](json& j) { j["summary"]["cutbacks"] = 2.5; }, "summary.cutbacks",
               "expected an integer, found 2.5");
}

TEST_F(ReadResults, CableRecords) {
  expect_error([](json& j) { j["cables"] = json::array(); }, "cables",
               "expected at least one cable");
  expect_error([](json& j) { j["cables"][1]["name"] = "hose"; }, "cables[1].name",
               "\"hose\" names two cables");
  expect_error([](json& j) { j["cables"][0]["radius"] = 0; }, "cables[0].radius",
               "expected a radius > 0, found 0");
  // Absurd counts are refused before anything is sized from them.
  expect_error([](json& j) { j["cables"][0]["elements"] = 1000000000; }, "cables[0].elements",
               "expected an integer from 1 to 100000, found 1000000000");
  expect_error([](json& j) { j["cables"][0]["elements"] = 18446744073709551615u; },
               "cables[0].elements", "found 18446744073709551615");
  expect_error([](json& j) { j["cables"][0]["elements"] = 1e20; }, "cables[0].elements",
               "expected an integer, found 1e+20");
  expect_error([](json& j) { j["cables"][0]["elements"] = 8.0; }, "cables[0].elements",
               "expected an integer, found 8.0");
  expect_error([](json& j) { j["cables"][0]["elements"] = 0; }, "cables[0].elements",
               "expected an integer from 1 to 100000, found 0");
  expect_error([](json& j) { j["cables"][0]["elements"] = 9; }, "cables[0].node_s",
               "expected 10 entries (elements + 1), found 9");
  expect_error([](json& j) { j["cables"][1]["node_s"][4] = 0.1; }, "cables[1].node_s[4]",
               "0.1 m is not after the previous node's 0.3 m");
  expect_error([](json& j) { j["cables"][1]["node_s"][10] = 1.1; }, "cables[1].node_s[10]",
               "the last node is at 1.1 m, not at the cable's end (1 m)");
  expect_error([](json& j) { j["cables"][1]["attachments"][1]["s"] = 2.0; },
               "cables[1].attachments[1].s", "an arc length on the cable");
  // A node at every attachment (the tether's nodes are 0.1 m apart), in increasing s.
  expect_error([](json& j) { j["cables"][1]["attachments"][1]["s"] = 0.65; },
               "cables[1].attachments[1].s", "0.65 m is not the arc length of a node");
  expect_error([](json& j) { j["cables"][1]["attachments"][1]["s"] = 0.0; },
               "cables[1].attachments[1].s", "0 m is not after the previous attachment's 0 m");
  expect_error([](json& j) { j["cables"][1]["attachments"] = json::array(); },
               "cables[1].attachments", "expected at least one attachment");
  expect_error([](json& j) { j["cables"][1]["attachments"][1]["link"] = -2; },
               "cables[1].attachments[1].link", "expected an integer from -1 to");
  expect_error([](json& j) { j["cables"][1]["attachments"][1]["clamp"] = 1; },
               "cables[1].attachments[1].clamp", "expected true or false, found 1");
}

TEST_F(ReadResults, EmbeddedAttachmentsNameTheirCableAndAttachment) {
  const auto entry = [](const std::string& cable, const std::string& attachment) {
    return json{{"cable", cable},
                {"attachment", attachment},
                {"body", "ball"},
                {"clearance", -0.01},
                {"time", 0.5}};
  };
  json good = doc();
  good["embedded_attachments"].push_back(entry("tether", "b"));
  write(good.dump());
  EXPECT_EQ(read_results(path_).run.embedded_attachments.at(0).attachment, "b");
  expect_error([&](json& j) { j["embedded_attachments"].push_back(entry("rope", "b")); },
               "embedded_attachments[0].cable", "names no cable in \"cables\": \"rope\"");
  expect_error([&](json& j) { j["embedded_attachments"].push_back(entry("hose", "b")); },
               "embedded_attachments[0].attachment", "names no attachment of cable 'hose'");
  expect_error(
      [&](json& j) {
        j["embedded_attachments"].push_back(entry("hose", "pin"));
        j["embedded_attachments"][0]["time"] = nullptr;
      },
      "embedded_attachments[0].time", "expected a number, found null");
}

TEST_F(ReadResults, StepOrderPhasesAndTimes) {
  expect_error([](json& j) { j["steps"][6]["index"] = 5; }, "steps[6].index",
               "expected 6 (steps are numbered 0, 1, 2, ... in order), found 5");
  expect_error([](json& j) { j["steps"][0]["index"] = -1; }, "steps[0].index",
               "expected an integer from 0 to 2147483647, found -1");
  expect_error([](json& j) { j["steps"][4]["phase"] = "flight"; }, "steps[4].phase",
               "expected \"weight\", \"init\" or \"motion\", found \"flight\"");
  expect_error([](json& j) { j["steps"][0]["phase"] = "init"; }, "steps[1].phase",
               "\"weight\" after \"init\": the phases run weight, init, motion");
  expect_error([](json& j) { j["steps"][12]["time"] = j["steps"][11]["time"]; }, "steps[12].time",
               "is not after the previous motion step's");
  expect_error([](json& j) { j["steps"][5]["time"] = nullptr; }, "steps[5].time",
               "expected a number, found null");
  expect_error([](json& j) { j["steps"][3]["progress"] = 1.5; }, "steps[3].progress",
               "expected a fraction 0 to 1, found 1.5");
  expect_error([](json& j) { j["steps"][9]["joints"].push_back(0.0); }, "steps[9].joints",
               "expected 2 entries (as many as the step before), found 3");
  expect_error([](json& j) { j["steps"][9]["joints"][1] = "90"; }, "steps[9].joints[1]",
               "expected a number, found \"90\"");
  expect_error([](json& j) { j["steps"][2]["iterations"] = 3.5; }, "steps[2].iterations",
               "expected an integer, found 3.5");
  expect_error([](json& j) { j["steps"][2] = json::array(); }, "steps[2]",
               "expected an object, found an array of 0");
}

TEST_F(ReadResults, EveryStepHoldsOneEntryPerCable) {
  expect_error([](json& j) { j["steps"][7]["cables"].push_back(j["steps"][7]["cables"][0]); },
               "steps[7].cables", "expected 2 entries (one per cable in \"cables\"), found 3");
  expect_error([](json& j) { j["steps"][7]["cables"].erase(1); }, "steps[7].cables",
               "expected 2 entries (one per cable in \"cables\"), found 1");
  expect_error([](json& j) { j["steps"][7].erase("cables"); }, "steps[7].cables", "is missing");
}

TEST_F(ReadResults, NodesAndTangentsOnePerNode) {
  expect_error([](json& j) { j["steps"][4]["cables"][0]["nodes"] = json::array(); },
               "steps[4].cables[0].nodes",
               "expected 9 entries (one per node of cable 'hose': elements + 1), found 0");
  expect_error([](json& j) { j["steps"][4]["cables"][1]["tangents"].erase(3); },
               "steps[4].cables[1].tangents",
               "expected 11 entries (one per node of cable 'tether': elements + 1), found 10");
  expect_error(
      [](json& j) {
        j["steps"][4]["cables"][0]["tangents"][3] = {1.0, 0.0};
      },
      "steps[4].cables[0].tangents[3]", "expected 3 entries (x, y, z), found 2");
  expect_error([](json& j) { j["steps"][12]["cables"][0]["nodes"][3][1] = nullptr; },
               "steps[12].cables[0].nodes[3][1]", "expected a number, found null");
  expect_error([](json& j) { j["steps"][5]["cables"][1]["nodes"][2][1] = "0.5"; },
               "steps[5].cables[1].nodes[2][1]", "expected a number, found \"0.5\"");
  expect_error([](json& j) { j["steps"][5]["cables"][1]["nodes"][2] = 0.5; },
               "steps[5].cables[1].nodes[2]", "expected an array, found 0.5");
  expect_error([](json& j) { j["steps"][5]["cables"][1].erase("tangents"); },
               "steps[5].cables[1].tangents", "is missing (a required key)");
}

TEST_F(ReadResults, ReactionsOnePerAttachmentInOrder) {
  expect_error([](json& j) { j["steps"][8]["cables"][1]["reactions"].erase(2); },
               "steps[8].cables[1].reactions",
               "expected 3 entries (one per attachment of cable 'tether'), found 2");
  expect_error([](json& j) { j["steps"][8]["cables"][1]["reactions"][1]["attachment"] = "c"; },
               "steps[8].cables[1].reactions[1].attachment",
               "expected \"b\" (the cable's attachments in order), found \"c\"");
  expect_error([](json& j) { j["steps"][8]["cables"][1]["reactions"][2]["force"][0] = true; },
               "steps[8].cables[1].reactions[2].force[0]", "expected a number, found true");
}

TEST_F(ReadResults, ContactIndicesWithinTheirRanges) {
  const size_t k = contact_step();
  const std::string at = fmt::format("steps[{}].cables[1].contact[0]", k);
  const auto contact = [k](json& j) -> json& { return j["steps"][k]["cables"][1]["contact"][0]; };
  expect_error([&](json& j) { contact(j)["element"] = 10; }, at + ".element",
               "expected an integer from 0 to 9, found 10");
  expect_error([&](json& j) { contact(j)["element"] = -1; }, at + ".element",
               "expected an integer from 0 to 9, found -1");
  expect_error([&](json& j) { contact(j)["gauss_point"] = 12; }, at + ".gauss_point",
               "expected an integer from 0 to 11, found 12");
  expect_error([&](json& j) { contact(j)["gauss_point"] = -3; }, at + ".gauss_point",
               "expected an integer from 0 to 11, found -3");
  expect_error([&](json& j) { contact(j)["s"] = 0.95; }, at + ".s", "is outside its element");
  expect_error([&](json& j) { contact(j)["line_force"] = -1.0; }, at + ".line_force",
               "expected a line force >= 0, found -1");
  expect_error([&](json& j) { contact(j)["body"] = ""; }, at + ".body",
               "expected a name, found an empty string");
  expect_error([&](json& j) { contact(j)["normal"] = "up"; }, at + ".normal",
               "expected an array, found \"up\"");
  expect_error(
      [k](json& j) {
        json& points = j["steps"][k]["cables"][1]["contact"];
        for (int i = 0; i < 200; ++i) points.push_back(points[0]);
      },
      fmt::format("steps[{}].cables[1].contact", k), "more than 10 elements can have (12 each)");
}

TEST_F(ReadResults, SectionsFourPerElementPlusOne) {
  expect_error([](json& j) { j["steps"][10]["cables"][0]["sections"].erase(0); },
               "steps[10].cables[0].sections",
               "expected 33 entries (4 per element of cable 'hose' + 1), found 32");
  expect_error([](json& j) { j["steps"][10]["cables"][0]["sections"][7]["stress_max"] = nullptr; },
               "steps[10].cables[0].sections[7].stress_max", "expected a number, found null");
  expect_error([](json& j) { j["steps"][10]["cables"][0]["sections"][7]["bend_radius"] = -1; },
               "steps[10].cables[0].sections[7].bend_radius",
               "expected a positive radius or null, found -1");
  expect_error([](json& j) { j["steps"][10]["cables"][0]["sections"][7].erase("curvature"); },
               "steps[10].cables[0].sections[7].curvature", "is missing");
  expect_error([](json& j) { j["steps"][10]["cables"][0]["negative_eigenvalues"] = -2; },
               "steps[10].cables[0].negative_eigenvalues",
               "expected an integer from -1 to 2147483647");
}

}  // namespace
}  // namespace wiresim
