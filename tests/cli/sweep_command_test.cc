// `wiresim sweep` as a user calls it: a small grid against single runs of the same jobs, the
// files it writes, variants that fail without stopping the others, and bad --vary arguments
// (exit 2, the path and what is there named, nothing run or written).
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "support/rope_job.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;

using wiresim::test_support::CommandRun;
using wiresim::test_support::wiresim;

// A rope between two points over a box read from an STL file named relative to the job: it
// runs in a fraction of a second, and its clamp force decides the limit.
const std::string kRope = wiresim::test_support::rope_job(
    10,
    "name: rope on a block\nbodies:\n"
    "  - {name: block, mesh: {file: meshes/block.stl, position: [0.5, 0, -0.5]}}\n");

// A closed cube of half-width 0.1 m, ASCII STL.
std::string cube_stl() {
  const double h = 0.1;
  const double v[8][3] = {{-h, -h, -h}, {-h, -h, h}, {-h, h, -h}, {-h, h, h},
                          {h, -h, -h},  {h, -h, h},  {h, h, -h},  {h, h, h}};
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  std::string out = "solid block\n";
  for (const auto& q : quads) {
    for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, {q[0], q[2], q[3]}}) {
      out += " facet normal 0 0 0\n  outer loop\n";
      for (int i : tri) {
        char line[128];
        std::snprintf(line, sizeof line, "   vertex %g %g %g\n", v[i][0], v[i][1], v[i][2]);
        out += line;
      }
      out += "  endloop\n endfacet\n";
    }
  }
  return out + "endsolid block\n";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class SweepCommand : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_sweep_cli_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "job" / "meshes");
    std::ofstream(dir_ / "job" / "meshes" / "block.stl") << cube_stl();
    job_ = write_job("rope.yaml", kRope);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write_job(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / "job" / name;
    std::ofstream(path) << text;
    return path;
  }
  CommandRun sweep(const std::string& args, const fs::path& out) {
    return wiresim("sweep " + job_.string() + " " + args + " -q --no-render -j 2 -o " +
                   out.string());
  }
  fs::path dir_;
  fs::path job_;
};

// The acceptance check of the issue on a small grid: every number of the sweep's table is the
// single run's report.json.
TEST_F(SweepCommand, TableEqualsTheSingleRuns) {
  const fs::path out = dir_ / "sweep";
  const CommandRun r =
      sweep("--vary 'cables[0].length=1.1,1.3' --vary 'limits.max_clamp_force=7,10'", out);
  ASSERT_EQ(r.exit_code, 1) << r.out;  // the 7 N limit fails
  const nlohmann::json s = read_json(out / "sweep.json");
  EXPECT_EQ(s["schema"], "wiresim.sweep/1");
  EXPECT_EQ(s["mode"], "grid");
  ASSERT_EQ(s["variants"].size(), 4u);
  const char* lengths[] = {"1.1", "1.1", "1.3", "1.3"};
  const char* limits[] = {"7", "10", "7", "10"};
  int passed = 0;
  for (size_t k = 0; k < 4; ++k) {
    const nlohmann::json& v = s["variants"][k];
    EXPECT_EQ(v["id"], "v00" + std::to_string(k));
    EXPECT_EQ(v["values"]["cables[0].length"], std::stod(lengths[k]));
    EXPECT_EQ(v["values"]["limits.max_clamp_force"], std::stod(limits[k]));
    // The same job written by hand next to the original, run on its own.
    std::string text =
        replaced(kRope, "    length: 1.2\n", std::string("    length: ") + lengths[k] + "\n");
    text =
        replaced(text, "max_clamp_force: 10}", std::string("max_clamp_force: ") + limits[k] + "}");
    const fs::path single_job = write_job("single" + std::to_string(k) + ".yaml", text);
    const fs::path single_out = dir_ / ("single" + std::to_string(k));
    const CommandRun single =
        wiresim("run -q --no-render " + single_job.string() + " -o " + single_out.string());
    EXPECT_EQ(v["exit_code"], single.exit_code) << single.out;
    const nlohmann::json report = read_json(single_out / "report.json");
    ASSERT_EQ(v["checks"].size(), report["checks"].size());
    for (size_t c = 0; c < report["checks"].size(); ++c) {
      for (const char* key : {"cable", "limit", "unit", "limit_value", "worst_value", "margin",
                              "status", "step", "time", "s", "where"}) {
        EXPECT_EQ(v["checks"][c][key], report["checks"][c][key]) << v["id"] << " " << key;
      }
    }
    if (v["verdict"] == "passed") ++passed;
    EXPECT_EQ(v["verdict"], single.exit_code == 0 ? "passed" : "limit_violated");
    // Each variant is a complete job and its run a complete output with the log.
    EXPECT_TRUE(fs::exists(out / "variants" / ("v00" + std::to_string(k) + ".yaml")));
    EXPECT_TRUE(fs::exists(out / "runs" / v["id"].get<std::string>() / "report.html"));
    EXPECT_TRUE(fs::exists(out / "runs" / v["id"].get<std::string>() / "log.txt"));
  }
  EXPECT_EQ(passed, 2);
  EXPECT_EQ(s["counts"]["passed"], 2);
  EXPECT_EQ(s["counts"]["limit_violated"], 2);
  // The other documents hold the same variants.
  const std::string csv = read_text(out / "sweep.csv");
  EXPECT_EQ(count(csv, "\n"), 5u) << csv;
  EXPECT_EQ(csv.rfind("id,cables[0].length,limits.max_clamp_force,exit_code,verdict,worst_margin,"
                      "worst_check,rope.max_clamp_force.status,rope.max_clamp_force.worst,"
                      "rope.max_clamp_force.margin\n",
                      0),
            0u)
      << csv;
  const std::string junit = read_text(out / "junit.xml");
  EXPECT_EQ(count(junit, "<testcase "), 8u);  // per variant: its run and its one limit
  EXPECT_EQ(count(junit, "<failure "), 2u);
  const std::string html = read_text(out / "index.html");
  EXPECT_EQ(count(html, "<svg "), 1u);          // the heat map of the two keys
  EXPECT_EQ(count(html, "<a href=\"#v0"), 4u);  // one cell per variant
  EXPECT_EQ(count(html, "<tr id=\"v0"), 4u);
  EXPECT_NE(html.find("<a href=\"runs/v000/report.html\">v000</a>"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / ".wiresim-output"));
  // No staging folder is left next to the output.
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".sweep.tmp"), std::string::npos);
  }
}

