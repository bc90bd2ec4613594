// The motion a job plans, checked by the loader before anything is solved: the memory its
// results would take, the step plan, the spline's swing between waypoints, and spans that
// would have to stretch (a warning with the time and the joint pose).
#include "job/planned_motion.h"

#include <string>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::kRobotJob;
using test::kWorldJob;
using test::with;

// kWorldJob whose second attachment moves along a path for 10 s, with trajectory `grid` on
// line 9.
std::string moving_job(const std::string& grid) {
  return with(kWorldJob, "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
              "      - {path: [{time: 0, position: [1, 0, 0]}, {time: 10, position: [1, 1, "
              "0]}]}\n") +
         "trajectory: {" + grid + "}\n";
}

// `steps: 1000000` used to pass validation and fail in the run; a million steps of a 17-node
// cable would also keep 81 GiB of results in memory.
TEST(JobPlannedMotion, MemoryBudgetOfTheResults) {
  expect_single_error(
      moving_job("steps: 1000000"), 9, 21, "trajectory.steps",
      "the run would keep 1000031 steps (20 init, 10 weight and contact ramp, 1000000 motion, the "
      "start) of 17 cable nodes in memory, about 81.1 GiB of results, more than the 4 GiB a run "
      "may take (5 KiB per node and step; docs/job-format.md, 'Memory budget')");
  // 49 344 recorded steps of 17 nodes fit in 4 GiB: 31 fixed and 49 313 motion steps.
  EXPECT_EQ(plan_motion(parse_job(moving_job("steps: 49313"), "good.yaml")).num_steps(), 49313);
  expect_single_error(moving_job("steps: 49314"), 9, 21, "trajectory.steps",
                      "the run would keep 49345 steps");
  // Init steps count too (they are recorded), and so do the elements.
  expect_single_error(std::string(kWorldJob) + "solver: {init_steps: 1000000}\n", 9, 22,
                      "solver.init_steps", "the run would keep 1000011 steps (1000000 init");
  expect_single_error(with(kWorldJob, "length: 2", "length: 2\n    elements: 100000"), 4, 15,
                      "cables[0].elements", "of 100001 cable nodes");
}

TEST(JobPlannedMotion, StepSizeGridIsCountedNotBuilt) {
  expect_single_error(moving_job("step_size: 1e-6"), 9, 25, "trajectory.step_size",
                      "this gives 1e+07 motion steps, more than the 1000000 a plan may have");
  EXPECT_EQ(plan_motion(parse_job(moving_job("step_size: 0.3"), "good.yaml")).num_steps(), 34);
}

// A tiny max_joint_increment refines the plan without bound; the error names the joint, where
// it is fast and the waypoint that ends that segment.
TEST(JobPlannedMotion, RefinementBeyondTheBudgetPointsAtTheWaypoint) {
  // J1 turns 45 deg in 2 s (stop interpolation); in [0.2, 0.4] s it peaks at 21.6 deg/s, so
  // steps of 1e-4 deg need 43200 sub-steps there, and with [0, 0.2] the plan passes the 49313
  // motion steps the budget leaves for 17 nodes.
  expect_single_error(
      with(kRobotJob, "  steps: 10\n", "  steps: 10\n  max_joint_increment: 1e-4\n"), 8, 26,
      "trajectory.waypoints[1].joints[0]",
      "joint 'J1' moves at up to 21.6 deg/s between t = 0.2 and 0.4 s, so steps of "
      "at most max_joint_increment (0.0001 deg) need 4.32e+04 steps there: the "
      "plan would have more than 49313 motion steps, beyond the memory budget of "
      "the results");
}

