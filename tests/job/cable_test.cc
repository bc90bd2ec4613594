// A cable's own checks: section values, attachments (order of s, tangents, reach), loads,
// contact body references and limits.
#include <numbers>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::kWorldJob;

std::string world_job_with(std::string_view from, std::string_view to) {
  return test::with(kWorldJob, from, to);
}

// kWorldJob with three attachments; the middle one on line 8.
std::string three_attachments(std::string_view middle, std::string_view last = "[1.5, 0, 0]") {
  return world_job_with(
      "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
      "      - " + std::string(middle) + "\n      - {position: " + std::string(last) + "}\n");
}

TEST(JobCable, NegativeRadius) {
  expect_single_error(world_job_with("radius: 0.01", "radius: -0.01"), 4, 13, "cables[0].radius",
                      "must be positive, got -0.01");
}

TEST(JobCable, ShorterThanTheDistanceBetweenItsEnds) {
  expect_single_error(world_job_with("[1, 0, 0], tangent", "[3, 0, 0], tangent"), 3, 13,
                      "cables[0].length",
                      "is 2 m long, but they are 3 m apart when the motion starts");
}

TEST(JobCable, IntermediateSegmentTooShortPointsAtItsS) {
  expect_single_error(three_attachments("{position: [1, 0, 0], s: 0.5}"), 8, 34,
                      "cables[0].attachments[1].s",
                      "the cable between 'attachment_0' (s = 0 m) and 'attachment_1' (s = 0.5 m) "
                      "is 0.5 m long, but they are 1 m apart");
}

TEST(JobCable, FewerElementsThanSpansBetweenTheAttachments) {
  // Held at s = 0, 1 and 2 m: two spans, and the mesh has a node at every attachment.
  const std::string job = test::with(three_attachments("{position: [1, 0, 0], s: 1}"),
                                     "    length: 2\n", "    length: 2\n    elements: 1\n");
  expect_single_error(job, 4, 15, "cables[0].elements",
                      "1 element(s) cannot mesh the 2 spans between the attachments and the ends "
                      "(the mesh has a node at every attachment): use at least 2");
}

TEST(JobCable, ZeroTangent) {
  expect_single_error(
      world_job_with("[0, 0, 0], tangent: [1, 0, 0]", "[0, 0, 0], tangent: [0, 0, 0]"), 7, 40,
      "cables[0].attachments[0].tangent", "must be a non-zero direction");
}

TEST(JobCable, TangentIsNormalised) {
  const Job job =
      parse_job(world_job_with("[0, 0, 0], tangent: [1, 0, 0]", "[0, 0, 0], tangent: [3, 4, 0]"),
                "good.yaml");
  EXPECT_TRUE(
      job.cables[0].attachments[0].tangent_L->isApprox(Eigen::Vector3d(0.6, 0.8, 0), 1e-15));
}

TEST(JobCable, ArcLengthsMustIncrease) {
  expect_single_error(three_attachments("{position: [0.5, 0, 0], s: 1.5}", "[1, 0, 0], s: 1.0"), 9,
                      34, "cables[0].attachments[2].s",
                      "s = 1 m is not after the previous attachment's s = 1.5 m");
}

TEST(JobCable, ArcLengthBeyondTheEnd) {
  expect_single_error(three_attachments("{position: [0.5, 0, 0], s: 2.5}"), 8, 36,
                      "cables[0].attachments[1].s",
                      "s = 2.5 m lies beyond the cable's end (length 2 m)");
}

TEST(JobCable, IntermediateAttachmentNeedsS) {
  expect_single_error(three_attachments("{position: [0.5, 0, 0]}"), 8, 9,
                      "cables[0].attachments[1]",
                      "an attachment between the first and the last needs 's'");
}