// Variants name the job's files by absolute paths and run from any folder.
TEST_F(SweepCommand, VariantsRunOnTheirOwn) {
  const fs::path out = dir_ / "sweep";
  ASSERT_EQ(sweep("--vary 'cables[0].attachments[name=b].position[0]=0.9,1.0'", out).exit_code, 0);
  const std::string variant = read_text(out / "variants" / "v000.yaml");
  EXPECT_NE(variant.find("file: " + fs::canonical(dir_ / "job" / "meshes" / "block.stl").string()),
            std::string::npos)
      << variant;
  EXPECT_NE(variant.find("#   cables[0].attachments[1].position[0] = 0.9 (job: 1)"),
            std::string::npos);
  const fs::path elsewhere = dir_ / "elsewhere";
  fs::create_directories(elsewhere);
  fs::copy_file(out / "variants" / "v001.yaml", elsewhere / "v001.yaml");
  const CommandRun alone =
      wiresim("run -q --no-render --allow-outside " + (elsewhere / "v001.yaml").string() + " -o " +
              (dir_ / "alone").string());
  EXPECT_EQ(alone.exit_code, 0) << alone.out;
  EXPECT_EQ(read_json(dir_ / "alone" / "report.json")["checks"],
            read_json(out / "runs" / "v001" / "report.json")["checks"]);
}

// An invalid variant is reported in its row, the others run; the sweep exits 1.
TEST_F(SweepCommand, AnInvalidVariantDoesNotStopTheOthers) {
  const fs::path out = dir_ / "sweep";
  const CommandRun r = sweep("--vary 'cables[0].elements=0,16,8'", out);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  const nlohmann::json s = read_json(out / "sweep.json");
  ASSERT_EQ(s["variants"].size(), 3u);
  EXPECT_EQ(s["variants"][0]["verdict"], "invalid");
  EXPECT_EQ(s["variants"][0]["exit_code"], 2);
  EXPECT_NE(s["variants"][0]["message"].get<std::string>().find("cables[0].elements"),
            std::string::npos)
      << s["variants"][0]["message"];
  EXPECT_EQ(s["variants"][1]["verdict"], "passed");
  EXPECT_EQ(s["variants"][2]["verdict"], "passed");
  EXPECT_TRUE(fs::exists(out / "runs" / "v000" / "log.txt"));
  EXPECT_NE(read_text(out / "index.html").find("invalid job"), std::string::npos);
  EXPECT_NE(read_text(out / "junit.xml").find("<error message=\"invalid job (exit 2)"),
            std::string::npos);
}

// A varied file name obeys the job folder's rule: outside it, the variant is invalid.
TEST_F(SweepCommand, AVariedFileNameMustStayInTheJobsFolder) {
  std::ofstream(dir_ / "outside.stl") << cube_stl();
  const fs::path out = dir_ / "sweep";
  const CommandRun r = sweep("--vary 'bodies[0].mesh.file=meshes/block.stl,../outside.stl'", out);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  const nlohmann::json s = read_json(out / "sweep.json");
  EXPECT_EQ(s["variants"][0]["verdict"], "passed");
  EXPECT_EQ(s["variants"][1]["verdict"], "invalid");
  EXPECT_NE(s["variants"][1]["message"].get<std::string>().find("lies outside the job file's "
                                                                "folder"),
            std::string::npos)
      << s["variants"][1]["message"];
  EXPECT_FALSE(fs::exists(out / "runs" / "v001" / "report.json"));  // never run
}

