// The sweep plan and the files `sweep --emit` writes, and how `sweep merge` compares jobs.
#include "sweep/fanout.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sweep/merge.h"

namespace {

namespace fs = std::filesystem;
using wiresim::sweep::PlanVariant;
using wiresim::sweep::SweepPlan;

SweepPlan two_variant_plan() {
  SweepPlan plan;
  plan.job_name = "rope";
  plan.job_file = "job/rope.yaml";
  wiresim::sweep::Vary v;
  v.path = "cables[0].length";
  v.indexed_path = "cables[0].length";
  v.type = wiresim::sweep::ScalarType::kNumber;
  v.job_value = "1.2";
  v.values = {"1.1", "1.3", "1.5"};
  plan.varies = {v};
  plan.variants = {PlanVariant{"v000", {"1.1"}, true, "", "fnv1a64:1"},
                   PlanVariant{"v001", {"1.3"}, false, "bad\n", ""},
                   PlanVariant{"v002", {"1.5"}, true, "", "fnv1a64:2"}};  // v001 is invalid
  wiresim::sweep::seal_plan(plan);
  return plan;
}

TEST(SweepPlan, RoundTripsAndRefusesAChangedPlan) {
  const SweepPlan plan = two_variant_plan();
  const fs::path file = fs::temp_directory_path() / ("wiresim_plan_" + std::to_string(getpid()));
  std::ofstream(file) << wiresim::sweep::plan_json(plan).dump(1);
  const SweepPlan back = wiresim::sweep::read_plan(file);
  EXPECT_EQ(back.id, plan.id);
  ASSERT_EQ(back.variants.size(), 3u);
  EXPECT_FALSE(back.variants[1].valid);
  EXPECT_EQ(back.varies[0].values, plan.varies[0].values);
  // A value changed by hand: the id no longer fits.
  nlohmann::json j = wiresim::sweep::plan_json(plan);
  j["variants"][0]["values"][0] = "1.15";
  std::ofstream(file) << j.dump(1);
  EXPECT_THROW((void)wiresim::sweep::read_plan(file), wiresim::sweep::PlanError);
  fs::remove(file);
}

TEST(JobFingerprint, IgnoresWhereTheFilesLieAndNothingElse) {
  const nlohmann::json a = {{"robot", {{"urdf", "/home/a/configs/r.urdf"}}},
                            {"bodies", {{{"mesh", {{"file", "/home/a/m.stl"}}}}}},
                            {"x", 1.0}};
  nlohmann::json b = a;
  b["robot"]["urdf"] = "/builds/b/configs/r.urdf";
  b["bodies"][0]["mesh"]["file"] = "/builds/b/m.stl";
  EXPECT_EQ(wiresim::sweep::job_fingerprint(a), wiresim::sweep::job_fingerprint(b));
  b["x"] = 1.0000001;
  EXPECT_NE(wiresim::sweep::job_fingerprint(a), wiresim::sweep::job_fingerprint(b));
  using Keys = std::vector<std::string>;
  EXPECT_EQ(wiresim::sweep::differences(wiresim::sweep::normalised_job_document(a),
                                        wiresim::sweep::normalised_job_document(b), 5),
            Keys{"x"});
  EXPECT_EQ(wiresim::sweep::differences(a, b, 5),
            (Keys{"bodies[0].mesh.file", "robot.urdf", "x"}));  // as they stand, keys sorted
  EXPECT_EQ(wiresim::sweep::differences(a, b, 1), Keys{"bodies[0].mesh.file"});
  EXPECT_TRUE(wiresim::sweep::differences(a, a, 5).empty());
  EXPECT_EQ(wiresim::sweep::json_at(a, "bodies[0].mesh.file"), "/home/a/m.stl");
  EXPECT_TRUE(wiresim::sweep::json_at(a, "bodies[1]").is_null());
}

// GitHub's documented matrix shape (docs.github.com, "Running variations of jobs in a
// workflow"): an object whose keys each map to a non-empty array, `include` and `exclude` to
// arrays of objects; the jobs are the combinations plus the include entries that add one, at
// most 256. Returns the number of jobs, or -1 for a shape GitHub rejects.
int github_matrix_jobs(const nlohmann::json& m) {
  if (!m.is_object() || m.empty()) return -1;
  int combinations = 1;
  bool has_keys = false;
  for (auto it = m.begin(); it != m.end(); ++it) {
    if (it.key() == "include" || it.key() == "exclude") {
      if (!it->is_array()) return -1;
      for (const nlohmann::json& o : *it) {
        if (!o.is_object() || o.empty()) return -1;
      }
      continue;
    }
    if (!it->is_array() || it->empty()) return -1;
    has_keys = true;
    combinations *= static_cast<int>(it->size());
  }
  // With no other key every include entry is a job of its own.
  const int jobs =
      has_keys ? combinations : static_cast<int>(m.contains("include") ? m["include"].size() : 0);
  return jobs >= 1 && jobs <= 256 ? jobs : -1;
}

TEST(GithubMatrix, HasTheDocumentedShapeWithOneJobPerRunnableVariant) {
  const SweepPlan plan = two_variant_plan();
  const std::string text = wiresim::sweep::github_matrix(plan);
  EXPECT_EQ(text.find('\n'), text.size() - 1);  // one line: $GITHUB_OUTPUT takes it as is
  const nlohmann::json m = nlohmann::json::parse(text);
  EXPECT_EQ(github_matrix_jobs(m), 2);  // the invalid variant is left out
  EXPECT_EQ(m["include"][0]["variant"], "v000");
  EXPECT_EQ(m["include"][1]["variant"], "v002");
  EXPECT_EQ(m["include"][1]["values"], "cables[0].length=1.5");
  // The checker rejects what GitHub rejects.
  EXPECT_EQ(github_matrix_jobs(nlohmann::json::parse(R"({"variant": []})")), -1);
  EXPECT_EQ(github_matrix_jobs(nlohmann::json::parse(R"({"include": [1]})")), -1);
  // More variants than a matrix may generate: a message, not a matrix GitHub refuses.
  SweepPlan big = plan;
  big.variants.clear();
  for (int i = 0; i < 257; ++i) {
    PlanVariant v;
    v.id = "v";
    v.id += std::to_string(i);
    v.values = {"1"};
    big.variants.push_back(v);
  }
  EXPECT_THROW((void)wiresim::sweep::github_matrix(big), wiresim::sweep::PlanError);
}

TEST(ShellQuote, QuotesWhatTheShellWouldSplit) {
  EXPECT_EQ(wiresim::sweep::shell_quote("out/s_1"), "out/s_1");
  EXPECT_EQ(wiresim::sweep::shell_quote("a b"), "'a b'");
  EXPECT_EQ(wiresim::sweep::shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(wiresim::sweep::shell_quote(""), "''");
}

}  // namespace
