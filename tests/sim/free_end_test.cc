// Cables with a free end (one clamp) and point loads, through the job loader and the run, against
// closed forms: a cantilever under a tip moment and a tip torque, a moment between two clamps, a
// hanging and a sagging hose, a point force between the nodes of the mesh it would have had
// without it.
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "job/cable_mesh.h"
#include "job/load_job.h"
#include "sim/run.h"

namespace wiresim {
namespace {

constexpr double kLength_m = 1.0;
constexpr double kBendingStiffness_Nm2 = 2.0;

// A cable of length 1 m clamped at s = 0 at the origin, leaving along +x; no weight unless given.
std::string cantilever_job(const std::string& model, int elements, const std::string& loads,
                           double weight_N_m = 0.0, const std::string& tangent = "[1, 0, 0]") {
  return fmt::format(R"(
name: cantilever
gravity: [0, 0, -1]
cables:
  - name: hose
    model: {}
    length: {}
    radius: 0.01
    axial_stiffness: 1.0e7
    bending_stiffness: {}
    weight_per_length: {}
    elements: {}
    attachments:
      - {{name: tool, position: [0, 0, 0], tangent: {}}}
    loads: {}
    contact: {{enabled: false}}
solver: {{init_steps: 4, weight_steps: 10}}
render: {{enabled: false}}
)",
                     model, kLength_m, kBendingStiffness_Nm2, weight_N_m, elements, tangent, loads);
}

RunResult run_yaml(const std::string& yaml) {
  const Job job = parse_job(yaml, "free_end.yaml");
  RunResult result = run_job(job);
  EXPECT_TRUE(result.summary.ok) << result.summary.failure;
  return result;
}

// Largest distance of the nodes of the last step from the arc s -> (R sin(s/R), R (1 - cos(s/R)))
// that a tip moment M about +z rolls the cantilever into, R = EI / M; and of the nodal tangents
// from the arc's unit tangents.
struct ArcError {
  double position_m = 0.0;
  double tangent = 0.0;
  double moment_Nm = 0.0;
};
ArcError arc_error(const std::string& model, int elements, double angle_rad) {
  const double moment_Nm = kBendingStiffness_Nm2 * angle_rad / kLength_m;
  const std::string yaml =
      cantilever_job(model, elements,
                     fmt::format("{{point: [{{s: {}, moment: [0, 0, {}]}}]}}", kLength_m,
                                 fmt::format("{:.17g}", moment_Nm)));
  const RunResult result = run_yaml(yaml);
  if (result.steps.empty()) return {1.0, 1.0};
  const Job job = parse_job(yaml, "free_end.yaml");
  const std::vector<double> node_s = cable_node_s(job.cables[0]);
  const CableStepResult& cable = result.steps.back().cables[0];
  const double radius_m = kBendingStiffness_Nm2 / moment_Nm;
  ArcError error;
  for (size_t i = 0; i < node_s.size(); ++i) {
    const double phi = node_s[i] / radius_m;
    const Eigen::Vector3d on_arc(radius_m * std::sin(phi), radius_m * (1.0 - std::cos(phi)), 0.0);
    const Eigen::Vector3d tangent(std::cos(phi), std::sin(phi), 0.0);
    error.position_m = std::max(error.position_m, (cable.nodes_W[i] - on_arc).norm());
    error.tangent = std::max(error.tangent, (cable.tangents_W[i].normalized() - tangent).norm());
  }
  // The section moment is EI / R everywhere: the free end carries the applied moment. The
  // elements' curvature, a second derivative of their cubics, is only O(h^2) accurate: it is
  // within (theta / n)^2 / 12 of it (measured: 7.3e-4 M for 16 elements, 2.9e-3 M for 8).
  const double phi_element = angle_rad / elements;
  for (const SectionSample& s : cable.sections) {
    error.moment_Nm = std::max(error.moment_Nm, std::abs(s.bending_moment_Nm - moment_Nm));
    EXPECT_NEAR(s.bending_moment_Nm, moment_Nm, phi_element * phi_element / 10.0 * moment_Nm)
        << model << " s = " << s.s_m;
  }
  return error;
}

// Tip moment M = EI theta / L normal to the cable: the cantilever rolls into an arc of radius
// EI / M and angle theta (here 1.5 rad). The mesh's cubic Hermite elements cannot hold a circle
// exactly: the error of their positions falls as h^4, so halving the elements divides it by 16
// (measured: 3.7e-6 m with 8 elements, 2.3e-7 m with 16), and the moment's as h^2, by 4.
void expect_rolls_into_arc(const std::string& model) {
  constexpr double kAngle_rad = 1.5;
  const ArcError coarse = arc_error(model, 8, kAngle_rad);
  const ArcError fine = arc_error(model, 16, kAngle_rad);
  EXPECT_LT(fine.position_m, 3e-7 * kLength_m) << model;
  EXPECT_LT(fine.tangent, 6e-7) << model;
  EXPECT_NEAR(coarse.position_m / fine.position_m, 16.0, 1.0) << model << ": not h^4";
  EXPECT_NEAR(coarse.moment_Nm / fine.moment_Nm, 4.0, 0.25) << model << ": not h^2";
}

TEST(FreeEnd, TipMomentRollsTheTorsionFreeCantileverIntoAnArc) {
  expect_rolls_into_arc("torsion_free");
}

TEST(FreeEnd, TipMomentRollsTheCantileverWithTorsionIntoAnArc) {
  expect_rolls_into_arc("torsion");
}

// A tip moment along the cable of the rod with torsion: pure torsion, the twist rate T / GJ all
// along it and the tip turned by T L / GJ (the triad law applies exactly T while the tip turns
// about the moment's axis); the clamp takes the torque.
TEST(FreeEnd, TipTorqueTwistsTheCableWithTorsion) {
  constexpr double kTorque_Nm = 0.5;
  const std::string yaml = cantilever_job(
      "torsion", 8,
      fmt::format("{{point: [{{s: {}, moment: [{}, 0, 0]}}]}}", kLength_m, kTorque_Nm));
  const Job job = parse_job(yaml, "free_end.yaml");
  const double gj = cable_torsional_stiffness(job.cables[0]);
  const RunResult result = run_yaml(yaml);
  ASSERT_FALSE(result.steps.empty());
  const CableStepResult& cable = result.steps.back().cables[0];
  for (const SectionSample& s : cable.sections) {
    EXPECT_NEAR(s.torque_Nm, kTorque_Nm, 1e-9 * kTorque_Nm) << s.s_m;
    EXPECT_NEAR(s.twist_rate_radpm, kTorque_Nm / gj, 1e-9 * kTorque_Nm / gj) << s.s_m;
    EXPECT_NEAR(s.bending_moment_Nm, 0.0, 1e-9 * kTorque_Nm) << s.s_m;
  }
  EXPECT_NEAR(cable.sections.back().twist_angle_rad, kTorque_Nm * kLength_m / gj,
              1e-9 * kTorque_Nm * kLength_m / gj);
  EXPECT_NEAR(cable.reactions[0].torque_Nm, -kTorque_Nm, 1e-9 * kTorque_Nm);
  for (size_t i = 0; i < cable.nodes_W.size(); ++i) {
    EXPECT_NEAR(cable.nodes_W[i].tail<2>().norm(), 0.0, 1e-12) << i;  // it stays straight
  }
}

// A moment M in the middle of a cable clamped at both ends (2 m apart, the cable 2 m long and
// straight): by antisymmetry each half is a beam fixed at its far end and pinned under M / 2 at
// the middle, which turns there by (M / 2) (L / 2) / (4 EI) = M L / (16 EI). The turn is 1e-5 rad:
// between fixed ends bending stretches the cable, and the tension that stiffens it grows as the
// turn squared (1.1 % stiffer at 1e-3 rad, measured), so linear theory, for which the cubic
// elements are exact, holds to 1e-5 only for so small a turn.
TEST(FreeEnd, PointMomentBetweenTwoClampsTurnsTheMiddle) {
  constexpr double kSpan_m = 2.0;
  constexpr double kTurn_rad = 1e-5;
  constexpr double kMoment_Nm = 16.0 * kBendingStiffness_Nm2 * kTurn_rad / kSpan_m;
  constexpr int kElements = 8;
  for (const std::string model : {"torsion", "torsion_free"}) {
    const std::string yaml = fmt::format(R"(
gravity: [0, 0, -1]
cables:
  - name: beam
    model: {}
    length: {}
    radius: 0.01
    axial_stiffness: 1.0e7
    bending_stiffness: {}
    weight_per_length: 0
    elements: {}
    attachments:
      - {{name: a, position: [0, 0, 0], tangent: [1, 0, 0]}}
      - {{name: b, position: [{}, 0, 0], tangent: [1, 0, 0]}}
    loads: {{point: [{{s: {}, moment: [0, 0, {:.17g}]}}]}}
    contact: {{enabled: false}}
render: {{enabled: false}}
)",
                                         model, kSpan_m, kBendingStiffness_Nm2, kElements, kSpan_m,
                                         0.5 * kSpan_m, kMoment_Nm);
    const RunResult result = run_yaml(yaml);
    ASSERT_FALSE(result.steps.empty());
    const CableStepResult& cable = result.steps.back().cables[0];
    const Eigen::Vector3d& t = cable.tangents_W[kElements / 2];  // s = 1 m
    EXPECT_NEAR(std::atan2(t.y(), t.x()), kTurn_rad, 1e-5 * kTurn_rad) << model;
    EXPECT_NEAR(cable.nodes_W[kElements / 2].norm() - 0.5 * kSpan_m, 0.0, 1e-9)
        << model;  // no deflection
    // The clamps' moments and the couple of their forces balance M.
    const Eigen::Vector3d total =
        cable.reactions[0].moment_Nm + cable.reactions[1].moment_Nm +
        (cable.nodes_W.back() - cable.nodes_W.front()).cross(cable.reactions[1].force_N);
    EXPECT_NEAR(total.z(), -kMoment_Nm, 1e-6 * kMoment_Nm) << model;
  }
}

