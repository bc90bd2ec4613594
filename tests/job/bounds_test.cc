// Numbers and names a hostile or mistaken job file can hold: out of the range of a double,
// subnormal, beyond the physical bounds (job/bounds.h) after unit conversion, text that is not
// printable UTF-8, a raw NUL. Each is reported at its value with its key path.
#include <string>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::kWorldJob;
using test::with;

TEST(JobBounds, NumberBeyondTheRangeOfADoubleIsNamedSo) {
  expect_single_error(with(kWorldJob, "1.0e9", "1e400"), 5, 21, "cables[0].youngs_modulus",
                      "1e400 is beyond the range of a double");
  expect_single_error(with(kWorldJob, "radius: 0.01", "radius: -1e400"), 4, 13, "cables[0].radius",
                      "-1e400 is beyond the range of a double");
  expect_single_error(with(kWorldJob, "radius: 0.01", "radius: 1e-400"), 4, 13, "cables[0].radius",
                      "1e-400 is too close to zero for a double");
  // Without an exponent, too: 400 zeros after the point.
  expect_single_error(with(kWorldJob, "radius: 0.01", "radius: 0." + std::string(400, '0') + "1"),
                      4, 13, "cables[0].radius", "is too close to zero for a double");
  expect_single_error(with(kWorldJob, "length: 2", "length: .inf"), 3, 13, "cables[0].length",
                      "must be a finite number, got .inf");
}

TEST(JobBounds, SubnormalNumbersAreRejected) {
  expect_single_error(with(kWorldJob, "1.0e9", "4.9e-324"), 5, 21, "cables[0].youngs_modulus",
                      "4.9e-324 is a subnormal number");
  expect_single_error(with(kWorldJob, "radius: 0.01", "radius: 4.9e-324"), 4, 13,
                      "cables[0].radius", "subnormal");
}

TEST(JobBounds, SizesHaveAFloorAndACeiling) {
  expect_single_error(with(kWorldJob, "radius: 0.01", "radius: 1e-7"), 4, 13, "cables[0].radius",
                      "must be at least 1e-06 m, got 1e-7");
  expect_single_error(with(kWorldJob, "length: 2", "length: 1e5"), 3, 13, "cables[0].length",
                      "must be at most 10000 m, got 1e5");
  // The bound is on the radius: a diameter of 1.5 µm is a radius of 0.75 µm.
  expect_single_error(with(kWorldJob, "radius: 0.01", "diameter: 1.5e-6"), 4, 15,
                      "cables[0].diameter", "must be at least 2e-06 m, got 1.5e-6");
}

// Bounds are in SI: the same file in millimetres has them 1000 times larger.
TEST(JobBounds, BoundsApplyAfterUnitConversion) {
  const std::string mm =
      "units: {length: mm}\n" +
      with(with(with(kWorldJob, "length: 2", "length: 2000"), "radius: 0.01", "radius: 10"),
           "[1, 0, 0], tangent", "[1000, 0, 0], tangent");
  EXPECT_EQ(parse_job(mm, "mm.yaml").cables[0].radius_m, 0.01);
  expect_single_error(with(mm, "[1000, 0, 0], tangent", "[1e8, 0, 0], tangent"), 9, 21,
                      "cables[0].attachments[1].position[0]", "must be at most 1e+07 mm, got 1e8");
  // 1e-306 mm is a subnormal once in metres.
  expect_single_error(with(mm, "[0, 0, 0], tangent", "[0, 1e-306, 0], tangent"), 8, 24,
                      "cables[0].attachments[0].position[1]",
                      "1e-306 mm is too close to zero once converted to SI");
}

