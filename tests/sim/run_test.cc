// The run pipeline on jobs whose answers are known independently.
#include "sim/run.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "job/cable_mesh.h"
#include "job/load_job.h"
#include "sim/results_json.h"
#include "sim/step_metrics.h"

namespace wiresim {
namespace {

// A heavy, very flexible rope pinned at two points 1 m apart: a catenary.
std::string rope_job(const std::string& attachment_b = "position: [1, 0, 0]",
                     const std::string& extra_top_level = "") {
  return R"(
name: rope
gravity: [0, 0, -9.81]
cables:
  - name: rope
    length: 1.2
    radius: 0.005
    axial_stiffness: 1.0e7
    bending_stiffness: 1.0e-4
    weight_per_length: 10
    elements: 32
    attachments:
      - {name: a, position: [0, 0, 0]}
      - {name: b, )" +
         attachment_b + R"(}
    contact: {enabled: false}
solver: {init_steps: 10, weight_steps: 10}
)" + extra_top_level;
}

// Inextensible catenary of length L over span d: 2 a sinh(d / 2a) = L, sag a (cosh(d / 2a) - 1).
double catenary_sag(double span, double length) {
  double lo = 1e-3;
  double hi = 1e3;
  for (int i = 0; i < 200; ++i) {
    const double a = std::sqrt(lo * hi);
    (2.0 * a * std::sinh(span / (2.0 * a)) > length ? lo : hi) = a;
  }
  const double a = std::sqrt(lo * hi);
  return a * (std::cosh(span / (2.0 * a)) - 1.0);
}

// A wrist turning about the cable: a straight cable from a world clamp up to a clamp on a link
// that turns a full turn about the cable's axis. The clamps grip the mounted cable as it lies,
// so the twist between them follows the joint: 2 pi after the turn, with the torque GJ 2 pi / L
// of pure torsion. A swivel in place of the turning clamp passes no torque and leaves no twist.
std::string turning_wrist_job(const std::string& top_clamp) {
  return R"(
name: wrist
gravity: [1, 0, 0]
robot:
  joints:
    - {name: a6, a: 0, alpha: 0, d: 0}
trajectory:
  waypoints:
    - {time: 0, joints: [0]}
    - {time: 1, joints: [360]}
  steps: 72
cables:
  - name: hose
    length: 0.8
    radius: 0.01
    axial_stiffness: 1.0e5
    bending_stiffness: 0.4
    torsional_stiffness: 0.3
    weight_per_length: 0
    elements: 8
    attachments:
      - {name: base, position: [0, 0, 0], tangent: [0, 0, 1]}
      - {name: tool, link: link_1, position: [0, 0, 0.8], tangent: [0, 0, 1])" +
         top_clamp + R"(}
    contact: {enabled: false}
render: {enabled: false}
)";
}

TEST(Run, TwistFollowsAWristTurningAboutTheCable) {
  const RunResult result = run_job(parse_job(turning_wrist_job(""), "wrist.yaml"));
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  const StepResult& mounted =
      *std::find_if(result.steps.begin(), result.steps.end(),
                    [](const StepResult& s) { return s.phase == Phase::kMotion; });
  EXPECT_NEAR(mounted.cables[0].sections.back().twist_angle_rad, 0.0, 1e-9);
  const CableStepResult& end = result.steps.back().cables[0];
  const double turn = 2.0 * M_PI;
  EXPECT_NEAR(end.sections.back().twist_angle_rad - end.sections.front().twist_angle_rad, turn,
              1e-8 * turn);
  const double torque = 0.3 * turn / 0.8;
  for (const SectionSample& s : end.sections) EXPECT_NEAR(s.torque_Nm, torque, 1e-8 * torque);
  EXPECT_NEAR(end.reactions[1].torque_Nm, torque, 1e-8 * torque);
  // At every step the twist is the joint's turn so far: it follows the joint (in degrees in
  // the results), not just at the end.
  for (const StepResult& step : result.steps) {
    if (step.phase != Phase::kMotion) continue;
    const std::vector<SectionSample>& sections = step.cables[0].sections;
    EXPECT_NEAR(sections.back().twist_angle_rad - sections.front().twist_angle_rad,
                step.joints[0] * M_PI / 180.0, 1e-8 * turn)
        << "t = " << step.time_s;
  }
}

TEST(Run, SwivelLetsTheCableTurnFreely) {
  const RunResult result = run_job(parse_job(turning_wrist_job(", type: swivel"), "wrist.yaml"));
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  const CableStepResult& end = result.steps.back().cables[0];
  EXPECT_NEAR(end.sections.back().twist_angle_rad, 0.0, 1e-9);
  EXPECT_NEAR(end.reactions[1].torque_Nm, 0.0, 1e-9);
}

TEST(Run, HangingRopeIsACatenary) {
  const Job job = parse_job(rope_job(), "rope.yaml");
  const RunResult result = run_job(job);
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  const CableStepResult& rope = result.steps.back().cables[0];
  double lowest = 0.0;
  for (const auto& p : rope.nodes_W) lowest = std::min(lowest, p.z());
  const double sag = catenary_sag(1.0, 1.2);
  // Bending stiffness (bending length (EI/w)^(1/3) = 2 cm) and stretch shift it slightly.
  EXPECT_NEAR(-lowest, sag, 0.01 * sag);
  // The supports carry the weight: vertical reactions sum to w L.
  double vertical = 0.0;
  for (const ReactionResult& r : rope.reactions) vertical += r.force_N.z();
  EXPECT_NEAR(vertical, 10.0 * 1.2, 1e-6 * 12.0);
  // Symmetric: both supports carry half.
  EXPECT_NEAR(rope.reactions[0].force_N.z(), rope.reactions[1].force_N.z(), 1e-6);
  // Phases in order: weight on the straight rope, init to the mounted span, motion step 0.
  EXPECT_EQ(result.steps.front().phase, Phase::kWeight);
  EXPECT_EQ(result.steps.back().phase, Phase::kMotion);
  EXPECT_EQ(result.summary.steps, static_cast<int>(result.steps.size()));
}

