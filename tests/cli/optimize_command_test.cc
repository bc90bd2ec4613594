// `wiresim optimize` as a user calls it: the shortest rope that passes its clamp-force limit,
// found by bisection to within 1 mm in at most 15 runs and checked against a brute-force sweep;
// a 2-variable Nelder–Mead search; bad input (exit 2, the path and what is there named, nothing
// run or written).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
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

// A rope hung between two points 1 m apart: the shorter it is, the harder it pulls on its
// clamps, so the 8 N limit on the clamp force passes from some length on (between 1.12 and
// 1.14 m). One run takes about 0.15 s.
const std::string kRope = wiresim::test_support::rope_job(8);

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

class OptimizeCommand : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_optimize_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "job");
    job_ = dir_ / "job" / "rope.yaml";
    std::ofstream(job_) << kRope;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  fs::path job_;
};

// The shortest passing length of a brute-force sweep: every `count` lengths from lo to hi.
std::optional<double> shortest_passing(const nlohmann::json& sweep) {
  for (const nlohmann::json& v : sweep["variants"]) {
    if (v["verdict"] == "passed") return v["values"]["cables[0].length"].get<double>();
  }
  return std::nullopt;
}

TEST_F(OptimizeCommand, FindsTheShortestPassingLengthToAMillimetreInFifteenRuns) {
  const fs::path out = dir_ / "opt";
  const CommandRun r = wiresim("optimize " + job_.string() +
                               " --vary 'cables[0].length=1.02:1.3' --objective length "
                               "--subject-to all_limits --no-render -q -j 2 -o " +
                               out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json o = read_json(out / "optimize.json");
  EXPECT_EQ(o["schema"], "wiresim.optimize/1");
  EXPECT_EQ(o["method"], "bisection");
  EXPECT_EQ(o["varied"][0]["tolerance"], 0.001);  // 1 mm in the job's metres
  EXPECT_TRUE(o["converged"]);
  EXPECT_TRUE(o["passed"]);
  EXPECT_LE(o["runs"].get<int>(), 15);
  EXPECT_EQ(o["history"].size(), o["runs"].get<size_t>());
  const double best = o["best"]["values"]["cables[0].length"].get<double>();
  EXPECT_EQ(o["best"]["verdict"], "passed");
  // The best variant, its run and its report are written.
  EXPECT_TRUE(fs::exists(out / "best.yaml"));
  EXPECT_TRUE(fs::exists(out / "best" / "report.html"));
  EXPECT_TRUE(fs::exists(out / "optimize.csv"));
  EXPECT_NE(r.out.find("best"), std::string::npos);

  // Brute force: 15 lengths 20 mm apart, then every millimetre of the interval where the
  // verdict changes.
  const fs::path coarse = dir_ / "coarse";
  const CommandRun c =
      wiresim("sweep " + job_.string() +
              " --vary 'cables[0].length=1.02:1.3:15' --no-render -q -j 2 -o " + coarse.string());
  ASSERT_EQ(c.exit_code, 1) << c.out;  // the short ones fail
  const std::optional<double> coarse_best = shortest_passing(read_json(coarse / "sweep.json"));
  ASSERT_TRUE(coarse_best);
  ASSERT_GT(*coarse_best, 1.02);
  const fs::path fine = dir_ / "fine";
  const CommandRun f =
      wiresim("sweep " + job_.string() +
              " --vary 'cables[0].length=" + std::to_string(*coarse_best - 0.02) + ":" +
              std::to_string(*coarse_best) + ":21' --no-render -q -j 2 -o " + fine.string());
  ASSERT_EQ(f.exit_code, 1) << f.out;
  const std::optional<double> fine_best = shortest_passing(read_json(fine / "sweep.json"));
  ASSERT_TRUE(fine_best);
  // The shortest passing length lies in (fine_best - 1 mm, fine_best]; the optimum passes and
  // its neighbour 1 mm shorter fails, so it is within 1 mm of it.
  EXPECT_LE(std::abs(best - *fine_best), 0.001 + 1e-9) << best << " vs " << *fine_best;
  // Every length the search called passing passes in the sweep's order too (monotone).
  for (const nlohmann::json& e : o["history"]) {
    const double x = e["values"]["cables[0].length"].get<double>();
    if (x >= *fine_best + 1e-9) {
      EXPECT_EQ(e["verdict"], "passed") << x;
    }
    if (x <= *fine_best - 0.001 - 1e-9) {
      EXPECT_NE(e["verdict"], "passed") << x;
    }
  }
}

// Two variables: Nelder–Mead in the box of the ranges, deterministic, best passing.
TEST_F(OptimizeCommand, NelderMeadOverTwoVariables) {
  const fs::path out = dir_ / "nm";
  const CommandRun r = wiresim("optimize " + job_.string() +
                               " --vary 'cables[0].length=1.1:1.4' --vary "
                               "'cables[0].attachments[name=b].position[0]=0.9:1.0' "
                               "--objective worst_margin --max-runs 12 --no-render -q -o " +
                               out.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json o = read_json(out / "optimize.json");
  EXPECT_EQ(o["method"], "nelder_mead");
  EXPECT_LE(o["runs"].get<int>(), 12);
  double largest = -1e9;
  for (const nlohmann::json& e : o["history"]) {
    if (e["worst_margin"].is_number()) largest = std::max(largest, e["worst_margin"].get<double>());
  }
  EXPECT_EQ(o["best"]["worst_margin"].get<double>(), largest);  // the best of all it tried
}

struct BadOptimize {
  const char* args;
  const char* message;
};

TEST_F(OptimizeCommand, BadInputExitsTwoNamesThePathAndRunsNothing) {
  const std::vector<BadOptimize> cases = {
      {"--vary 'cables[0].lenght=1:2' --objective length",
       "cables[0]: --vary cables[0].lenght: cables[0] has no key 'lenght' (did you mean "
       "'length'?)"},
      {"--vary 'cables[0].name=1:2' --objective length",
       "--vary cables[0].name: optimize varies a number, but cables[0].name is the text 'rope'"},
      {"--vary 'cables[0].length=1.3:1.1' --objective length",
       "--vary cables[0].length: the range 1.3:1.1 is empty: MIN must be less than MAX "
       "(cables[0].length is 1.2 in the job)"},
      {"--vary 'cables[0].length=1.1:1.1' --objective length", "the range 1.1:1.1 is empty"},
      {"--vary 'cables[0].length=1.1' --objective length",
       "--vary cables[0].length: '1.1' is not a range MIN:MAX of two numbers"},
      {"--vary 'cables[1].length=1:2' --objective length",
       "cables has 1 item, cables[0] (named 'rope'); there is no cables[1]"},
      {"--vary 'cables[0].attachments[0].position[3]=1:2' --objective length",
       "there is no cables[0].attachments[0].position[3]"},
      {"--vary 'cables[0].length=1:2' --objective cost",
       "--objective 'cost': unknown; give worst_margin"},
      {"--vary 'cables[0].length=1:2' --objective length --subject-to some_limits",
       "--subject-to 'some_limits': unknown"},
      {"--objective length", "give 1 to 4 --vary PATH=MIN:MAX (got 0)"},
      {"--vary 'cables[0].length=1:2' --objective length --tolerance 2",
       "the tolerance 2 is not smaller than the range 1:2"},
  };
  for (const BadOptimize& c : cases) {
    const fs::path out = dir_ / "bad";
    const CommandRun r =
        wiresim("optimize " + job_.string() + " " + c.args + " -q -o " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find("nothing was run or written"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

// Nothing passes in the range: exit 1, the history written.
TEST_F(OptimizeCommand, NoPassingValueExitsOne) {
  const fs::path out = dir_ / "none";
  const CommandRun r = wiresim("optimize " + job_.string() +
                               " --vary 'cables[0].length=1.02:1.08' --objective length "
                               "--no-render -q -o " +
                               out.string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  const nlohmann::json o = read_json(out / "optimize.json");
  EXPECT_FALSE(o["passed"]);
  EXPECT_EQ(o["runs"], 2);  // both ends fail: no bisection
}

}  // namespace
