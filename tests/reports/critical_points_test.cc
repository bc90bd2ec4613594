// The critical points of a run as the summary and the report name them (reports/critical_points.h).
#include "reports/critical_points.h"

#include <gtest/gtest.h>

namespace wiresim::reports {
namespace {

Job two_cables() {
  Job job;
  job.cables.resize(2);
  job.cables[0].name = "hose";
  job.cables[1].name = "column";
  return job;
}

StepResult step(int index, Phase phase, double progress, double time_s) {
  StepResult s;
  s.index = index;
  s.phase = phase;
  s.phase_progress = progress;
  s.time_s = time_s;
  s.cables.resize(2);
  return s;
}

TEST(CriticalPoints, NoneIsNoSentence) {
  RunResult result;
  result.steps.push_back(step(0, Phase::kWeight, 0.2, 0.0));
  EXPECT_EQ(describe_critical_points(result, two_cables()), "");
  EXPECT_EQ(critical_points(result).first_indefinite.step, -1);
}

TEST(CriticalPoints, TheFirstIndefiniteStepAndEveryBifurcationInStepOrder) {
  RunResult result;
  result.steps.push_back(step(0, Phase::kWeight, 0.4, 0.0));
  StepResult buckles = step(1, Phase::kWeight, 0.8, 0.0);
  buckles.cables[1].indefinite_iterations = 3;
  buckles.cables[1].bifurcations = 1;
  buckles.cables[1].bifurcation_from = 0.6;
  buckles.cables[1].bifurcation_to = 0.7;
  result.steps.push_back(buckles);
  StepResult later = step(2, Phase::kMotion, 1.0, 2.5);
  later.cables[0].indefinite_iterations = 1;
  later.cables[0].bifurcations = 2;
  later.cables[0].bifurcation_from = 2.25;
  later.cables[0].bifurcation_to = 2.375;
  result.steps.push_back(later);

  const CriticalPoints points = critical_points(result);
  EXPECT_EQ(points.first_indefinite.step, 1);
  EXPECT_EQ(points.first_indefinite.cable, 1);
  ASSERT_EQ(points.bifurcations.size(), 2u);
  EXPECT_EQ(points.bifurcations[1].cable, 0);
  EXPECT_DOUBLE_EQ(points.bifurcations[1].from, 2.25);
  EXPECT_EQ(describe_critical_points(result, two_cables()),
            "the tangent first had a negative eigenvalue at step 1 (weight, load 80.0 %, cable "
            "'column'); cable 'column' passed a bifurcation between load 60.0 % and load 70.0 % "
            "(step 1) and went on along the branch its loads lean to; cable 'hose' passed a "
            "bifurcation between t = 2.2500 s and t = 2.3750 s (step 2) and went on along the "
            "branch its loads lean to");
}

}  // namespace
}  // namespace wiresim::reports