struct BadVary {
  const char* args;
  std::vector<const char*> message;  // pieces the message must have
};

TEST_F(SweepCommand, BadVaryExitsTwoNamesThePathAndRunsNothing) {
  const std::vector<BadVary> cases = {
      // unknown path
      {"--vary 'cables[0].lenght=1,2'",
       {"rope.yaml:5:5: cables[0]: --vary cables[0].lenght: cables[0] has no key 'lenght' (did "
        "you mean 'length'?); its keys are 'name', 'length', 'radius'"}},
      {"--vary 'cables[0].attachments[name=c].s=1'",
       {"cables[0].attachments has no item with name 'c'; its items' names are 'a', 'b'"}},
      // wrong type
      {"--vary 'cables[0].length=1.1,long'",
       {"rope.yaml:6:13: cables[0].length: --vary cables[0].length: cables[0].length is the "
        "number 1.2, so its values must be numbers; 'long' is not a number"}},
      {"--vary 'cables[0].attachments[0].position=1,2'",
       {"cables[0].attachments[0].position is a list of 3 items [0, 0, 0]; --vary sets one "
        "value"}},
      {"--vary 'cables[0].name=1:2:3'",
       {"a range needs a number, but cables[0].name is the text "
        "'rope'"}},
      // empty range
      {"--vary 'cables[0].length=1.1:1.3:0'",
       {"--vary cables[0].length: the range '1.1:1.3:0' is empty"}},
      {"--vary 'cables[0].length='", {"--vary cables[0].length: no values after '='"}},
      // a path into a list that is too short
      {"--vary 'cables[1].length=1,2'",
       {"rope.yaml:5:3: cables: --vary cables[1].length: cables has 1 item, cables[0] (named "
        "'rope'); there is no cables[1]"}},
      {"--vary 'cables[0].attachments[0].position[3]=1'",
       {"cables[0].attachments[0].position has 3 items, cables[0].attachments[0].position[0] to "
        "cables[0].attachments[0].position[2]; there is no "
        "cables[0].attachments[0].position[3]"}},
      // the grid itself
      {"--zip --vary 'cables[0].length=1.1,1.3' --vary 'limits.max_clamp_force=7'",
       {"--zip pairs the values, but --vary cables[0].length has 2 and --vary "
        "limits.max_clamp_force has 1"}},
      {"--vary 'cables[0].length=1' --vary 'cables[0].length=2'", {"give each key once"}},
      {"--vary 'cables[0.length=1'", {"'[' at character 7 has no closing ']'"}},
  };
  for (const BadVary& c : cases) {
    const fs::path out = dir_ / "bad";
    const CommandRun r = sweep(c.args, out);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out;
    for (const char* piece : c.message) {
      EXPECT_NE(r.out.find(piece), std::string::npos) << c.args << "\n" << r.out;
    }
    EXPECT_NE(r.out.find("nothing was run or written"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  // Every problem at once.
  const CommandRun both =
      sweep("--vary 'cables[0].lenght=1' --vary 'cables[2].length=1'", dir_ / "bad");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.out.find("no key 'lenght'"), std::string::npos) << both.out;
  EXPECT_NE(both.out.find("there is no cables[2]"), std::string::npos) << both.out;
  // A bad job is bad input too, and so is a sweep without --vary.
  EXPECT_EQ(wiresim("sweep " + write_job("broken.yaml", "cables: 3\n").string() +
                    " --vary 'cables[0].length=1' -o " + (dir_ / "bad").string())
                .exit_code,
            2);
  EXPECT_EQ(wiresim("sweep " + job_.string() + " -o " + (dir_ / "bad").string()).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

// The output is replaced only when wiresim wrote it, as for `run`.
TEST_F(SweepCommand, ForeignOutputFolderIsNotReplaced) {
  fs::create_directories(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "notes.txt") << "keep";
  const CommandRun r = sweep("--vary 'cables[0].length=1.1'", dir_ / "mine");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(read_text(dir_ / "mine" / "notes.txt"), "keep");
  // A finished sweep may be replaced by the next one.
  ASSERT_EQ(sweep("--vary 'cables[0].length=1.1'", dir_ / "s").exit_code, 0);
  ASSERT_EQ(sweep("--vary 'cables[0].length=1.2,1.3'", dir_ / "s").exit_code, 0);
  EXPECT_EQ(read_json(dir_ / "s" / "sweep.json")["variants"].size(), 2u);
}

}  // namespace
