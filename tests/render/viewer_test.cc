// The viewer's steps: those the frames show, and the worst step of every violated limit whatever
// render.every says.
#include "render/viewer.h"

#include <vector>

#include <gtest/gtest.h>

namespace wiresim::render {
namespace {

ResultsFile steps_file(int weight, int motion, int every) {
  ResultsFile r;
  r.render.every = every;
  for (int i = 0; i < weight + motion; ++i) {
    StepResult s;
    s.index = i;
    s.phase = i < weight ? Phase::kWeight : Phase::kMotion;
    r.run.steps.push_back(s);
  }
  return r;
}

TEST(ViewerSteps, AreEveryNthMotionStepTheLastAndEachMarkersStep) {
  const ResultsFile r = steps_file(3, 10, 4);  // motion steps 3 ... 12
  EXPECT_EQ(viewer_steps(r, {}), (std::vector<int>{3, 7, 11, 12}));
  ViewerMarker a;
  a.step = 9;
  ViewerMarker b;
  b.step = 7;  // already shown: once
  EXPECT_EQ(viewer_steps(r, {a, b}), (std::vector<int>{3, 7, 9, 11, 12}));
  const ResultsFile sparse = steps_file(0, 720, 1000);
  a.step = 570;
  EXPECT_EQ(viewer_steps(sparse, {a}), (std::vector<int>{0, 570, 719}));
}

TEST(ViewerSteps, AreNoneWithoutMotion) {
  EXPECT_TRUE(viewer_steps(steps_file(5, 0, 1), {}).empty());
}

}  // namespace
}  // namespace wiresim::render
