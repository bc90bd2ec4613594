// Guides and rings (`type: guide | ring`, `travel`, `swivel`): what they parse to, and the errors
// of travels that cannot be, at the key that says so.
#include <string>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::kWorldJob;

// kWorldJob with the middle attachment `middle` (line 8, its mapping from column 9) between the
// first clamp and a last one at (1.5, 0, 0), s = 2.
std::string job_with(std::string_view middle) {
  return test::with(
      kWorldJob, "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
      "      - " + std::string(middle) + "\n      - {position: [1.5, 0, 0], tangent: [1, 0, 0]}\n");
}

// Column of `what` within `middle` on line 8.
int column_of(std::string_view middle, std::string_view what) {
  return 9 + static_cast<int>(middle.find(what));
}

AttachmentSpec middle_of(std::string_view middle) {
  return parse_job(job_with(middle), "good.yaml").cables.at(0).attachments.at(1);
}

TEST(JobSlidingAttachments, GuideAndRingParse) {
  const AttachmentSpec guide = middle_of(
      "{type: guide, s: 1, position: [0.7, 0, 0], tangent: [0, 0, 2], travel: [-0.2, 0.3]}");
  EXPECT_EQ(guide.kind, AttachmentKind::kGuide);
  EXPECT_TRUE(is_sliding(guide.kind));
  ASSERT_TRUE(guide.tangent_L);
  EXPECT_EQ(*guide.tangent_L, Eigen::Vector3d(0, 0, 1));
  ASSERT_TRUE(guide.travel_min_m && guide.travel_max_m);
  EXPECT_EQ(*guide.travel_min_m, -0.2);
  EXPECT_EQ(*guide.travel_max_m, 0.3);
  const AttachmentSpec ring = middle_of("{type: ring, s: 1, position: [0.7, 0, 0]}");
  EXPECT_EQ(ring.kind, AttachmentKind::kRing);
  EXPECT_FALSE(ring.tangent_L);
  EXPECT_FALSE(ring.travel_min_m);
  EXPECT_FALSE(is_sliding(AttachmentKind::kSwivel));
}

TEST(JobSlidingAttachments, TravelMustBeAnIntervalAboutTheMounting) {
  const std::string reversed =
      "{type: guide, s: 1, position: [0.7, 0, 0], tangent: [1, 0, 0], travel: [0.3, -0.2]}";
  expect_single_error(job_with(reversed), 8, column_of(reversed, "[0.3"),
                      "cables[0].attachments[1].travel", "the minimum is above the maximum");
  const std::string beside = "{type: ring, s: 1, position: [0.7, 0, 0], travel: [0.1, 0.2]}";
  expect_single_error(job_with(beside), 8, column_of(beside, "[0.1"),
                      "cables[0].attachments[1].travel", "must contain 0 (min <= 0 <= max)");
  const std::string three = "{type: ring, s: 1, position: [0.7, 0, 0], travel: [-0.1, 0, 0.2]}";
  expect_single_error(job_with(three), 8, column_of(three, "[-0.1"),
                      "cables[0].attachments[1].travel", "");
}

TEST(JobSlidingAttachments, TravelStaysOnTheCableAndShortOfItsNeighbours) {
  // The next clamp is at s = 2, the cable's end.
  const std::string past_end = "{type: ring, s: 1, position: [0.7, 0, 0], travel: [-0.5, 1.5]}";
  expect_single_error(job_with(past_end), 8, column_of(past_end, "[-0.5"),
                      "cables[0].attachments[1].travel", "beyond the cable's end (2 m)");
  const std::string before_start = "{type: ring, s: 1, position: [0.7, 0, 0], travel: [-1.5, 0.5]}";
  expect_single_error(job_with(before_start), 8, column_of(before_start, "[-1.5"),
                      "cables[0].attachments[1].travel", "before the cable's start");
  // Over the first clamp at s = 0: the clamp's reach is its own s.
  const std::string over_clamp = "{type: ring, s: 1, position: [0.7, 0, 0], travel: [-1, 0.5]}";
  expect_single_error(job_with(over_clamp), 8, column_of(over_clamp, "[-1,"),
                      "cables[0].attachments[1].travel", "overlap");
}

TEST(JobSlidingAttachments, TravelAndSwivelOnlyWhereTheySayAnything) {
  const std::string clamp = "{s: 1, position: [0.7, 0, 0], tangent: [1, 0, 0], travel: [0, 0.1]}";
  expect_single_error(job_with(clamp), 8, column_of(clamp, "[0, 0.1"),
                      "cables[0].attachments[1].travel",
                      "'travel' is for guides and rings ('type: guide' or 'type: ring')");
  const std::string gripping =
      "{type: guide, s: 1, position: [0.7, 0, 0], tangent: [1, 0, 0], swivel: false}";
  expect_single_error(job_with(gripping), 8, column_of(gripping, "false"),
                      "cables[0].attachments[1].swivel", "is not supported yet");
  const std::string ring = "{type: ring, s: 1, position: [0.7, 0, 0], swivel: true}";
  expect_single_error(job_with(ring), 8, column_of(ring, "true"), "cables[0].attachments[1].swivel",
                      "a ring always lets the cable turn");
  // swivel: true is what a guide does anyway.
  EXPECT_EQ(middle_of("{type: guide, s: 1, position: [0.7, 0, 0], tangent: [1, 0, 0], swivel: "
                      "true}")
                .kind,
            AttachmentKind::kGuide);
}