TEST(Run, TooCoarseStepsStillFinishThroughCutbacks) {
  // One step for a large swing of the end: Newton cannot make it at once, the cutback can.
  const std::string path =
      R"(path: [{time: 0, position: [1, 0, 0]}, {time: 1, position: [0.2, 0.3, 0.6]}])";
  const Job job = parse_job(rope_job(path, "trajectory: {steps: 1}\n"), "rope.yaml");
  const RunResult result = run_job(job);
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  EXPECT_GT(result.steps.back().cutbacks, 0);
  const Eigen::Vector3d end = result.steps.back().cables[0].nodes_W.back();
  EXPECT_LT((end - Eigen::Vector3d(0.2, 0.3, 0.6)).norm(), 1e-9);
}

TEST(Run, AFailingStepKeepsEveryConvergedStep) {
  const std::string path =
      R"(path: [{time: 0, position: [1, 0, 0]}, {time: 1, position: [0.2, 0.3, 0.6]}])";
  const Job job = parse_job(rope_job(path, "trajectory: {steps: 1}\n") + "", "rope.yaml");
  Job strict = job;
  // Without cutbacks the mounting (the rope's ends come 0.2 m closer in 10 steps while it
  // hangs) cannot converge; the weight steps on the straight rope can.
  strict.solver.max_cutbacks = 0;
  strict.solver.snap_iterations = 0;
  const RunResult result = run_job(strict);
  ASSERT_FALSE(result.summary.ok);
  EXPECT_NE(result.summary.failure.find("cable 'rope' did not converge"), std::string::npos);
  ASSERT_FALSE(result.steps.empty());
  for (const StepResult& step : result.steps) EXPECT_NE(step.phase, Phase::kMotion);
  EXPECT_EQ(result.summary.steps, static_cast<int>(result.steps.size()));
  // Whatever converged is kept, in order, and the failure names the next step.
  EXPECT_NE(result.summary.failure.find("step " + std::to_string(result.steps.size())),
            std::string::npos);
  // The failed step's Newton iterations count in the summary (at least one attempt of
  // max_iterations), and the message says how many were spent.
  int kept_iterations = 0;
  for (const StepResult& step : result.steps) kept_iterations += step.iterations;
  EXPECT_GE(result.summary.newton_iterations, kept_iterations + strict.solver.max_iterations);
  const std::string spent =
      std::to_string(result.summary.newton_iterations - kept_iterations) + " Newton iterations";
  EXPECT_NE(result.summary.failure.find(spent), std::string::npos) << result.summary.failure;
}

TEST(Run, SameJobGivesTheSameResultsBitForBit) {
  const Job job = parse_job(rope_job(), "rope.yaml");
  nlohmann::json a = nlohmann::json::parse(results_json(job, run_job(job)));
  nlohmann::json b = nlohmann::json::parse(results_json(job, run_job(job)));
  a["summary"].erase("solve_seconds");
  b["summary"].erase("solve_seconds");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(Run, ResultsRoundTripThroughJson) {
  const Job job = parse_job(rope_job(), "rope.yaml");
  const RunResult result = run_job(job);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "wiresim_results_roundtrip.json";
  {
    std::ofstream out(path);
    out << results_json(job, result);
  }
  const RunResult back = read_results(path).run;
  std::filesystem::remove(path);
  ASSERT_EQ(back.steps.size(), result.steps.size());
  const CableStepResult& x = result.steps.back().cables[0];
  const CableStepResult& y = back.steps.back().cables[0];
  ASSERT_EQ(x.nodes_W.size(), y.nodes_W.size());
  for (size_t i = 0; i < x.nodes_W.size(); ++i) EXPECT_EQ(x.nodes_W[i], y.nodes_W[i]);
  ASSERT_EQ(x.sections.size(), y.sections.size());
  for (size_t i = 0; i < x.sections.size(); ++i) {
    EXPECT_EQ(x.sections[i].stress_max_Pa, y.sections[i].stress_max_Pa);
    EXPECT_EQ(x.sections[i].bend_radius_m, y.sections[i].bend_radius_m);
  }
  const std::vector<double> node_s = cable_node_s(job.cables[0]);
  EXPECT_EQ(cable_step_metrics(job.cables[0], result.steps.back(), x, node_s).max_stress_Pa.value,
            cable_step_metrics(job.cables[0], back.steps.back(), y, node_s).max_stress_Pa.value);
  // The first weight step starts straight: infinite bend radii go out as null and come back.
  const SectionSample& straight = back.steps.front().cables[0].sections.front();
  EXPECT_EQ(straight.bend_radius_m, result.steps.front().cables[0].sections.front().bend_radius_m);
  EXPECT_EQ(back.summary.steps, result.summary.steps);
}

}  // namespace
}  // namespace wiresim