TEST(JobCable, AtLeastOneAttachment) {
  expect_single_error(world_job_with("    attachments:\n      - {position: [0, 0, 0], tangent: "
                                     "[1, 0, 0]}\n      - {position: [1, 0, 0], tangent: [1, 0, "
                                     "0]}\n",
                                     "    attachments: []\n"),
                      6, 18, "cables[0].attachments", "a cable needs at least one attachment");
}

// One clamp: a free end (a hose hanging from the tool), at s = 0 unless written.
TEST(JobCable, OneClampLeavesAFreeEnd) {
  const Job job = parse_job(
      world_job_with("      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n", ""), "a.yaml");
  ASSERT_EQ(job.cables[0].attachments.size(), 1u);
  EXPECT_EQ(job.cables[0].attachments[0].kind, AttachmentKind::kClamp);
  EXPECT_EQ(job.cables[0].attachments[0].s_m, 0.0);
  const Job at_end =
      parse_job(world_job_with("      - {position: [0, 0, 0], tangent: [1, 0, 0]}\n"
                               "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
                               "      - {position: [0, 0, 0], tangent: [1, 0, 0], s: 2}\n"),
                "a.yaml");
  EXPECT_EQ(at_end.cables[0].attachments[0].s_m, 2.0);
}

TEST(JobCable, ALonePinIsRefused) {
  expect_single_error(world_job_with("      - {position: [0, 0, 0], tangent: [1, 0, 0]}\n"
                                     "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
                                     "      - {position: [0, 0, 0]}\n"),
                      7, 9, "cables[0].attachments[0]",
                      "a cable with one attachment hangs from it, so it must be a clamp ('type: "
                      "clamp' with a 'tangent'): a lone pin would let the cable swing freely");
}

TEST(JobCable, ALoneSwivelIsRefusedAtItsType) {
  expect_single_error(
      world_job_with("      - {position: [0, 0, 0], tangent: [1, 0, 0]}\n"
                     "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
                     "      - {position: [0, 0, 0], tangent: [1, 0, 0], type: swivel}\n"),
      7, 57, "cables[0].attachments[0].type", "a lone swivel would let the cable turn freely");
}

TEST(JobCable, StiffnessMissing) {
  expect_single_error(world_job_with("    youngs_modulus: 1.0e9\n", "    axial_stiffness: 1.0e4\n"),
                      2, 5, "cables[0]",
                      "give 'youngs_modulus', or both 'axial_stiffness' and 'bending_stiffness'");
}

TEST(JobCable, StiffnessesGivenDirectlyAndMassPerLength) {
  const Job job =
      parse_job(world_job_with("    youngs_modulus: 1.0e9\n",
                               "    axial_stiffness: 1.0e4\n    bending_stiffness: 2.0\n"
                               "    mass_per_length: 2\n"),
                "good.yaml");
  const CableSpec& c = job.cables[0];
  EXPECT_EQ(c.axial_stiffness_N, 1.0e4);
  EXPECT_EQ(c.bending_stiffness_Nm2, 2.0);
  EXPECT_DOUBLE_EQ(c.weight_per_length_N_m, 2 * 9.81);
}

TEST(JobCable, OneStiffnessOverridesItsPartOfTheModulus) {
  const Job job =
      parse_job(world_job_with("    youngs_modulus: 1.0e9\n",
                               "    youngs_modulus: 1.0e9\n    bending_stiffness: 2.0\n"),
                "good.yaml");
  const CableSpec& c = job.cables[0];
  const Section section = cable_section(c);
  const double area = std::numbers::pi * c.radius_m * c.radius_m;
  EXPECT_DOUBLE_EQ(section.axial_stiffness_N, 1.0e9 * area);
  EXPECT_DOUBLE_EQ(section.bending_stiffness_Nm2, 2.0);
  // Stresses on the solid circle, whatever gave the stiffnesses.
  EXPECT_DOUBLE_EQ(section.area_m2, area);
  EXPECT_DOUBLE_EQ(section.second_moment_m4, area * c.radius_m * c.radius_m / 4.0);
}

