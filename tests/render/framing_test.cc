// What the standard views frame and tint: the cable and the bodies it touches, not a body far
// from it; and a translucent body lets the cable behind it show.
#include "render/framing.h"

#include <algorithm>
#include <array>

#include <gtest/gtest.h>

#include "job/load_job.h"
#include "render/renderer.h"
#include "render/world_parts.h"
#include "sim/record_world.h"
#include "sim/results_json.h"
#include "sim/run.h"

namespace wiresim::render {
namespace {

// The rope hangs above the ball; the box is 5 m away. A contact with the ball is added to the
// results below: the framing reads the results, whatever made them.
constexpr const char* kJob = R"(name: framing
bodies:
  - {name: ball, sphere: {center: [0.5, 0, -0.6], radius: 0.1}}
  - {name: far_box, box: {center: [6, 0, 0], half_extents: [0.1, 0.1, 0.1]}}
cables:
  - name: rope
    length: 1.3
    radius: 0.005
    axial_stiffness: 1.0e5
    bending_stiffness: 0.01
    weight_per_length: 10
    elements: 12
    attachments:
      - {name: a, position: [0, 0, 0], tangent: [1, 0, 0]}
      - {name: b, path: [{time: 0, position: [1, 0, 0]}, {time: 1, position: [0.9, 0.2, 0.1]}]}
    contact: {penalty: 1.0e5, bodies: [ball, far_box]}
trajectory: {steps: 4}
solver: {init_steps: 10, weight_steps: 10}
)";

TEST(Framing, TheCableAndTheBodiesItTouchesNotTheOthers) {
  const Job job = parse_job(kJob, "framing.yaml");
  RunResult run = run_job(job);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  record_world(job, run);
  // The rope touches the ball's top at the last step.
  ContactResult touch;
  touch.body = "ball";
  touch.point_W = {0.5, 0.0, -0.5};
  touch.line_force_N_m = 1.0;
  run.steps.back().cables[0].contact.push_back(touch);
  const ResultsFile results = results_file(job, run);
  const std::vector<WorldPart> parts = world_parts(results.run.world);
  ASSERT_EQ(parts.size(), 2u);
  const Eigen::AlignedBox3d box = framing_box(results, parts);
  bool touched_ball = false;
  double cable_min_z = 1e9;
  for (const StepResult& step : results.run.steps) {
    if (step.phase != Phase::kMotion) continue;
    for (const Eigen::Vector3d& p : step.cables[0].nodes_W) {
      EXPECT_TRUE(box.contains(p)) << p.transpose();
      cable_min_z = std::min(cable_min_z, p.z());
    }
    const std::vector<bool> touched = touched_parts(results.run.world, parts, step);
    EXPECT_EQ(touched[0], !step.cables[0].contact.empty());  // the ball, whenever in contact
    EXPECT_FALSE(touched[1]);                                // the far box, never
    touched_ball = touched_ball || touched[0];
  }
  ASSERT_TRUE(touched_ball) << "the rope never lies on the ball";
  // The contact point and the ball below it (its bottom at -0.7, as far as it lies within the
  // margin of max(0.1 m, 15 % of the diagonal)) widen the box below the rope; the far box
  // (x >= 5.9) does not reach into it.
  EXPECT_LT(cable_min_z, -0.1);
  EXPECT_GT(cable_min_z, -0.5);
  EXPECT_LT(box.min().z(), -0.5 - 0.05) << cable_min_z;
  EXPECT_LT(box.max().x(), 2.0);
}

TEST(Framing, ATranslucentBodyShowsTheCableBehindIt) {
  Scene scene;
  scene.ground.visible = false;
  scene.overlay.show_colour_bar = false;
  RenderCable cable;
  cable.centreline_W = {{-0.3, 0.2, 0.0}, {0.3, 0.2, 0.0}};
  cable.radius_m = 0.03;
  scene.cables.push_back(cable);
  RenderBody wall;
  wall.kind = BodyKind::kBox;
  wall.half_extents_m = {0.5, 0.01, 0.5};  // between the camera (y = -2) and the cable
  scene.bodies.push_back(wall);
  const Camera camera = Camera::look_at({0.0, -2.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 40.0);
  RenderOptions options;
  options.supersample = 1;
  Renderer renderer(96, 64, options);
  Scene no_cable = scene;
  no_cable.cables.clear();
  const auto centre = [&](const Scene& s) {
    const Image image = renderer.render(s, camera);
    const Rgb8 p = image.at(48, 32);
    return std::array<int, 3>{p.r, p.g, p.b};
  };
  // Opaque, the wall hides the cable; see-through, the cable changes the pixel.
  EXPECT_EQ(centre(scene), centre(no_cable));
  scene.bodies[0].opacity = 0.35f;
  no_cable.bodies[0].opacity = 0.35f;
  EXPECT_NE(centre(scene), centre(no_cable));
}

}  // namespace
}  // namespace wiresim::render
