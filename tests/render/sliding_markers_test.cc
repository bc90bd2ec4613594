// Frames draw a ring where the cable passes it and a retraction device's entrance with its axis,
// each in a shape and colour of its own: the frame's scene holds the marker at the step's sliding
// record, and the renderer puts the ring's colour into the picture.
#include <string>

#include <gtest/gtest.h>

#include "job/load_job.h"
#include "render/frames.h"
#include "render/renderer.h"
#include "sim/record_world.h"
#include "sim/results_json.h"
#include "sim/run.h"
#include "support/sliding_jobs.h"

namespace wiresim::render {
namespace {

ResultsFile run_results(const std::string& yaml) {
  const Job job = parse_job(yaml, "sliding.yaml");
  RunResult run = run_job(job);
  EXPECT_TRUE(run.summary.ok) << run.summary.failure;
  record_world(job, run);
  return results_file(job, std::move(run));
}

// Pixels close to `colour` (shading scales it; the hue stays): enough of them means it is seen.
int pixels_like(const Image& image, const Colour& colour) {
  int n = 0;
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    const double r = image.rgb[i] / 255.0, g = image.rgb[i + 1] / 255.0,
                 b = image.rgb[i + 2] / 255.0;
    const double k = r + g + b;
    const double c = colour.r + colour.g + colour.b;
    if (k < 0.3) continue;
    n += std::abs(r / k - colour.r / c) < 0.04 && std::abs(g / k - colour.g / c) < 0.04 &&
         std::abs(b / k - colour.b / c) < 0.04;
  }
  return n;
}

TEST(SlidingMarkers, RingIsDrawnWhereTheCablePassesItAndSeenInTheFrame) {
  const ResultsFile results = run_results(test_support::ring_job());
  const int last = static_cast<int>(results.run.steps.size()) - 1;
  const FrameView view = frame_view(results, last, results.render.cameras.at(0), 4.0 / 3.0);
  ASSERT_EQ(view.scene.clamps.size(), 3u);  // clamp, ring, clamp: the cable's order
  EXPECT_EQ(view.scene.clamps[0].shape, MarkerShape::kCollar);
  EXPECT_EQ(view.scene.clamps[2].shape, MarkerShape::kCollar);
  const ClampMarker& ring = view.scene.clamps[1];
  EXPECT_EQ(ring.shape, MarkerShape::kRing);
  // At the ring's recorded arc length, which the solve puts at the ring's own position (its path's
  // end at t = 2 s): not at the node it was mounted at (the cable slid by more than an element).
  const CableStepResult& cable = results.run.steps.back().cables[0];
  ASSERT_LT(cable.sliding.at(0).s_m, 0.6 - 0.05);
  EXPECT_LT((ring.p_W - Eigen::Vector3d(0.35, 0.0, -0.25)).norm(), 1e-6) << ring.p_W.transpose();
  // The ring's colour shows in the picture, and only with the ring in it.
  RenderOptions options;
  options.supersample = 1;
  Renderer renderer(320, 240, options);
  Scene without = view.scene;
  without.clamps.erase(without.clamps.begin() + 1);
  EXPECT_GT(pixels_like(renderer.render(view.scene, view.camera), options.ring_colour), 10);
  EXPECT_EQ(pixels_like(renderer.render(without, view.camera), options.ring_colour), 0);
}

TEST(SlidingMarkers, RetractionEntranceHasItsOwnShape) {
  const ResultsFile results = run_results(test_support::retraction_job(5, "[50, 600]"));
  const FrameView view = frame_view(results, static_cast<int>(results.run.steps.size()) - 1,
                                    results.render.cameras.at(0), 4.0 / 3.0);
  ASSERT_EQ(view.scene.clamps.size(), 2u);
  EXPECT_EQ(view.scene.clamps[0].shape, MarkerShape::kCollar);
  EXPECT_EQ(view.scene.clamps[1].shape, MarkerShape::kEntrance);
}

}  // namespace
}  // namespace wiresim::render