TEST(JobBounds, DirectionComponentsAreBounded) {
  // [0, 1e308, 1] used to normalise to [0, 0, 0] (the norm overflowed) and fail in the solver.
  expect_single_error(with(kWorldJob, "tangent: [1, 0, 0]}\n      - {position: [1",
                           "tangent: [0, 1e308, 1]}\n      - {position: [1"),
                      7, 44, "cables[0].attachments[0].tangent[1]",
                      "must be at most 1e+06, got 1e308");
  // A component that normalises to a subnormal becomes 0.
  const Job job = parse_job(with(kWorldJob, "tangent: [1, 0, 0]}\n      - {position: [1",
                                 "tangent: [1e6, 3e-308, 0]}\n      - {position: [1"),
                            "good.yaml");
  EXPECT_EQ(*job.cables[0].attachments[0].tangent_L, Eigen::Vector3d(1, 0, 0));
}

TEST(JobBounds, DerivedStiffnessesAreBounded) {
  // E = 1 Pa on a 1 µm radius: EA = 3.1e-12 N and EI = 7.9e-25 N m^2, far below what can be
  // computed with; both reported at E.
  const std::vector<JobDiagnostic> errors =
      test::job_errors(with(with(kWorldJob, "1.0e9", "1"), "radius: 0.01", "radius: 1e-6"));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].mark.key_path, "cables[0].youngs_modulus");
  EXPECT_EQ(errors[0].message,
            "with radius 1e-06 m this modulus gives EA = E pi r^2 = 3.14e-12 N, outside the "
            "1e-09 ... 1e+16 N a cable section may have");
  EXPECT_NE(errors[1].message.find("EI = E pi r^4 / 4 = 7.85e-25 N m^2"), std::string::npos);
  // Only EI: E = 1e4 Pa on 1 µm.
  expect_single_error(with(with(kWorldJob, "1.0e9", "1.0e4"), "radius: 0.01", "radius: 1e-6"), 5,
                      21, "cables[0].youngs_modulus", "EI = E pi r^4 / 4 = 7.85e-21 N m^2");
  // Given stiffnesses are bounded directly.
  expect_single_error(
      with(kWorldJob, "youngs_modulus: 1.0e9", "axial_stiffness: 1e17\n    bending_stiffness: 1"),
      5, 22, "cables[0].axial_stiffness", "must be at most 1e+16 N, got 1e17");
}

TEST(JobBounds, WaypointTimesAreBoundedAndSpaced) {
  // 1e308 s used to make step times overflow ("time": null in results.json).
  expect_single_error(with(test::kRobotJob, "{time: 2,", "{time: 1e308,"), 8, 14,
                      "trajectory.waypoints[1].time", "must be at most 1e+06 s, got 1e308");
  // 4.9e-324 s after the first waypoint used to spin the solver on an infinite speed.
  expect_single_error(with(test::kRobotJob, "{time: 2,", "{time: 4.9e-324,"), 8, 14,
                      "trajectory.waypoints[1].time", "subnormal");
  expect_single_error(with(test::kRobotJob, "{time: 2,", "{time: 1e-9,"), 8, 14,
                      "trajectory.waypoints[1].time",
                      "time 1e-9 is only 1e-09 s after the previous waypoint's 0: waypoints must "
                      "be at least 1e-06 s apart");
}

TEST(JobBounds, JointValuesAreBounded) {
  expect_single_error(with(test::kRobotJob, "[45, 0.2]", "[1e308, 0.2]"), 8, 26,
                      "trajectory.waypoints[1].joints[0]", "must be at most 360000 deg, got 1e308");
  expect_single_error(with(test::kRobotJob, "[45, 0.2]", "[45, -1e5]"), 8, 30,
                      "trajectory.waypoints[1].joints[1]", "must be at least -10000 m, got -1e5");
}

TEST(JobBounds, BodyGeometryIsBounded) {
  const std::string bodies = std::string(kWorldJob) + "bodies:\n";
  expect_single_error(bodies + "  - {capsule: {p0: [0, 0, 0], p1: [0, 0, 1e308], radius: 0.1}}\n",
                      10, 42, "bodies[0].capsule.p1[2]", "must be at most 10000 m, got 1e308");
  expect_single_error(bodies + "  - {sphere: {radius: 4.9e-324}}\n", 10, 23,
                      "bodies[0].sphere.radius", "subnormal");
  expect_single_error(bodies + "  - {capsule: {p0: [0, 0, 0], p1: [0, 0, 1e-9], radius: 0.1}}\n",
                      10, 35, "bodies[0].capsule.p1", "p1 is only 1e-09 m from p0");
}