TEST(JobCable, WeightGivenTwice) {
  expect_single_error(
      world_job_with("    radius: 0.01\n",
                     "    radius: 0.01\n    weight_per_length: 5\n    mass_per_length: 1\n"),
      6, 22, "cables[0].mass_per_length",
      "give only one of 'weight_per_length' or 'mass_per_length'");
}

TEST(JobCable, RadiusAndDiameterTogether) {
  expect_single_error(
      world_job_with("    radius: 0.01\n", "    radius: 0.01\n    diameter: 0.02\n"), 5, 15,
      "cables[0].diameter", "give only one of 'radius' or 'diameter'");
}

TEST(JobCable, DuplicateAttachmentNames) {
  const std::string yaml =
      test::with(world_job_with("{position: [0, 0, 0]", "{name: a, position: [0, 0, 0]"),
                 "{position: [1, 0, 0]", "{name: a, position: [1, 0, 0]");
  expect_single_error(yaml, 8, 16, "cables[0].attachments[1].name",
                      "attachment name 'a' is used twice in this cable");
}

TEST(JobCable, DuplicateCableNames) {
  const std::string second(kWorldJob.substr(std::string_view("cables:\n").size()));
  expect_single_error(std::string(kWorldJob) + second, 9, 11, "cables[1].name",
                      "cable name 'c' is used twice");
}

TEST(JobCable, PointLoadBeyondTheEnd) {
  expect_single_error(std::string(kWorldJob) + "    loads: {point: [{s: 3, force: [0, 0, -1]}]}\n",
                      9, 25, "cables[0].loads.point[0].s", "s = 3 m lies beyond the cable's end");
}

TEST(JobCable, PointMomentNotANumber) {
  expect_single_error(std::string(kWorldJob) + "    loads: {point: [{s: 1, moment: [0, x, 1]}]}\n",
                      9, 40, "cables[0].loads.point[0].moment[1]", "expected a number");
}

TEST(JobCable, PointLoadWithNeitherForceNorMoment) {
  expect_single_error(std::string(kWorldJob) + "    loads: {point: [{s: 1}]}\n", 9, 21,
                      "cables[0].loads.point[0]",
                      "a point load needs 'force' (N), 'moment' (N m) or both");
}

TEST(JobCable, PointMomentBeyondItsBounds) {
  expect_single_error(
      std::string(kWorldJob) + "    loads: {point: [{s: 1, moment: [0, 0, 2e9]}]}\n", 9, 43,
      "cables[0].loads.point[0].moment[2]", "must be at most 1e+09 N m, got 2e9");
}

TEST(JobCable, PointMomentBeyondTheEnd) {
  expect_single_error(
      std::string(kWorldJob) + "    loads: {point: [{s: 2.5, moment: [0, 0, 1]}]}\n", 9, 25,
      "cables[0].loads.point[0].s", "s = 2.5 m lies beyond the cable's end");
}

// Each point load adds a span to mesh: attachments at the ends (s = 0 and 2 m) and a load in
// between need two elements.
TEST(JobCable, PointLoadsCountAsSpans) {
  const std::string job =
      test::with(std::string(kWorldJob), "    length: 2\n", "    length: 2\n    elements: 1\n") +
      "    loads: {point: [{s: 0.5, force: [0, 0, 1]}]}\n";
  expect_single_error(job, 4, 15, "cables[0].elements",
                      "1 element(s) cannot mesh the 2 spans between the attachments, point loads "
                      "and the ends (the mesh has a node at every attachment and point load): use "
                      "at least 2");
}

