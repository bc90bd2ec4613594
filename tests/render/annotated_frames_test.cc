// The annotated frames against the results they draw: the over-limit colour exactly where the
// utilisation computed from the section samples exceeds 1, and the worst point's callout ring at
// the pixel the camera projects that point to.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "job/load_job.h"
#include "render/annotations.h"
#include "render/colormap.h"
#include "render/frames.h"
#include "render/framing.h"
#include "render/renderer.h"
#include "sim/results_json.h"
#include "sim/run.h"
#include "sim/step_metrics.h"

namespace wiresim::render {
namespace {

namespace fs = std::filesystem;

// A rope clamped at both ends in the x-z plane: it stays in that plane, so the front view (along
// +y) sees every point of it without the rope hiding itself. It bends most near the clamps.
constexpr const char* kPlanarJob = R"(name: planar
gravity: [0, 0, -1]
cables:
  - name: rope
    length: 1.3
    radius: 0.01
    axial_stiffness: 1.0e5
    bending_stiffness: 0.05
    weight_per_length: 10
    elements: 8
    attachments:
      - {name: a, position: [0, 0, 0], tangent: [1, 0, 0]}
      - name: b
        path:
          - {time: 0, position: [1, 0, 0], tangent: [1, 0, 0]}
          - {time: 1, position: [0.9, 0, 0.1], tangent: [1, 0, 0]}
trajectory: {steps: 2}
render: {width: 320, height: 200, supersample: 1, field: stress, views: [front]}
)";

constexpr int kW = 320;
constexpr int kH = 200;

bool magenta(const Rgb8& p) {
  // Lit magenta keeps red and blue high and green near 0; no viridis colour, grey or the
  // background comes near (viridis' dark purple has red and blue below 90).
  return p.r > 140 && p.b > 140 && p.g < 90;
}

RenderOptions one_sample() {
  RenderOptions options;
  options.supersample = 1;
  return options;
}

bool same(const Rgb8& a, const Rgb8& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

struct PlanarRun {
  Job job;
  ResultsFile results;
  int last = 0;  // the last motion step, as an index into results.run.steps
};

// The planar job's results with max_stress at the median of the last step's section stress, so
// that part of the rope is over the limit and part under it.
PlanarRun planar_run() {
  PlanarRun out{parse_job(kPlanarJob, "planar.yaml"), {}, 0};
  const RunResult run = run_job(out.job);
  EXPECT_TRUE(run.summary.ok) << run.summary.failure;
  out.results = results_file(out.job, run);
  out.last = static_cast<int>(out.results.run.steps.size()) - 1;
  std::vector<double> stress;
  for (const SectionSample& s : out.results.run.steps.back().cables[0].sections) {
    stress.push_back(s.stress_max_Pa);
  }
  std::nth_element(stress.begin(), stress.begin() + stress.size() / 2, stress.end());
  out.results.cables[0].limits.max_stress_Pa = stress[stress.size() / 2];
  return out;
}

Scene bare(Scene scene) {
  scene.callouts.clear();
  scene.overlay.lines.clear();
  scene.overlay.show_colour_bar = false;
  scene.clamps.clear();
  return scene;
}

TEST(AnnotatedFrames, OverLimitColourExactlyWhereTheUtilisationExceedsOne) {
  const PlanarRun r = planar_run();
  const double limit_Pa = *r.results.cables[0].limits.max_stress_Pa;
  ASSERT_GT(limit_Pa, 0.0);
  const FrameView view =
      frame_view(r.results, r.last, r.results.render.cameras.front(), double(kW) / kH);
  ASSERT_EQ(view.scene.cables.size(), 1u);
  const RenderCable& cable = view.scene.cables[0];
  EXPECT_DOUBLE_EQ(view.scene.overlay.field_limit, 1.0);
  // The tube's samples at the nodes (12 per element) are the results' section samples at the
  // nodes (4 per element) over the limit: the utilisation, computed here from the results.
  const CableStepResult& c = r.results.run.steps.back().cables[0];
  const int elements = static_cast<int>(c.nodes_W.size()) - 1;
  for (int e = 0; e <= elements; ++e) {
    EXPECT_NEAR(cable.field[12 * static_cast<size_t>(e)],
                c.sections[4 * static_cast<size_t>(e)].stress_max_Pa / limit_Pa, 1e-9)
        << "node " << e;
  }
  Renderer renderer(kW, kH, one_sample());
  const Image image = renderer.render(bare(view.scene), view.camera);
  int over = 0;
  int under = 0;
  for (size_t i = 2; i + 2 < cable.field.size(); ++i) {
    // Away from the crossings: a pixel between two rings blends their colours.
    const auto [lo, hi] = std::minmax_element(cable.field.begin() + static_cast<long>(i) - 2,
                                              cable.field.begin() + static_cast<long>(i) + 3);
    const bool is_over = *lo > 1.02;
    const bool is_under = *hi < 0.98;
    if (!is_over && !is_under) continue;
    const Projection p = view.camera.project(cable.centreline_W[i], kW, kH);
    ASSERT_TRUE(p.in_front);
    const Rgb8 px = image.at(static_cast<int>(p.x), static_cast<int>(p.y));
    EXPECT_EQ(magenta(px), is_over)
        << "sample " << i << " utilisation " << cable.field[i] << " pixel " << int(px.r) << " "
        << int(px.g) << " " << int(px.b);
    (is_over ? over : under)++;
  }
  // The median splits the rope: both sides are tested, many times.
  EXPECT_GT(over, 10);
  EXPECT_GT(under, 10);
  // Nothing else in the picture is magenta: only the cable over its limit.
  Scene no_cable = bare(view.scene);
  no_cable.cables.clear();
  const Image rest = renderer.render(no_cable, view.camera);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) ASSERT_FALSE(magenta(rest.at(x, y))) << x << " " << y;
  }
}