// A hose hanging straight down from a clamp: the clamp carries the whole weight w L, the free end
// nothing; the hose stays straight, with the tension w (L - s) along it.
TEST(FreeEnd, HangingHoseHangsFromItsClamp) {
  constexpr double kWeight_N_m = 30.0;
  for (const std::string model : {"torsion", "torsion_free"}) {
    const RunResult result = run_yaml(cantilever_job(model, 12, "{}", kWeight_N_m, "[0, 0, -1]"));
    ASSERT_FALSE(result.steps.empty());
    const CableStepResult& cable = result.steps.back().cables[0];
    const double weight_N = kWeight_N_m * kLength_m;
    ASSERT_EQ(cable.reactions.size(), 1u);
    EXPECT_EQ(cable.reactions[0].attachment, "tool");
    EXPECT_NEAR(cable.reactions[0].force_N.z(), weight_N, 1e-9 * weight_N) << model;
    EXPECT_NEAR(cable.reactions[0].force_N.head<2>().norm(), 0.0, 1e-9 * weight_N) << model;
    EXPECT_NEAR(cable.reactions[0].moment_Nm.norm(), 0.0, 1e-9 * weight_N * kLength_m) << model;
    for (const SectionSample& s : cable.sections) {
      EXPECT_NEAR(s.axial_force_N, kWeight_N_m * (kLength_m - s.s_m), 1e-6 * weight_N)
          << model << " s = " << s.s_m;
      EXPECT_NEAR(s.bending_moment_Nm, 0.0, 1e-9 * weight_N * kLength_m) << model;
    }
    const SectionSample& tip = cable.sections.back();
    EXPECT_EQ(tip.s_m, kLength_m);
    EXPECT_NEAR(tip.axial_force_N, 0.0, 1e-6 * weight_N) << model;
    for (const Eigen::Vector3d& p : cable.nodes_W) {
      EXPECT_NEAR(p.head<2>().norm(), 0.0, 1e-12) << model;
    }
  }
}