TEST(JobSlidingAttachments, GuideNeedsItsAxisAndRingHasNone) {
  const std::string guide = "{type: guide, s: 1, position: [0.7, 0, 0]}";
  expect_single_error(job_with(guide), 8, column_of(guide, "guide"),
                      "cables[0].attachments[1].type",
                      "a guide holds the tangent direction: give 'tangent'");
  const std::string ring = "{type: ring, s: 1, position: [0.7, 0, 0], tangent: [1, 0, 0]}";
  expect_single_error(job_with(ring), 8, column_of(ring, "ring"), "cables[0].attachments[1].type",
                      "a ring holds the position only: remove the tangent, or use 'type: guide'");
}

TEST(JobSlidingAttachments, ALoneGuideWouldLetTheCableSlideOut) {
  const std::string lone =
      test::with(kWorldJob, "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n", "");
  expect_single_error(test::with(lone, "{position: [0, 0, 0], tangent: [1, 0, 0]}",
                                 "{type: guide, position: [0, 0, 0], tangent: [1, 0, 0]}"),
                      7, 16, "cables[0].attachments[0].type",
                      "a lone guide would let the cable slide out freely");
}

TEST(JobSlidingAttachments, NeighbouringTravelsMustNotOverlap) {
  std::string job = test::with(
      kWorldJob, "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
      "      - {name: g1, type: ring, s: 0.8, position: [0.5, 0, 0], travel: [-0.1, 0.4]}\n"
      "      - {name: g2, type: ring, s: 1.4, position: [1, 0, 0], travel: [-0.3, 0.1]}\n"
      "      - {position: [1.5, 0, 0], tangent: [1, 0, 0]}\n");
  expect_single_error(job, 9, 69, "cables[0].attachments[2].travel",
                      "the travels of 'g1' and 'g2' overlap");
}

}  // namespace
}  // namespace wiresim

namespace wiresim {
namespace {

// kWorldJob whose last attachment (line 8, its mapping from column 9) is `device`.
std::string device_job(std::string_view device) {
  return test::with(test::kWorldJob, "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
                    "      - " + std::string(device) + "\n");
}

constexpr std::string_view kDevice =
    "{type: retraction, s: 1.5, position: [1, 0, 0], tangent: [1, 0, 0], pull: 10, "
    "spring_rate: 30, stroke: [0.1, 0.8]}";

TEST(JobRetraction, ParsesWithItsStrokeAsTravel) {
  const AttachmentSpec d =
      parse_job(device_job(kDevice), "good.yaml").cables.at(0).attachments.at(1);
  EXPECT_EQ(d.kind, AttachmentKind::kRetraction);
  EXPECT_TRUE(is_sliding(d.kind));
  EXPECT_EQ(d.pull_N, 10.0);
  EXPECT_EQ(d.spring_rate_N_m, 30.0);
  EXPECT_EQ(d.stroke_min_m, 0.1);
  EXPECT_EQ(d.stroke_max_m, 0.8);
  // 0.5 m inside when mounted; the entrance's arc length runs from 2 - 0.8 to 2 - 0.1.
  ASSERT_TRUE(d.travel_min_m && d.travel_max_m);
  EXPECT_NEAR(*d.travel_min_m, -0.3, 1e-15);
  EXPECT_NEAR(*d.travel_max_m, 0.4, 1e-15);
}

TEST(JobRetraction, BadDevicesAreRejectedAtTheirKey) {
  const std::string reversed(test::with(kDevice, "stroke: [0.1, 0.8]", "stroke: [0.8, 0.1]"));
  expect_single_error(device_job(reversed), 8, column_of(reversed, "[0.8"),
                      "cables[0].attachments[1].stroke", "0 <= min < max");
  const std::string outside(test::with(kDevice, "stroke: [0.1, 0.8]", "stroke: [0.6, 0.8]"));
  expect_single_error(device_job(outside), 8, column_of(outside, "[0.6"),
                      "cables[0].attachments[1].stroke",
                      "the mounted cable has 0.5 m inside the device");
  const std::string negative(test::with(kDevice, "pull: 10", "pull: -1"));
  expect_single_error(device_job(negative), 8, column_of(negative, "-1"),
                      "cables[0].attachments[1].pull", "");
  // The longest stroke draws the cable in past the first clamp at s = 0.
  const std::string past(test::with(kDevice, "stroke: [0.1, 0.8]", "stroke: [0.1, 2.5]"));
  expect_single_error(device_job(past), 8, column_of(past, "[0.1"),
                      "cables[0].attachments[1].stroke", "before the cable's start");
  const std::string without(test::with(kDevice, ", stroke: [0.1, 0.8]", ""));
  expect_single_error(device_job(without), 8, 9, "cables[0].attachments[1].stroke", "stroke");
  const std::string on_a_guide =
      "{type: guide, s: 1.5, position: [1, 0, 0], tangent: [1, 0, 0], pull: 10}";
  expect_single_error(device_job(on_a_guide), 8, column_of(on_a_guide, "10"),
                      "cables[0].attachments[1].pull", "'pull' is for retraction devices");
}

TEST(JobRetraction, HoldsACableEnd) {
  const std::string job = test::with(
      test::kWorldJob, "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
      "      - {type: retraction, s: 1, position: [0.5, 0, 0], tangent: [1, 0, 0], pull: 1, "
      "stroke: [0, 1]}\n      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n");
  expect_single_error(job, 8, 16, "cables[0].attachments[1].type",
                      "a retraction device holds a cable end: it must be the first or the last");
}

}  // namespace
}  // namespace wiresim