TEST(JobCable, LoadsInSi) {
  const Job job = parse_job(std::string(kWorldJob) +
                                "    loads:\n      line: [[0, 0, -1], [1, 0, 0]]\n"
                                "      point: [{s: 1.5, force: [0, 0, -10]}]\n",
                            "good.yaml");
  const CableSpec& c = job.cables[0];
  ASSERT_EQ(c.line_loads.size(), 2u);
  EXPECT_EQ(c.line_loads[1].force_per_length_N_m, Eigen::Vector3d(1, 0, 0));
  ASSERT_EQ(c.point_loads.size(), 1u);
  EXPECT_EQ(c.point_loads[0].s_m, 1.5);
  EXPECT_EQ(c.point_loads[0].force_N, Eigen::Vector3d(0, 0, -10));
  EXPECT_EQ(c.point_loads[0].moment_Nm, Eigen::Vector3d::Zero());
}

TEST(JobCable, PointMomentsWithAndWithoutForce) {
  const Job job =
      parse_job(std::string(kWorldJob) +
                    "    loads: {point: [{s: 2, moment: [0, 0, 3]},\n"
                    "                    {s: 0.5, force: [1, 0, 0], moment: [1, 2, 3]}]}\n",
                "good.yaml");
  const CableSpec& c = job.cables[0];
  ASSERT_EQ(c.point_loads.size(), 2u);
  EXPECT_EQ(c.point_loads[0].s_m, 2.0);
  EXPECT_EQ(c.point_loads[0].force_N, Eigen::Vector3d::Zero());
  EXPECT_EQ(c.point_loads[0].moment_Nm, Eigen::Vector3d(0, 0, 3));
  EXPECT_EQ(c.point_loads[1].force_N, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(c.point_loads[1].moment_Nm, Eigen::Vector3d(1, 2, 3));
}

TEST(JobCableContact, UnknownBodySuggestsTheNearest) {
  const std::string yaml = std::string(kWorldJob) +
                           "    contact: {bodies: [flor]}\n"
                           "bodies:\n  - {name: floor, plane: {normal: [0, 0, 1]}}\n";
  expect_single_error(yaml, 9, 24, "cables[0].contact.bodies[0]",
                      "there is no body named 'flor' (did you mean 'floor'?)");
}

TEST(JobCableContact, EmptyBodyList) {
  expect_single_error(std::string(kWorldJob) + "    contact: {bodies: []}\n", 9, 23,
                      "cables[0].contact.bodies", "use 'enabled: false' instead");
}

TEST(JobCableContact, IgnoreNearAttachmentsIsAutoOrALength) {
  expect_single_error(std::string(kWorldJob) + "    contact: {ignore_near_attachments: near}\n", 9,
                      40, "cables[0].contact.ignore_near_attachments",
                      "expected 'auto' or a length, got a string 'near'");
}

TEST(JobLimits, BadMultipleOfDiameter) {
  expect_single_error(std::string(kWorldJob) + "limits: {min_bend_radius: 10x}\n", 9, 27,
                      "limits.min_bend_radius",
                      "expected a length or a multiple of the cable diameter such as '10d', got a "
                      "string '10x'");
}

TEST(JobLimits, TautnessAboveOne) {
  expect_single_error(std::string(kWorldJob) + "limits: {max_tautness: 1.2}\n", 9, 24,
                      "limits.max_tautness", "must be at most 1");
}

TEST(JobLimits, CableOverridesAndClears) {
  const Job job =
      parse_job(std::string(kWorldJob) +
                    "    limits: {max_stress: off, min_bend_radius: 5d}\n"
                    "limits: {max_stress: 5.0e6, min_bend_radius: 0.5, max_strain: 0.01}\n",
                "good.yaml");
  EXPECT_EQ(job.limits.max_stress_Pa, 5.0e6);
  EXPECT_EQ(job.limits.min_bend_radius_m, 0.5);
  const LimitsSpec& c = job.cables[0].limits;
  EXPECT_FALSE(c.max_stress_Pa);
  EXPECT_EQ(c.max_strain, 0.01);  // inherited
  EXPECT_EQ(c.min_bend_radius_diameters, 5.0);
  EXPECT_DOUBLE_EQ(*c.min_bend_radius_m, 5 * 0.02);
}

}  // namespace
}  // namespace wiresim