TEST(JobBounds, PathKeysAreSpaced) {
  const std::string yaml = with(kWorldJob, "      - {position: [1, 0, 0], tangent: [1, 0, 0]}\n",
                                "      - {path: [{time: 0, position: [1, 0, 0]}, {time: 1e-300, "
                                "position: [1, 1, 0]}]}\n") +
                           "trajectory: {steps: 4}\n";
  expect_single_error(yaml, 8, 56, "cables[0].attachments[1].path[1].time",
                      "keys must be at least 1e-06 s apart");
}

TEST(JobNames, NamesArePrintableUtf8) {
  expect_single_error(with(kWorldJob, "name: c", "name: c\xFF"), 2, 11, "cables[0].name",
                      "'c\\xFF' is not printable UTF-8 text");
  expect_single_error(with(kWorldJob, "name: c", "name: \"a\\tb\""), 2, 11, "cables[0].name",
                      "'a\\tb' is not printable UTF-8 text");
  expect_single_error(with(kWorldJob, "name: c", "name: \"a\\0b\""), 2, 11, "cables[0].name",
                      "'a\\0b' is not printable UTF-8 text");
  expect_single_error("name: \"\\x85job\"\n" + std::string(kWorldJob), 1, 7, "name",
                      "'\\xC2\\x85job' is not printable UTF-8 text");
  // Accented names are fine; a description may have line breaks.
  const Job job = parse_job(
      "name: Kühlung\ndescription: |\n  two\n  lines\n" + std::string(kWorldJob), "good.yaml");
  EXPECT_EQ(job.name, "Kühlung");
  EXPECT_EQ(job.description, "two\nlines\n");
}

TEST(JobNames, MessagesQuoteShortExcerpts) {
  const std::string long_key(1000, 'k');  // YAML allows implicit keys up to 1024 characters
  const std::vector<JobDiagnostic> errors =
      test::job_errors(std::string(kWorldJob) + long_key + ": 1\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("unknown key '" + std::string(40, 'k') + "...'"),
            std::string::npos)
      << errors[0].message;
  EXPECT_LT(errors[0].message.size(), 400u);
  expect_single_error(
      "units: {angle: " + std::string(1'000'000, 'a') + "}\n" + std::string(kWorldJob), 1, 16,
      "units.angle", "'" + std::string(40, 'a') + "...' is not one of 'deg' or 'rad'");
  expect_single_error(with(kWorldJob, "radius: 0.01", "radius: " + std::string(3000, 'r')), 4, 13,
                      "cables[0].radius",
                      "expected a number, got a string '" + std::string(40, 'r') + "...'");
}

// A raw NUL byte used to be reported by yaml-cpp as "unknown escape character".
TEST(JobNames, RawNulIsNamedWithItsPositionAndKey) {
  expect_single_error(with(kWorldJob, "name: c", std::string("name: c\0d", 9)), 2, 12,
                      "cables[0].name", "a raw NUL byte (\\0) is in the file");
  // In a file that does not parse even without it, the position alone.
  expect_single_error(std::string("cables: [\0", 10), 1, 10, "", "a raw NUL byte");
}

TEST(JobBounds, RobotJointCountIsBounded) {
  std::string joints = "robot:\n  joints:\n";
  for (int j = 0; j < 65; ++j) joints += "    - {d: 0.1}\n";
  expect_single_error(joints + "trajectory: {waypoints: [{time: 0, joints: [0]}], steps: 1}\n" +
                          std::string(kWorldJob),
                      3, 5, "robot.joints", "a robot may have at most 64 joints, got 65");
}

}  // namespace
}  // namespace wiresim