// The same hose held horizontally sags under its weight: the clamp still carries exactly w L (the
// consistent loads add up to it), and the bending moment falls to zero at the free end (a natural
// boundary condition, which the cubic elements meet to within their error, O(h^2) of w L^2).
TEST(FreeEnd, HorizontalHoseSagsAndItsClampCarriesTheWeight) {
  constexpr double kWeight_N_m = 10.0;
  constexpr int kElements = 16;
  const RunResult result = run_yaml(cantilever_job("torsion", kElements, "{}", kWeight_N_m));
  ASSERT_FALSE(result.steps.empty());
  const CableStepResult& cable = result.steps.back().cables[0];
  const double weight_N = kWeight_N_m * kLength_m;
  EXPECT_NEAR(cable.reactions[0].force_N.z(), weight_N, 1e-9 * weight_N);
  EXPECT_NEAR(cable.reactions[0].force_N.head<2>().norm(), 0.0, 1e-9 * weight_N);
  EXPECT_LT(cable.nodes_W.back().z(), -0.1 * kLength_m);  // it really sags
  const double h = kLength_m / kElements;
  const double clamp_moment = cable.sections.front().bending_moment_Nm;
  EXPECT_GT(clamp_moment, 0.5 * kWeight_N_m * kLength_m * kLength_m * 0.5);
  EXPECT_LT(std::abs(cable.sections.back().bending_moment_Nm), kWeight_N_m * h * h);
  EXPECT_LT(std::abs(cable.sections.back().axial_force_N), kWeight_N_m * h);
}

