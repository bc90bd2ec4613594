// `wiresim compare` on two hand-built runs that differ only in their twist: the twist rate, the
// torque and the shear stress are results like the others, with the tolerance and direction.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "reports/compare.h"
#include "reports/documents.h"
#include "sim/results_json.h"
#include "support/twisted_cable.h"

namespace wiresim::reports {
namespace {

namespace fs = std::filesystem;

class TwistCompare : public testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("wiresim_twist_compare_" + std::to_string(getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A run's output directory as compare reads it (results.json and report.json).
  fs::path write_run(const std::string& name, const RunResult& run) const {
    const fs::path dir = root_ / name;
    fs::create_directories(dir);
    const Job job = test_support::twisted_cable_job();
    std::ofstream(dir / "results.json") << results_json(job, run);
    std::ofstream(dir / "report.json") << report_json(make_report(job, run)).dump();
    return dir;
  }
  static const ResultChange* change(const RunComparison& c, const std::string& key) {
    for (const ResultChange& r : c.results) {
      if (r.quantity->key == key) return &r;
    }
    return nullptr;
  }
  fs::path root_;
};

TEST_F(TwistCompare, MoreTwistIsWorseAndNamedWithItsPlace) {
  const RunResult before = test_support::twisted_cable_run();
  RunResult after = before;
  for (StepResult& step : after.steps) {
    for (SectionSample& s : step.cables[0].sections) {
      s.twist_rate_radpm *= 1.5;
      s.torque_Nm *= 1.5;
      s.stress_shear_Pa *= 1.5;
    }
  }
  const fs::path old_dir = write_run("old", before);
  const fs::path new_dir = write_run("new", after);
  const RunComparison c = compare_runs(old_dir, new_dir, CompareOptions{1e-6, false});
  for (const char* key : {"max_twist_rate", "max_torque", "max_shear_stress"}) {
    const ResultChange* r = change(c, key);
    ASSERT_NE(r, nullptr) << key;
    EXPECT_TRUE(r->worse) << key;
    EXPECT_DOUBLE_EQ(r->relative, 0.5) << key;
  }
  EXPECT_EQ(change(c, "max_twist_rate")->new_worst.value, 6.0);
  EXPECT_EQ(change(c, "max_twist_rate")->new_worst.step, 1);
  EXPECT_EQ(change(c, "max_twist_rate")->new_worst.where, "base - mid");
  EXPECT_TRUE(c.worse());
  bool named = false;
  for (const std::string& line : describe(c)) {
    named = named || line.rfind(
                         "WORSE  cable 'rope' max_twist_rate: 4 rad/m -> 6 rad/m (+50 %); "
                         "worst at step 1, t = 0.500 s, s = 0.625 m (base - mid) in both "
                         "runs",
                         0) == 0;
  }
  EXPECT_TRUE(named);
  // Back again it is better; within the tolerance it is no change.
  EXPECT_FALSE(compare_runs(new_dir, old_dir, CompareOptions{1e-6, false}).worse());
  EXPECT_EQ(change(compare_runs(old_dir, new_dir, CompareOptions{0.6, false}), "max_twist_rate"),
            nullptr);
  EXPECT_FALSE(compare_runs(old_dir, old_dir, CompareOptions{1e-6, false}).changed());
  // The baseline's twist for the report's overlays: end to end per step, along the cable at its
  // largest-twist-rate step.
  const BaselineCable* old = c.old_cable("rope");
  ASSERT_NE(old, nullptr);
  ASSERT_EQ(old->end_to_end_twist_rad.size(), 3u);
  EXPECT_DOUBLE_EQ(old->end_to_end_twist_rad[2].second, 0.3 * 3 * 2.0);
  EXPECT_EQ(old->worst_twist_step, 1);
  EXPECT_EQ(old->worst_twist_time_s, 0.5);
  ASSERT_EQ(old->twist_angle_rad.size(), 17u);
  EXPECT_DOUBLE_EQ(old->twist_angle_rad[16].second, 0.3 * 2 * 2.0);
}

}  // namespace
}  // namespace wiresim::reports