TEST(JobPlannedMotion, SplineSwingingBeyondTheBoundsPointsAtTheWaypoint) {
  // 10 deg in 1 ms, then a hold of 1000 s: the C2 spline leaves the second waypoint at
  // 15 000 deg/s and swings millions of degrees before it comes back.
  const std::string yaml =
      with(with(kRobotJob, "    - {time: 2, joints: [45, 0.2]}\n",
                "    - {time: 0.001, joints: [10, 0.1]}\n    - {time: 1000, joints: [10, 0.1]}\n"),
           "trajectory:\n", "trajectory:\n  interpolation: spline\n");
  expect_single_error(yaml, 10, 29, "trajectory.waypoints[2].joints[0]",
                      "the spline through the waypoints swings joint 'J1' to");
  // With stop interpolation the same waypoints are fine (with coarse steps: 15 000 deg/s
  // refined over the first 100 s grid step to 1 deg would need 1.5 million steps).
  const Job stop = parse_job(with(with(yaml, "interpolation: spline", "interpolation: stop"),
                                  "  steps: 10\n", "  steps: 10\n  max_joint_increment: 100\n"),
                             "ok.yaml");
  EXPECT_EQ(stop.trajectory.waypoints.size(), 3u);
}

// A 2 m cable between link 1's origin and a point on the prismatic link 2 (0.3 m out, 0.1 m
// along it): the chord is sqrt(0.3^2 + (q2 + 0.1)^2), 2.22 m when J2 reaches 2.1 m at t = 2 s.
TEST(JobPlannedMotion, SpanStretchedDuringTheMotionIsAWarning) {
  // J2's travel widened from 0.5 m, so that its limit adds no warning of its own.
  const std::string long_j2 = with(kRobotJob, "limits: [0, 0.5]", "limits: [0, 2.5]");
  const std::string far = with(long_j2, "[45, 0.2]", "[45, 2.1]");
  const Job job = parse_job(far, "stretch.yaml");
  ASSERT_EQ(job.warnings.size(), 1u);
  const JobDiagnostic& w = job.warnings[0];
  EXPECT_EQ(format_warning(w),
            "stretch.yaml:17:9: cables[0].attachments[1]: warning: at t = 2 s (J1 = 45 deg, "
            "J2 = 2.1 m) attachments 'attachment_0' and 'attachment_1' of cable 'c' are 2.22 m "
            "apart, 11.0 % more than the 2 m of cable between them: the span would have to "
            "stretch that much (the warning starts at 2 %); check the attachments' s and "
            "positions, or the motion");
  // 1.1 % (J2 = 1.9 m) is within what a cable stretches.
  EXPECT_TRUE(parse_job(with(long_j2, "[45, 0.2]", "[45, 1.9]"), "ok.yaml").warnings.empty());
  // The start pose is no different: there, a chord longer than the arc is an error already.
  EXPECT_TRUE(parse_job(kRobotJob, "ok.yaml").warnings.empty());
}

TEST(JobPlannedMotion, WorldPathStretchIsAWarningWithoutAPose) {
  const Job job = parse_job(
      with(kWorldJob, "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
           "      - {path: [{time: 0, position: [1, 0, 0]}, {time: 4, position: [2.5, 0, 0]}]}\n") +
          "trajectory: {steps: 8}\n",
      "path.yaml");
  ASSERT_EQ(job.warnings.size(), 1u);
  EXPECT_NE(job.warnings[0].message.find("at t = 4 s attachments 'attachment_0' and "
                                         "'attachment_1' of cable 'c' are 2.5 m apart, 25.0 % "
                                         "more than the 2 m"),
            std::string::npos)
      << job.warnings[0].message;
}

TEST(JobPlannedMotion, PlanOfARobotJobAndOfAStaticJob) {
  // J1 turns 45 deg in 2 s, at 67.5 t (1 - t / 2) deg/s: the ten 0.2 s grid steps need 3, 5,
  // 6, 7, 7, 7, 7, 6, 5, 3 sub-steps of at most 1 deg.
  EXPECT_EQ(plan_motion(parse_job(kRobotJob, "ok.yaml")).num_steps(), 56);
  const StepPlan still = plan_motion(parse_job(kWorldJob, "ok.yaml"));
  EXPECT_EQ(still.times, std::vector<double>{0.0});
  const PathPoint mid = path_point({{0.0, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::UnitX()},
                                    {2.0, Eigen::Vector3d(2, 0, 0), Eigen::Vector3d::UnitY()}},
                                   1.0);
  EXPECT_EQ(mid.p_W, Eigen::Vector3d(1, 0, 0));
  EXPECT_LT((*mid.tangent_W - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-15);
}

}  // namespace
}  // namespace wiresim