// A point force at s = 0.7 m on a cantilever of 4 elements, whose mesh without the load would
// have nodes at 0, 0.25, 0.5, 0.75 and 1 m: the mesh puts a node at 0.7 m, and the cantilever,
// bent by a force small enough for linear theory, deflects as a beam loaded there:
// w(L) = F a^2 (3 L - a) / (6 EI). Snapped to the node at 0.75 m it would deflect 12 % more.
TEST(FreeEnd, PointForceActsAtItsArcLength) {
  constexpr double kAt_m = 0.7;
  constexpr double kForce_N = 1e-3;
  const std::string yaml = cantilever_job(
      "torsion", 4, fmt::format("{{point: [{{s: {}, force: [0, {}, 0]}}]}}", kAt_m, kForce_N));
  const Job job = parse_job(yaml, "free_end.yaml");
  const std::vector<double> node_s = cable_node_s(job.cables[0]);
  ASSERT_EQ(node_s.size(), 5u);
  EXPECT_EQ(node_s[3], kAt_m);  // 0, 0.233, 0.467, 0.7, 1: the longest element as short as can be
  const RunResult result = run_yaml(yaml);
  ASSERT_FALSE(result.steps.empty());
  const CableStepResult& cable = result.steps.back().cables[0];
  const double tip =
      kForce_N * kAt_m * kAt_m * (3.0 * kLength_m - kAt_m) / (6.0 * kBendingStiffness_Nm2);
  // Linear theory holds to O((w / L)^2) = 1e-8 here; the cubic elements are exact for it.
  EXPECT_NEAR(cable.nodes_W.back().y(), tip, 1e-6 * tip);
  // Beyond the load the cable is straight and unloaded.
  for (const SectionSample& s : cable.sections) {
    if (s.s_m > kAt_m + 1e-12) {
      EXPECT_NEAR(s.bending_moment_Nm, 0.0, 1e-9 * kForce_N) << s.s_m;
    }
  }
  EXPECT_NEAR(cable.reactions[0].force_N.y(), -kForce_N, 1e-9 * kForce_N);
}

}  // namespace
}  // namespace wiresim
