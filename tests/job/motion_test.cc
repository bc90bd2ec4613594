// Jobs without a robot: world attachments moving along paths, and what sets the motion's length.
#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::kWorldJob;

// kWorldJob whose second attachment (line 8) is replaced by `attachment`, plus `tail`.
std::string moving_job(std::string_view attachment, std::string_view tail = "") {
  return test::with(kWorldJob, "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
                    "      - " + std::string(attachment) + "\n") +
         std::string(tail);
}

constexpr std::string_view kPath =
    "{path: [{time: 0, position: [1, 0, 0]}, {time: 2, position: [1, 1, 0]}]}";

TEST(JobMotion, PathSetsTheDurationAndTheMountedPosition) {
  const Job job = parse_job(moving_job(kPath, "trajectory: {steps: 20}\n"), "good.yaml");
  const AttachmentSpec& a = job.cables[0].attachments[1];
  ASSERT_EQ(a.path.size(), 2u);
  EXPECT_EQ(a.p_L, Eigen::Vector3d(1, 0, 0));
  EXPECT_FALSE(a.tangent_L);  // a moving pin
  EXPECT_EQ(job.trajectory.duration_s, 2.0);
  EXPECT_EQ(job.trajectory.step_count, 20);
}

TEST(JobMotion, PathNeedsATrajectoryBlock) {
  expect_single_error(moving_job(kPath), 1, 1, "trajectory",
                      "attachments move along paths, so give trajectory.steps");
}

TEST(JobMotion, StaticJobWithATrajectoryNeedsADuration) {
  expect_single_error(std::string(kWorldJob) + "trajectory: {steps: 10}\n", 9, 13, "trajectory",
                      "give 'duration'");
}

TEST(JobMotion, WaypointsNeedARobot) {
  expect_single_error(
      std::string(kWorldJob) + "trajectory: {steps: 10, duration: 1, waypoints: []}\n", 9, 49,
      "trajectory.waypoints", "'waypoints' needs a robot");
}

TEST(JobMotion, PathTimesMustIncrease) {
  expect_single_error(
      moving_job("{path: [{time: 1, position: [1, 0, 0]}, {time: 1, position: [1, 1, 0]}]}",
                 "trajectory: {steps: 20}\n"),
      8, 56, "cables[0].attachments[1].path[1].time", "time 1 is not after the previous key's 1");
}

TEST(JobMotion, PathKeysAllWithTangentOrNone) {
  expect_single_error(moving_job("{path: [{time: 0, position: [1, 0, 0], tangent: [1, 0, 0]}, "
                                 "{time: 1, position: [1, 1, 0]}]}",
                                 "trajectory: {steps: 20}\n"),
                      8, 69, "cables[0].attachments[1].path[1]",
                      "either every path key has a tangent (a moving clamp) or none has");
}

TEST(JobMotion, PathExcludesPosition) {
  expect_single_error(moving_job("{position: [1, 0, 0], path: [{time: 0, position: [1, 0, 0]}, "
                                 "{time: 1, position: [1, 1, 0]}]}",
                                 "trajectory: {steps: 20}\n"),
                      8, 20, "cables[0].attachments[1].position",
                      "'position' and 'path' exclude each other");
}

TEST(JobMotion, PathWithOneKey) {
  expect_single_error(
      moving_job("{path: [{time: 0, position: [1, 0, 0]}]}", "trajectory: {steps: 20}\n"), 8, 16,
      "cables[0].attachments[1].path", "a path needs at least two keys");
}

TEST(JobMotion, OnlyWorldAttachmentsMoveAlongPaths) {
  const std::string yaml = test::with(
      test::kRobotJob, "{link: 2, position: [0, 0, 0.1], tangent: [0, 0, 1]}",
      "{link: 2, path: [{time: 0, position: [0, 0, 0]}, {time: 1, position: [0, 0, 1]}]}");
  expect_single_error(yaml, 17, 25, "cables[0].attachments[1].path",
                      "only a world attachment ('link: world') can move along a path");
}

}  // namespace
}  // namespace wiresim
