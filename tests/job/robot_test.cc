// The robot block and its trajectory: DH rows, joint limits, waypoints (inline and CSV), the
// step grid, and links that attachments and bodies refer to.
#include <numbers>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::kRobotJob;

std::string robot_job_with(std::string_view from, std::string_view to) {
  return test::with(kRobotJob, from, to);
}

TEST(JobRobot, MinimalJobLoadsInSi) {
  const Job job = parse_job(kRobotJob, "good.yaml");
  ASSERT_TRUE(job.robot);
  const DhJoint& j2 = job.robot->dh_joints.at(1);
  EXPECT_EQ(j2.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(j2.alpha_prev, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(j2.upper, 0.5);  // prismatic limits in the length unit, m
  EXPECT_DOUBLE_EQ(job.robot->dh_joints[0].upper, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(job.trajectory.waypoints.at(1).q[0], std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(job.trajectory.waypoints[1].q[1], 0.2);  // metres, not degrees
}

TEST(JobRobot, AttachmentOnALinkThatDoesNotExist) {
  expect_single_error(robot_job_with("{link: 2, position", "{link: 9, position"), 17, 16,
                      "cables[0].attachments[1].link",
                      "link 9 does not exist: the robot has 2 joints, so links are 0 (base) to 2");
}

TEST(JobRobot, BodyOnALinkThatDoesNotExist) {
  const std::string yaml =
      std::string(kRobotJob) + "bodies:\n  - {name: b, link: 3, sphere: {radius: 0.1}}\n";
  expect_single_error(yaml, 19, 21, "bodies[0].link", "link 3 does not exist");
}

TEST(JobRobot, LinkNumberWithoutARobot) {
  const std::string yaml = test::with(test::kWorldJob, "{position: [1", "{link: 1, position: [1");
  expect_single_error(yaml, 8, 16, "cables[0].attachments[1].link",
                      "link 1 needs a robot, and this job has none (use 'world')");
}

TEST(JobRobot, LinkIsANumberOrWorld) {
  expect_single_error(robot_job_with("{link: 2, position", "{link: wrld, position"), 17, 16,
                      "cables[0].attachments[1].link",
                      "the robot has no link 'wrld' (did you mean 'world'?); its links are 'base', "
                      "'link_1', 'link_2', or 'world'");
  expect_single_error(robot_job_with("{link: 2, position", "{link: -1, position"), 17, 16,
                      "cables[0].attachments[1].link", "link -1 does not exist");
}

TEST(JobRobot, DhLinksHaveNames) {
  // base, link_1, link_2: the same frames as 0, 1, 2.
  const Job by_name = parse_job(
      robot_job_with("{link: 1, position: [0, 0, 0]}", "{link: link_1, position: [0, 0, 0]}"),
      "names.yaml");
  EXPECT_EQ(by_name.cables[0].attachments[0].link, 1);
  EXPECT_EQ(by_name.robot->kinematics->link_names(),
            (std::vector<std::string>{"base", "link_1", "link_2"}));
  const std::string body =
      std::string(kRobotJob) + "bodies:\n  - {name: b, link: base, sphere: {radius: 0.1}}\n";
  EXPECT_EQ(parse_job(body, "base.yaml").bodies.at(0).link, 0);
  expect_single_error(robot_job_with("{link: 2, position", "{link: link_3, position"), 17, 16,
                      "cables[0].attachments[1].link",
                      "the robot has no link 'link_3' (did you mean 'link_1'?)");
}

TEST(JobRobot, DhRowsMayNameTheirLinks) {
  const Job job = parse_job(robot_job_with("{name: J2,", "{name: J2, link: slide,"), "ok.yaml");
  EXPECT_EQ(job.robot->kinematics->link_names(),
            (std::vector<std::string>{"base", "link_1", "slide"}));
  expect_single_error(robot_job_with("{name: J2,", "{name: J2, link: link_1,"), 4, 24,
                      "robot.joints[1].link", "link name 'link_1' is used twice");
  expect_single_error(robot_job_with("{name: J2,", "{name: J2, link: world,"), 4, 24,
                      "robot.joints[1].link", "'world' is the world frame");
}

TEST(JobRobot, UrdfKeysInADhRobot) {
  expect_single_error(robot_job_with("robot:\n", "robot:\n  hold: {J1: 0}\n"), 2, 9, "robot.hold",
                      "'hold' belongs to a URDF robot ('urdf: FILE')");
}

TEST(JobRobot, LeavingAJointLimitIsAWarningAtTheWaypoint) {
  const Job job = parse_job(robot_job_with("[45, 0.2]", "[120, 0.2]"), "warn.yaml");
  ASSERT_EQ(job.warnings.size(), 1u);
  const JobDiagnostic& w = job.warnings[0];
  EXPECT_EQ(w.mark.line, 8);
  EXPECT_EQ(w.mark.column, 26);
  EXPECT_EQ(w.mark.key_path, "trajectory.waypoints[1].joints[0]");
  EXPECT_EQ(w.message, "joint 'J1' reaches 120 deg at t = 2 s, beyond its upper limit 90 deg");
}

TEST(JobRobot, WaypointTimesMustIncrease) {
  expect_single_error(robot_job_with("{time: 2,", "{time: 0,"), 8, 14,
                      "trajectory.waypoints[1].time",
                      "time 0 is not after the previous waypoint's 0 (times must increase");
}

TEST(JobRobot, WaypointJointCountMustMatchTheRobot) {
  expect_single_error(robot_job_with("[45, 0.2]", "[45, 0.2, 3]"), 8, 25,
                      "trajectory.waypoints[1].joints",
                      "has 3 joint values, but the robot has 2 joints");
}

TEST(JobRobot, StepsAndStepSizeTogether) {
  expect_single_error(robot_job_with("  steps: 10\n", "  steps: 10\n  step_size: 0.1\n"), 10, 14,
                      "trajectory.step_size", "give only one of 'steps' or 'step_size'");
}

TEST(JobRobot, NeitherStepsNorStepSize) {
  expect_single_error(robot_job_with("  steps: 10\n", ""), 6, 3, "trajectory",
                      "missing key: give one of 'steps' or 'step_size'");
}

TEST(JobRobot, RobotJobNeedsATrajectory) {
  std::string yaml(kRobotJob);
  const std::size_t from = yaml.find("trajectory:");
  yaml.erase(from, yaml.find("cables:") - from);
  expect_single_error(yaml, 1, 1, "trajectory", "a job with a robot needs its joint waypoints");
}

TEST(JobRobot, RevoluteJointMustNotSetTheta) {
  expect_single_error(robot_job_with("d: 0.5,", "d: 0.5, theta: 10,"), 3, 49,
                      "robot.joints[0].theta",
                      "a revolute joint drives 'theta'; put its constant part in 'offset'");
}

TEST(JobRobot, SignIsPlusOrMinusOne) {
  expect_single_error(robot_job_with("d: 0.5,", "d: 0.5, sign: 2,"), 3, 48, "robot.joints[0].sign",
                      "must be 1 or -1, got 2");
}

TEST(JobRobot, LowerLimitAboveUpper) {
  expect_single_error(robot_job_with("limits: [-90, 90]", "limits: [90, -90]"), 3, 50,
                      "robot.joints[0].limits", "lower limit 90 is above upper limit -90");
}

TEST(JobRobot, DuplicateJointNames) {
  expect_single_error(robot_job_with("{name: J2,", "{name: J1,"), 4, 14, "robot.joints[1].name",
                      "joint name 'J1' is used twice");
}

TEST(JobRobot, InterpolationTypo) {
  expect_single_error(robot_job_with("trajectory:\n", "trajectory:\n  interpolation: splin\n"), 6,
                      18, "trajectory.interpolation", "(did you mean 'spline'?)");
}

TEST(JobRobot, CableTooShortForTheStartPose) {
  // Link-2 point (1.9, 0, 0): 1.9 m from the link-1 point in link coordinates, but the DH
  // chain at the first waypoint (J1 = 0, J2 = 0.1 m) puts it at (2.2, -0.1, 0.5) against
  // (0, 0, 0.5): 2.202 m apart, more than the 2 m cable. The last s is the default, so the
  // message points at the length.
  expect_single_error(
      robot_job_with("{link: 2, position: [0, 0, 0.1]", "{link: 2, position: [1.9, 0, 0]"), 12, 13,
      "cables[0].length",
      "the cable between 'attachment_0' (s = 0 m) and 'attachment_1' (s = 2 m) is "
      "2 m long, but they are 2.202 m apart when the motion starts");
}

TEST(JobRobotCsv, WaypointsFromCsvResolveAgainstTheJobFolder) {
  const test::TempDir dir;
  dir.write("motion/q.csv", "time,J1,J2\n0, 0, 0.1\n1, 90, 0.3\n");
  const auto job_file =
      dir.write("job.yaml", robot_job_with("  waypoints:\n    - {time: 0, joints: [0, 0.1]}\n"
                                           "    - {time: 2, joints: [45, 0.2]}\n",
                                           "  csv: motion/q.csv\n"));
  const Job job = load_job(job_file);
  ASSERT_EQ(job.trajectory.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(job.trajectory.waypoints[1].q[0], std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(job.trajectory.waypoints[1].q[1], 0.3);
}

TEST(JobRobotCsv, BadCsvReportsBothFiles) {
  const test::TempDir dir;
  const auto csv = dir.write("q.csv", "time,J1,J2\n0, 0, 0.1\n1, abc, 0.3\n");
  const auto job_file =
      dir.write("job.yaml", robot_job_with("  waypoints:\n    - {time: 0, joints: [0, 0.1]}\n"
                                           "    - {time: 2, joints: [45, 0.2]}\n",
                                           "  csv: q.csv\n"));
  try {
    (void)load_job(job_file);
    FAIL() << "accepted";
  } catch (const JobError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const JobDiagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.mark.file, job_file.string());
    EXPECT_EQ(d.mark.line, 6);
    EXPECT_EQ(d.mark.column, 8);
    EXPECT_EQ(d.mark.key_path, "trajectory.csv");
    // The CSV's own position, from robot/csv_waypoints.h: line 3, column 4.
    EXPECT_NE(d.message.find(csv.string() + ":3:4: bad number 'abc'"), std::string::npos)
        << d.message;
  }
}

TEST(JobRobotCsv, MissingCsvAndWrongColumnCount) {
  const test::TempDir dir;
  dir.write("q.csv", "0, 0\n1, 90\n");
  const std::string waypoints =
      "  waypoints:\n    - {time: 0, joints: [0, 0.1]}\n    - {time: 2, joints: [45, 0.2]}\n";
  const auto missing = dir.write("a.yaml", robot_job_with(waypoints, "  csv: nowhere.csv\n"));
  const auto narrow = dir.write("b.yaml", robot_job_with(waypoints, "  csv: q.csv\n"));
  try {
    (void)load_job(missing);
    FAIL() << "accepted";
  } catch (const JobError& e) {
    EXPECT_NE(std::string(e.what()).find("a.yaml:6:8: trajectory.csv: cannot use waypoint file "
                                         "'nowhere.csv': cannot open"),
              std::string::npos)
        << e.what();
  }
  try {
    (void)load_job(narrow);
    FAIL() << "accepted";
  } catch (const JobError& e) {
    EXPECT_NE(std::string(e.what()).find("has 1 joint columns, but the robot has 2 joints"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace wiresim
