// How attachments hold the cable: `type: clamp | pin | swivel` (without it a tangent makes a clamp,
// none a pin), `roll` of a clamp in the job's angle unit, and the errors of combinations that
// say two different things.
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::kWorldJob;

constexpr double kPi = std::numbers::pi;

// kWorldJob whose first attachment (line 7, its mapping from column 9) is `attachment`.
std::string first(std::string_view attachment) {
  return test::with(kWorldJob, "{position: [0, 0, 0], tangent: [1, 0, 0]}", attachment);
}

AttachmentSpec first_of(const std::string& yaml) {
  return parse_job(yaml, "good.yaml").cables.at(0).attachments.at(0);
}

TEST(JobAttachmentKinds, WithoutATypeATangentMakesAClampAndNoneAPin) {
  const Job job = parse_job(first("{position: [0, 0, 0]}"), "good.yaml");
  EXPECT_EQ(job.cables[0].attachments[0].kind, AttachmentKind::kPin);
  EXPECT_FALSE(job.cables[0].attachments[0].tangent_L);
  EXPECT_EQ(job.cables[0].attachments[1].kind, AttachmentKind::kClamp);
  EXPECT_EQ(job.cables[0].attachments[1].roll_rad, 0.0);
}

TEST(JobAttachmentKinds, ExplicitTypes) {
  const AttachmentSpec swivel =
      first_of(first("{type: swivel, position: [0, 0, 0], tangent: [0, 2, 0]}"));
  EXPECT_EQ(swivel.kind, AttachmentKind::kSwivel);
  ASSERT_TRUE(swivel.tangent_L);
  EXPECT_EQ(*swivel.tangent_L, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(first_of(first("{type: clamp, position: [0, 0, 0], tangent: [1, 0, 0]}")).kind,
            AttachmentKind::kClamp);
  EXPECT_EQ(first_of(first("{type: pin, position: [0, 0, 0]}")).kind, AttachmentKind::kPin);
}

TEST(JobAttachmentKinds, RollIsInTheJobsAngleUnit) {
  const std::string clamp = "{position: [0, 0, 0], tangent: [1, 0, 0], roll: 90}";
  EXPECT_NEAR(first_of(first(clamp)).roll_rad, kPi / 2, 1e-15);
  EXPECT_NEAR(
      first_of(first("{type: clamp, position: [0, 0, 0], tangent: [1, 0, 0], roll: -30}")).roll_rad,
      -kPi / 6, 1e-15);
  EXPECT_EQ(first_of("units: {angle: rad}\n" + first(clamp)).roll_rad, 90.0);
  EXPECT_EQ(first_of("units: {angle: rad}\n" +
                     first("{position: [0, 0, 0], tangent: [1, 0, 0], roll: 0.25}"))
                .roll_rad,
            0.25);
}

TEST(JobAttachmentKinds, RollWithinAThousandTurns) {
  expect_single_error(first("{position: [0, 0, 0], tangent: [1, 0, 0], roll: 360001}"), 7, 57,
                      "cables[0].attachments[0].roll", "must be at most 360000 deg, got 360001");
  expect_single_error(first("{position: [0, 0, 0], tangent: [1, 0, 0], roll: .nan}"), 7, 57,
                      "cables[0].attachments[0].roll", "must be a finite number");
}

TEST(JobAttachmentKinds, UnknownTypeSuggestsTheNearest) {
  expect_single_error(first("{type: clmap, position: [0, 0, 0], tangent: [1, 0, 0]}"), 7, 16,
                      "cables[0].attachments[0].type",
                      "'clmap' is not one of 'clamp', 'pin', 'swivel', 'guide', 'ring' or "
                      "'retraction' (did you mean 'clamp'?)");
  expect_single_error(first("{type: hinge, position: [0, 0, 0]}"), 7, 16,
                      "cables[0].attachments[0].type",
                      "'hinge' is not one of 'clamp', 'pin', 'swivel', 'guide', 'ring' or "
                      "'retraction'");
}

TEST(JobAttachmentKinds, ClampAndSwivelNeedATangent) {
  expect_single_error(first("{type: swivel, position: [0, 0, 0]}"), 7, 16,
                      "cables[0].attachments[0].type",
                      "a swivel holds the tangent direction: give 'tangent'");
  expect_single_error(first("{type: clamp, position: [0, 0, 0]}"), 7, 16,
                      "cables[0].attachments[0].type",
                      "a clamp holds the tangent direction: give 'tangent'");
}

TEST(JobAttachmentKinds, PinTakesNoTangent) {
  expect_single_error(first("{type: pin, position: [0, 0, 0], tangent: [1, 0, 0]}"), 7, 16,
                      "cables[0].attachments[0].type",
                      "a pin holds the position only: remove the tangent, or use 'type: clamp' "
                      "or 'type: swivel', which hold it");
}

TEST(JobAttachmentKinds, RollOnlyOnAClamp) {
  expect_single_error(first("{type: pin, position: [0, 0, 0], roll: 10}"), 7, 48,
                      "cables[0].attachments[0].roll",
                      "a pin lets the cable turn about its axis, so there is nothing to roll: "
                      "'roll' is for clamps");
  expect_single_error(first("{position: [0, 0, 0], roll: 10}"), 7, 37,
                      "cables[0].attachments[0].roll",
                      "an attachment without a tangent (a pin) lets the cable turn about its "
                      "axis, so there is nothing to roll");
  expect_single_error(first("{type: swivel, position: [0, 0, 0], tangent: [1, 0, 0], roll: 10}"), 7,
                      71, "cables[0].attachments[0].roll",
                      "a swivel lets the cable turn about its axis, so there is nothing to roll");
}

// World attachments moving along a path: the second attachment (line 8), a 2 s motion.
std::string moving(std::string_view attachment) {
  return test::with(kWorldJob, "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
                    "      - " + std::string(attachment) + "\n") +
         "trajectory: {steps: 4}\n";
}

constexpr std::string_view kTangentPath =
    "path: [{time: 0, position: [1, 0, 0], tangent: [1, 0, 0]}, "
    "{time: 2, position: [1, 1, 0], tangent: [0, 1, 0]}]";
constexpr std::string_view kPinPath =
    "path: [{time: 0, position: [1, 0, 0]}, {time: 2, position: [1, 1, 0]}]";

TEST(JobAttachmentKinds, PathAttachmentsTakeTypeAndRoll) {
  const Job swivel =
      parse_job(moving("{type: swivel, " + std::string(kTangentPath) + "}"), "good.yaml");
  EXPECT_EQ(swivel.cables[0].attachments[1].kind, AttachmentKind::kSwivel);
  const Job clamp = parse_job(moving("{roll: 45, " + std::string(kTangentPath) + "}"), "good.yaml");
  EXPECT_EQ(clamp.cables[0].attachments[1].kind, AttachmentKind::kClamp);
  EXPECT_NEAR(clamp.cables[0].attachments[1].roll_rad, kPi / 4, 1e-15);
  const Job pin = parse_job(moving("{" + std::string(kPinPath) + "}"), "good.yaml");
  EXPECT_EQ(pin.cables[0].attachments[1].kind, AttachmentKind::kPin);
}

TEST(JobAttachmentKinds, PathAttachmentKindMustMatchItsTangents) {
  expect_single_error(moving("{type: swivel, " + std::string(kPinPath) + "}"), 8, 16,
                      "cables[0].attachments[1].type",
                      "a swivel holds the tangent direction: give 'tangent' in every path key");
  expect_single_error(moving("{type: pin, " + std::string(kTangentPath) + "}"), 8, 16,
                      "cables[0].attachments[1].type",
                      "a pin holds the position only: remove the tangents of the path keys");
  expect_single_error(moving("{roll: 5, " + std::string(kPinPath) + "}"), 8, 16,
                      "cables[0].attachments[1].roll",
                      "an attachment without a tangent (a pin) lets the cable turn about its axis");
}

}  // namespace
}  // namespace wiresim
