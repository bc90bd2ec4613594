// A job whose cable buckles in the weight phase (configs/benchmarks/column_buckling.yaml): the run
// follows the path through the bifurcation at default settings, ends on the stable buckled branch
// the imperfection leans to, and reports the critical point.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "job/load_job.h"
#include "sim/results_json.h"
#include "sim/run.h"

namespace wiresim {
namespace {

Job column_job() {
  return load_job(std::filesystem::path(WIRESIM_SOURCE_DIR) / "configs" / "benchmarks" /
                  "column_buckling.yaml");
}

// The inextensible elastica at 1.5 P_E: tip 2k L / K(k) to the side and (2E/K - 1) L up.
constexpr double kTipSide_m = 0.78857580569, kTipUp_m = 0.36358822492;

TEST(BucklingRun, TheColumnBucklesOntoTheElasticaAtDefaultSettings) {
  const Job job = column_job();
  const RunResult result = run_job(job);
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  const CableStepResult& last = result.steps.back().cables[0];
  EXPECT_EQ(last.negative_eigenvalues, 0);
  EXPECT_NEAR(last.nodes_W.back().x(), kTipSide_m, 1e-5);
  EXPECT_NEAR(last.nodes_W.back().y(), 0.0, 1e-9);
  EXPECT_NEAR(last.nodes_W.back().z(), kTipUp_m, 1e-5);
  EXPECT_EQ(result.summary.bifurcations, 1);
  EXPECT_GE(result.summary.critical_steps, 1);
  // The step from 60 % to 80 % of the load is the first whose iterations meet an indefinite
  // tangent, and the bifurcation it reports brackets the Euler load: load factor 1 / 1.5.
  int first_indefinite = -1;
  int bifurcation_step = -1;
  for (const StepResult& step : result.steps) {
    const CableStepResult& c = step.cables[0];
    if (first_indefinite < 0 && c.indefinite_iterations > 0) first_indefinite = step.index;
    if (c.bifurcations == 0) continue;
    bifurcation_step = step.index;
    EXPECT_EQ(step.phase, Phase::kWeight);
    EXPECT_GE(c.followed_paths, 1);
    EXPECT_LT(c.bifurcation_from, 1.0 / 1.5);
    EXPECT_GE(c.bifurcation_to, 1.0 / 1.5);
  }
  ASSERT_GE(first_indefinite, 0);
  EXPECT_NEAR(result.steps[first_indefinite].phase_progress, 0.8, 1e-12);
  EXPECT_EQ(bifurcation_step, first_indefinite);
}

TEST(BucklingRun, WithoutPathFollowingNoBifurcationIsReported) {
  Job job = column_job();
  job.solver.follow_path = false;
  const RunResult result = run_job(job);
  // The stabilised load control gets there too, in halvings of the critical step.
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  EXPECT_EQ(result.summary.bifurcations, 0);
  EXPECT_GT(result.summary.cutbacks, 3);
  EXPECT_NEAR(result.steps.back().cables[0].nodes_W.back().x(), kTipSide_m, 1e-5);
}

TEST(BucklingRun, TheCriticalPointsReadBackFromResultsJson) {
  const Job job = column_job();
  const RunResult result = run_job(job);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "wiresim_buckling_results.json";
  std::ofstream(path, std::ios::binary) << results_json(job, result);
  const ResultsFile file = read_results(path);
  std::filesystem::remove(path);
  EXPECT_EQ(file.run.summary.bifurcations, result.summary.bifurcations);
  EXPECT_EQ(file.run.summary.critical_steps, result.summary.critical_steps);
  ASSERT_EQ(file.run.steps.size(), result.steps.size());
  for (size_t k = 0; k < result.steps.size(); ++k) {
    const CableStepResult& a = result.steps[k].cables[0];
    const CableStepResult& b = file.run.steps[k].cables[0];
    EXPECT_EQ(a.indefinite_iterations, b.indefinite_iterations);
    EXPECT_EQ(a.followed_paths, b.followed_paths);
    EXPECT_EQ(a.bifurcations, b.bifurcations);
    if (a.bifurcations > 0) {
      EXPECT_EQ(a.bifurcation_from, b.bifurcation_from);
      EXPECT_EQ(a.bifurcation_to, b.bifurcation_to);
    }
  }
}

}  // namespace
}  // namespace wiresim
