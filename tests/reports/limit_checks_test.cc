// Limits: the report's worst values against an independent recomputation from results.json,
// and the exit codes and documents of a job with a tight and with a loose bend-radius limit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "job/load_job.h"
#include "reports/documents.h"
#include "sim/results_json.h"
#include "support/run_command.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;

// A rope draped over a sphere while one end swings: bending, contact and clamp forces.
std::string job_text(const std::string& min_bend_radius) {
  return R"(name: drape
gravity: [0, 0, -9.81]
bodies:
  - {name: ball, sphere: {center: [0.5, 0, -0.15], radius: 0.1}}
cables:
  - name: rope
    length: 1.3
    radius: 0.005
    axial_stiffness: 1.0e5
    bending_stiffness: 0.01
    weight_per_length: 10
    elements: 16
    attachments:
      - {name: a, position: [0, 0, 0], tangent: [1, 0, 0]}
      - {name: b, path: [{time: 0, position: [1, 0, 0]}, {time: 1, position: [0.9, 0.2, 0.1]}]}
    contact: {penalty: 1.0e5}
trajectory: {steps: 10}
solver: {init_steps: 10, weight_steps: 10}
render: {enabled: false}
limits: {min_bend_radius: )" + min_bend_radius + R"(, max_clamp_force: 1000}
)";
}

using test_support::CommandRun;
using test_support::wiresim;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class Limits : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_limits_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Limits, WorstValuesAgreeWithAnIndependentRecomputation) {
  const fs::path job = dir_ / "drape.yaml";
  std::ofstream(job) << job_text("0.01");
  const fs::path out = dir_ / "out";
  ASSERT_EQ(wiresim("run -q " + job.string() + " -o " + out.string()).exit_code, 0);
  // From results.json alone: the smallest bend radius and the largest clamp force over the
  // motion steps, read straight from the raw arrays.
  std::ifstream in(out / "results.json");
  const nlohmann::json results = nlohmann::json::parse(in);
  double min_radius = std::numeric_limits<double>::infinity();
  double max_clamp = 0.0;
  int radius_step = -1;
  for (const auto& step : results["steps"]) {
    if (step["phase"] != "motion") continue;
    for (const auto& s : step["cables"][0]["sections"]) {
      if (!s["bend_radius"].is_null() && s["bend_radius"].get<double>() < min_radius) {
        min_radius = s["bend_radius"].get<double>();
        radius_step = step["index"].get<int>();
      }
    }
    for (const auto& r : step["cables"][0]["reactions"]) {
      const auto& f = r["force"];
      max_clamp = std::max(max_clamp, std::hypot(f[0].get<double>(), f[1].get<double>(),
                                                 f[2].get<double>()));
    }
  }
  std::ifstream rin(out / "report.json");
  const nlohmann::json report = nlohmann::json::parse(rin);
  ASSERT_EQ(report["schema"], "wiresim.report/1");
  ASSERT_EQ(report["checks"].size(), 2u);
  EXPECT_EQ(report["checks"][0]["limit"], "min_bend_radius");
  EXPECT_DOUBLE_EQ(report["checks"][0]["worst_value"].get<double>(), min_radius);
  EXPECT_EQ(report["checks"][0]["step"].get<int>(), radius_step);
  EXPECT_EQ(report["checks"][1]["limit"], "max_clamp_force");
  EXPECT_NEAR(report["checks"][1]["worst_value"].get<double>(), max_clamp, 1e-12 * max_clamp);
  EXPECT_TRUE(report["passed"].get<bool>());
}

TEST_F(Limits, TightBendRadiusFailsWithStepTimeAndArcLengthInEveryDocument) {
  const fs::path job = dir_ / "tight.yaml";
  std::ofstream(job) << job_text("5.0");  // 5 m: no drape can be that gentle
  const fs::path out = dir_ / "tight";
  const CommandRun r = wiresim("run -q " + job.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  std::ifstream rin(out / "report.json");
  const nlohmann::json report = nlohmann::json::parse(rin);
  const nlohmann::json& check = report["checks"][0];
  ASSERT_FALSE(check["passed"].get<bool>());
  const std::string step = std::to_string(check["step"].get<int>());
  char time[32];
  char s[32];
  std::snprintf(time, sizeof time, "%.3f", check["time"].get<double>());
  std::snprintf(s, sizeof s, "%.3f", check["s"].get<double>());
  for (const char* name : {"report.md", "report.html", "junit.xml"}) {
    const std::string text = slurp(out / name);
    EXPECT_NE(text.find("min_bend_radius"), std::string::npos) << name;
    EXPECT_NE(text.find(time), std::string::npos) << name << " lacks the time " << time;
    EXPECT_NE(text.find(s), std::string::npos) << name << " lacks the arc length " << s;
    EXPECT_NE(text.find(step), std::string::npos) << name;
  }
  EXPECT_NE(slurp(out / "junit.xml").find("<failure"), std::string::npos);
  EXPECT_NE(r.out.find("FAIL cable 'rope' min_bend_radius"), std::string::npos);
}

TEST_F(Limits, LooseBendRadiusPasses) {
  const fs::path job = dir_ / "loose.yaml";
  std::ofstream(job) << job_text("0.001");
  const fs::path out = dir_ / "loose";
  EXPECT_EQ(wiresim("run -q " + job.string() + " -o " + out.string()).exit_code, 0);
  EXPECT_EQ(slurp(out / "junit.xml").find("<failure"), std::string::npos);
}

}  // namespace
}  // namespace wiresim