TEST(AnnotatedFrames, TheWorstPointsCalloutRingIsAtItsProjectedPixel) {
  const PlanarRun r = planar_run();
  const FrameView view =
      frame_view(r.results, r.last, r.results.render.cameras.front(), double(kW) / kH);
  // Where the worst is, from the results: the section sample of the largest stress.
  const CableStepResult& c = r.results.run.steps.back().cables[0];
  const auto worst = std::max_element(c.sections.begin(), c.sections.end(),
                                      [](const SectionSample& a, const SectionSample& b) {
                                        return a.stress_max_Pa < b.stress_max_Pa;
                                      });
  const Eigen::Vector3d p_W = cable_point(r.results.cables[0].node_s_m, c, worst->s_m);
  // The frame's worst-point callout (the one not of a failed check) is placed there.
  const auto callout = std::find_if(view.scene.callouts.begin(), view.scene.callouts.end(),
                                    [](const Callout& k) { return !k.violated; });
  ASSERT_NE(callout, view.scene.callouts.end());
  EXPECT_LT((callout->p_W - p_W).norm(), 1e-9);
  const Projection p = view.camera.project(p_W, kW, kH);
  ASSERT_TRUE(p.in_front);
  ASSERT_GT(p.x, 0.0);
  ASSERT_LT(p.x, kW);
  ASSERT_GT(p.y, 0.0);
  ASSERT_LT(p.y, kH);
  // Only that callout, drawn over the bare scene: its ring is where the point projects.
  Scene scene = bare(view.scene);
  scene.callouts = {*callout};
  Renderer renderer(kW, kH, one_sample());
  const Image with = renderer.render(scene, view.camera);
  const Image without = renderer.render(bare(view.scene), view.camera);
  // The ring's radius as text_overlay.cc draws it at this height: round(0.7 * max(9, h/45)).
  const double ring = std::max(5.0, std::round(0.7 * std::clamp(kH / 45.0, 9.0, 28.0)));
  int dark = 0;
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * 3.14159265358979 * k / 16;
    const Rgb8 px = with.at(static_cast<int>(std::floor(p.x + ring * std::cos(a))),
                            static_cast<int>(std::floor(p.y + ring * std::sin(a))));
    if (px.r < 90 && px.g < 90 && px.b < 90) ++dark;
  }
  EXPECT_GE(dark, 12) << "the ring is not around the projected worst point";
  // The centre stays the scene's: a ring around the point, not a blot over it.
  EXPECT_TRUE(same(with.at(static_cast<int>(p.x), static_cast<int>(p.y)),
                   without.at(static_cast<int>(p.x), static_cast<int>(p.y))));
  // And the callout's ring, leader and text box were drawn.
  int changed = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) changed += same(with.at(x, y), without.at(x, y)) ? 0 : 1;
  }
  EXPECT_GT(changed, 200);
}

// The worst step of every limit is drawn whatever `every` says, and the key frames name files
// that were written: the first motion step and each worst step.
TEST(AnnotatedFrames, EveryLimitsWorstStepIsRenderedAndIsAKeyFrame) {
  std::string yaml = kPlanarJob;
  yaml.replace(yaml.find("trajectory: {steps: 2}"), 22,
               "trajectory: {steps: 6}\nlimits: {min_bend_radius: 0.5, max_clamp_force: 1}");
  yaml.replace(yaml.find("supersample: 1,"), 15, "supersample: 1, every: 1000,");
  // There and back: the rope sags most halfway, between the first and the last step.
  const std::string back = "          - {time: 1, position: [0.9, 0, 0.1], tangent: [1, 0, 0]}\n";
  yaml.replace(yaml.find(back), back.size(),
               "          - {time: 0.5, position: [0.8, 0, 0.1], tangent: [1, 0, 0]}\n"
               "          - {time: 1, position: [1, 0, 0], tangent: [1, 0, 0]}\n");
  const Job job = parse_job(yaml, "planar.yaml");
  const RunResult run = run_job(job);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  const ResultsFile results = results_file(job, run);
  const fs::path dir =
      fs::temp_directory_path() / ("wiresim_annotated_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const FramesSummary summary = render_frames(results, dir);
  std::set<int> expected;
  for (const StepResult& s : run.steps) {
    if (s.phase == Phase::kMotion) {
      if (expected.empty()) expected.insert(s.index);
    }
  }
  expected.insert(run.steps.back().index);
  std::set<int> key_steps = {*expected.begin()};
  for (const reports::LimitCheck& c : result_checks(results, results_job(results))) {
    ASSERT_GE(c.step, 0) << c.limit;
    expected.insert(c.step);
    key_steps.insert(c.step);
  }
  // Some worst step lies between the first and the last: off the `every` grid.
  EXPECT_GT(expected.size(), 2u);
  std::set<int> rendered;
  for (const std::string& f : summary.files) {
    if (f.ends_with(".png")) rendered.insert(std::stoi(f.substr(f.size() - 9, 5)));
  }
  EXPECT_EQ(rendered, expected);
  std::set<int> keys;
  for (const reports::KeyFrame& k : summary.key_frames) {
    keys.insert(k.step);
    ASSERT_EQ(k.files.size(), 1u);
    EXPECT_TRUE(fs::exists(dir / k.files.front())) << k.files.front();
  }
  EXPECT_EQ(keys, key_steps);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wiresim::render
