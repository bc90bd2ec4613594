// Every bad input a hostile tester found, through the real executable: `wiresim validate` and
// `wiresim run` both reject it with exit 2 and FILE:LINE:COLUMN: KEY.PATH: message, within the
// loader (no solve), and `run` writes nothing. Before, `validate` passed most of them and `run`
// then failed after solving (exit 3, or exit 2 without a position), blocked on a FIFO, read
// /dev/zero until memory ran out, or read files outside the job's folder.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "job/arm_urdf.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;

using wiresim::test_support::CommandRun;
using wiresim::test_support::wiresim;

// A two-joint robot (revolute, prismatic) with a capsule on link 1 and a 2 m hose.
const std::string kRobotJob = R"(robot:
  joints:
    - {name: J1, d: 0.5, limits: [-90, 90]}
    - {name: J2, type: prismatic, a: 0.3, alpha: 90, limits: [0, 0.5]}
bodies:
  - {name: arm, link: 1, capsule: {p0: [0, 0, -0.4], p1: [0, 0, -0.1], radius: 0.06}}
trajectory:
  waypoints:
    - {time: 0, joints: [0, 0.1]}
    - {time: 2, joints: [45, 0.2]}
  steps: 10
cables:
  - name: hose
    length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {name: a, link: 1, position: [0, -0.08, -0.2]}
      - {name: b, link: 2, position: [0, 0, 0.1], tangent: [0, 0, 1]}
render: {enabled: false}
)";

const std::string kInlineWaypoints =
    "  waypoints:\n    - {time: 0, joints: [0, 0.1]}\n    - {time: 2, joints: [45, 0.2]}\n";

// text with the one occurrence of from replaced by to.
std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// kRobotJob with a mesh body first (its `file:` value on line 6, column 31).
std::string with_mesh(const std::string& file) {
  return with(kRobotJob, "  - {name: arm,",
              "  - {name: part, mesh: {file: " + file + "}}\n  - {name: arm,");
}

struct BadInput {
  std::string name;
  std::string job;
  std::string where;     // "LINE:COLUMN: KEY.PATH" in job.yaml
  std::string fragment;  // in the message
  std::function<void(const fs::path& dir)> setup = [](const fs::path&) {};
  std::string options;  // more command-line options for both commands
};

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

const std::string kZeroAreaStl =
    "solid z\n"
    "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 2 0 0\n"
    " endloop\nendfacet\nendsolid z\n";

// A two-link arm (revolute j1, prismatic j2) with a side branch (j3 to link `side`).
// kRobotJob on arm.urdf: the robot block keeps its four lines, so the other positions hold.
std::string urdf_job(const std::string& file = "arm.urdf") {
  return with(kRobotJob,
              "  joints:\n    - {name: J1, d: 0.5, limits: [-90, 90]}\n"
              "    - {name: J2, type: prismatic, a: 0.3, alpha: 90, limits: [0, 0.5]}\n",
              "  urdf: " + file + "\n  joints: [j1, j2]\n  tip_link: link_b\n");
}

// Writes kArmUrdf, edited, as dir/name.
std::function<void(const fs::path&)> arm_urdf(std::string name, std::string from = "",
                                              std::string to = "") {
  return [=](const fs::path& dir) {
    const std::string urdf(wiresim::kArmUrdf);
    write(dir / name, from.empty() ? urdf : with(urdf, from, to));
  };
}

std::vector<BadInput> bad_inputs() {
  std::vector<BadInput> cases;
  const auto add = [&](
                       std::string name, std::string job, std::string where, std::string fragment,
                       std::function<void(const fs::path&)> setup = [](const fs::path&) {},
                       std::string options = "") {
    cases.push_back({std::move(name), std::move(job), std::move(where), std::move(fragment),
                     std::move(setup), std::move(options)});
  };
  add("steps_1000000", with(kRobotJob, "steps: 10", "steps: 1000000"), "11:10: trajectory.steps",
      "the run would keep 1000031 steps");
  add("long_run_out_of_memory", with(kRobotJob, "steps: 10", "steps: 60000"),
      "11:10: trajectory.steps", "more than the 4 GiB a run may take");
  add("joint_1e308", with(kRobotJob, "[45, 0.2]", "[1e308, 0.2]"),
      "10:26: trajectory.waypoints[1].joints[0]", "must be at most 360000 deg, got 1e308");
  add("capsule_point_1e308", with(kRobotJob, "p1: [0, 0, -0.1]", "p1: [0, 0, 1e308]"),
      "6:65: bodies[0].capsule.p1[2]", "must be at most 10000 m, got 1e308");
  add("body_radius_subnormal", with(kRobotJob, "radius: 0.06", "radius: 4.9e-324"),
      "6:80: bodies[0].capsule.radius", "4.9e-324 is a subnormal number");
  add("stl_of_zero_area_triangles", with_mesh("zero.stl"), "6:31: bodies[0].mesh.file",
      "mesh file 'zero.stl' has no usable triangle",
      [](const fs::path& dir) { write(dir / "zero.stl", kZeroAreaStl); });
  add("tangent_1e308", with(kRobotJob, "tangent: [0, 0, 1]", "tangent: [0, 1e308, 1]"),
      "19:64: cables[0].attachments[1].tangent[1]", "must be at most 1e+06, got 1e308");
  add("youngs_modulus_subnormal", with(kRobotJob, "1.0e9", "4.9e-324"),
      "16:21: cables[0].youngs_modulus", "4.9e-324 is a subnormal number");
  add("cable_radius_subnormal", with(kRobotJob, "radius: 0.01", "radius: 4.9e-324"),
      "15:13: cables[0].radius", "4.9e-324 is a subnormal number");
  add("csv_time_step_1e-300", with(kRobotJob, kInlineWaypoints, "  csv: motion.csv\n"),
      "8:8: trajectory.csv",
      "motion.csv:3:1: time 1e-300 is only 1e-300 s after the previous waypoint's 0",
      [](const fs::path& dir) {
        write(dir / "motion.csv", "time,J1,J2\n0,0,0.1\n1e-300,10,0.15\n2,45,0.2\n");
      });
  add("name_with_byte_0xFF", with(kRobotJob, "name: hose", "name: ho\xFFse"),
      "13:11: cables[0].name", "'ho\\xFFse' is not printable UTF-8 text");
  add("number_1e400", with(kRobotJob, "1.0e9", "1e400"), "16:21: cables[0].youngs_modulus",
      "1e400 is beyond the range of a double");
  add("raw_nul", with(kRobotJob, "name: hose", std::string("name: ho\0se", 11)),
      "13:13: cables[0].name", "a raw NUL byte (\\0) is in the file");
  add("csv_field_of_5_mb", with(kRobotJob, kInlineWaypoints, "  csv: big.csv\n"),
      "8:8: trajectory.csv", "bad number '9999999999999999999999999999999999999999...'",
      [](const fs::path& dir) {
        write(dir / "big.csv", "time,J1,J2\n0,0,0.1\n2," + std::string(5'000'000, '9') + "x,0.2\n");
      });
  add("waypoint_time_1e308", with(kRobotJob, "time: 2,", "time: 1e308,"),
      "10:14: trajectory.waypoints[1].time", "must be at most 1e+06 s, got 1e308");
  add("waypoint_time_subnormal", with(kRobotJob, "time: 2,", "time: 4.9e-324,"),
      "10:14: trajectory.waypoints[1].time", "4.9e-324 is a subnormal number");
  add("fifo_as_mesh", with_mesh("pipe.stl"), "6:31: bodies[0].mesh.file",
      "it is a FIFO (named pipe), not a regular file",
      [](const fs::path& dir) { ASSERT_EQ(::mkfifo((dir / "pipe.stl").c_str(), 0600), 0); });
  add("fifo_as_csv", with(kRobotJob, kInlineWaypoints, "  csv: pipe.csv\n"), "8:8: trajectory.csv",
      "it is a FIFO (named pipe), not a regular file",
      [](const fs::path& dir) { ASSERT_EQ(::mkfifo((dir / "pipe.csv").c_str(), 0600), 0); });
  add("dev_zero_as_mesh", with_mesh("/dev/zero"), "6:31: bodies[0].mesh.file",
      "mesh file '/dev/zero' lies outside the job file's folder");
  add(
      "dev_zero_as_mesh_allowed_outside", with_mesh("/dev/zero"), "6:31: bodies[0].mesh.file",
      "it is a character device, not a regular file", [](const fs::path&) {}, "--allow-outside");
  add("etc_passwd_as_mesh", with_mesh("../../../../../../../../etc/passwd"),
      "6:31: bodies[0].mesh.file", "lies outside the job file's folder");
  add("symlink_escape", with_mesh("link.stl"), "6:31: bodies[0].mesh.file",
      "(it resolves to /etc/passwd)",
      [](const fs::path& dir) { fs::create_symlink("/etc/passwd", dir / "link.stl"); });
  // URDF robots: problems in the file at the `urdf` key with the file's own line and column,
  // problems of the request at its key.
  add("urdf_missing", urdf_job("missing.urdf"), "2:9: robot.urdf",
      "cannot use URDF file 'missing.urdf': missing.urdf: no such file");
  add("urdf_with_a_loop", urdf_job(), "2:9: robot.urdf",
      "arm.urdf:12:35: joint[j2].child.link: link 'link_a' already has the parent joint 'j1' "
      "(line 6): a URDF is a tree, it cannot describe a closed loop",
      arm_urdf("arm.urdf", R"(<parent link="link_a"/><child link="link_b"/>)",
               R"(<parent link="link_b"/><child link="link_a"/>)"));
  add("urdf_malformed_xml", urdf_job(), "2:9: robot.urdf", "arm.urdf:9:5: malformed XML",
      arm_urdf("arm.urdf", R"(upper="3" velocity="2")", R"(upper=3 velocity="2")"));
  add("urdf_lacks_a_joint", with(urdf_job(), "[j1, j2]", "[j1, j_2]"), "3:16: robot.joints[1]",
      "no joint 'j_2'", arm_urdf("arm.urdf"));
  add("urdf_chain_not_serial",
      with(urdf_job(), "joints: [j1, j2]\n  tip_link: link_b",
           "base_link: link_a\n  tip_link: side"),
      "4:13: robot.tip_link",
      "link 'side' is not below base_link 'link_a': the path between them goes up to "
      "'base_link' and down again, which is not a serial chain",
      arm_urdf("arm.urdf"));
  add("urdf_waypoint_with_three_values", with(urdf_job(), "[45, 0.2]", "[45, 0.2, 3]"),
      "10:25: trajectory.waypoints[1].joints",
      "has 3 joint values, but the robot has 2 joints (j1, j2)", arm_urdf("arm.urdf"));
  add("urdf_unknown_link_name", with(urdf_job(), "link: 1, capsule", "link: lnk_a, capsule"),
      "6:23: bodies[0].link", "the robot has no link 'lnk_a' (did you mean 'link_a'?)",
      arm_urdf("arm.urdf"));
  add("urdf_outside_the_folder", urdf_job("../arm.urdf"), "2:9: robot.urdf",
      "URDF file '../arm.urdf' lies outside the job file's folder");
  add("fifo_as_urdf", urdf_job("pipe.urdf"), "2:9: robot.urdf",
      "cannot use URDF file 'pipe.urdf': pipe.urdf: is not a regular file (a FIFO, device or "
      "socket)",
      [](const fs::path& dir) { ASSERT_EQ(::mkfifo((dir / "pipe.urdf").c_str(), 0600), 0); });
  // The rod with torsion: attachment kinds and the torsional stiffness.
  add("swivel_without_tangent",
      with(kRobotJob, "{name: a, link: 1,", "{name: a, type: swivel, link: 1,"),
      "18:25: cables[0].attachments[0].type",
      "a swivel holds the tangent direction: give 'tangent'");
  add("roll_on_a_pin",
      with(kRobotJob, "position: [0, -0.08, -0.2]}", "position: [0, -0.08, -0.2], roll: 5}"),
      "18:62: cables[0].attachments[0].roll",
      "an attachment without a tangent (a pin) lets the cable turn about its axis");
  add("poisson_ratio_above_one_half",
      with(kRobotJob, "    youngs_modulus: 1.0e9\n",
           "    youngs_modulus: 1.0e9\n    poisson_ratio: 0.7\n"),
      "17:20: cables[0].poisson_ratio", "Poisson's ratio must lie in (-1, 0.5], got 0.7");
  add("two_torsional_stiffnesses",
      with(kRobotJob, "    youngs_modulus: 1.0e9\n",
           "    youngs_modulus: 1.0e9\n    shear_modulus: 4.0e8\n    torsional_stiffness: 2\n"),
      "18:26: cables[0].torsional_stiffness",
      "'torsional_stiffness' and 'shear_modulus' exclude each other");
  // Point loads and free ends.
  const auto with_loads = [](const std::string& loads) {
    return with(kRobotJob, "render: {enabled: false}\n",
                "    loads: " + loads + "\nrender: {enabled: false}\n");
  };
  add("point_moment_not_a_number", with_loads("{point: [{s: 1, moment: [0, x, 1]}]}"),
      "20:40: cables[0].loads.point[0].moment[1]", "expected a number");
  add("point_load_without_force_or_moment", with_loads("{point: [{s: 1}]}"),
      "20:21: cables[0].loads.point[0]", "a point load needs 'force' (N), 'moment' (N m) or both");
  add("point_moment_beyond_the_end", with_loads("{point: [{s: 3, moment: [0, 0, 1]}]}"),
      "20:25: cables[0].loads.point[0].s", "s = 3 m lies beyond the cable's end (length 2 m)");
  add("lone_pin",
      with(kRobotJob, "      - {name: b, link: 2, position: [0, 0, 0.1], tangent: [0, 0, 1]}\n",
           ""),
      "18:9: cables[0].attachments[0]", "a lone pin would let the cable swing freely");
  // Cable-cable clearance: a length of either sign, job-wide or per cable.
  add("cable_clearance_not_a_length",
      with(kRobotJob, "render: {enabled: false}\n",
           "limits: {min_cable_clearance: near}\nrender: {enabled: false}\n"),
      "20:31: limits.min_cable_clearance", "negative allows cables to overlap that deep");
  add("cable_clearance_of_a_cable_not_a_length",
      with(kRobotJob, "render: {enabled: false}\n",
           "    limits: {min_cable_clearance: [1]}\nrender: {enabled: false}\n"),
      "20:35: cables[0].limits.min_cable_clearance", "a length");
  // The slip through guides and rings: a positive length, job-wide or per cable.
  add("max_slip_negative",
      with(kRobotJob, "render: {enabled: false}\n",
           "limits: {max_slip: -5}\nrender: {enabled: false}\n"),
      "20:20: limits.max_slip", "must be positive");
  add("max_slip_of_a_cable_not_a_number",
      with(kRobotJob, "render: {enabled: false}\n",
           "    limits: {max_slip: far}\nrender: {enabled: false}\n"),
      "20:24: cables[0].limits.max_slip", "far");
  return cases;
}

class BadInputs : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_bad_inputs_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(BadInputs, ValidateAndRunRejectEveryOneAtItsKey) {
  for (const BadInput& c : bad_inputs()) {
    SCOPED_TRACE(c.name);
    const fs::path dir = dir_ / c.name;
    fs::create_directories(dir);
    c.setup(dir);
    const fs::path job = dir / "job.yaml";
    write(job, c.job);
    const std::string prefix = job.string() + ":" + c.where + ": ";
    const CommandRun validate = wiresim("validate " + c.options + " " + job.string());
    EXPECT_EQ(validate.exit_code, 2) << validate.out;
    EXPECT_NE(validate.out.find(prefix), std::string::npos) << validate.out;
    EXPECT_NE(validate.out.find(c.fragment), std::string::npos) << validate.out;
    EXPECT_LT(validate.out.size(), 2000u) << "messages quote short excerpts only";
    const fs::path out = dir / "out";
    const CommandRun run =
        wiresim("run -q " + c.options + " " + job.string() + " -o " + out.string());
    EXPECT_EQ(run.exit_code, 2) << run.out;
    EXPECT_NE(run.out.find(prefix), std::string::npos) << run.out;
    EXPECT_NE(run.out.find(c.fragment), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("the job was rejected; nothing was written"), std::string::npos);
    EXPECT_FALSE(fs::exists(out)) << "run wrote " << out;
    // Nothing of /etc/passwd is read or quoted.
    EXPECT_EQ(run.out.find("root:"), std::string::npos) << run.out;
  }
}

// With --allow-outside a mesh outside the job's folder is used; without, the job is rejected.
TEST_F(BadInputs, AllowOutsideLetsTheJobReadOutsideItsFolder) {
  fs::create_directories(dir_ / "job");
  write(dir_ / "shared.stl",
        "solid s\nfacet normal 0 0 1\n outer loop\n  vertex 2 2 0\n  vertex 3 2 0\n"
        "  vertex 2 3 0\n endloop\nendfacet\nendsolid s\n");
  const fs::path job = dir_ / "job" / "job.yaml";
  write(job, with_mesh("../shared.stl"));
  EXPECT_EQ(wiresim("validate " + job.string()).exit_code, 2);
  const CommandRun validate = wiresim("validate --allow-outside " + job.string());
  EXPECT_EQ(validate.exit_code, 0) << validate.out;
  EXPECT_NE(validate.out.find("ok (1 cable(s), 2 attachment(s), 2 body(ies)"), std::string::npos)
      << validate.out;
}

// Doubts are warnings: printed by validate and run, with the key's position, exit codes
// unchanged. A 0.025 mm rope, and a span that must stretch 5 % when its end moves out.
TEST_F(BadInputs, WarningsArePrintedAndDoNotChangeTheExitCode) {
  const fs::path thin = dir_ / "thin.yaml";
  write(thin, with(kRobotJob, "radius: 0.01", "radius: 0.0000125"));
  const CommandRun validate_thin = wiresim("validate " + thin.string());
  EXPECT_EQ(validate_thin.exit_code, 0) << validate_thin.out;
  EXPECT_NE(validate_thin.out.find(thin.string() +
                                   ":15:13: cables[0].radius: warning: a cable diameter of "
                                   "2.5e-05 m is far below the 0.0005 m"),
            std::string::npos)
      << validate_thin.out;

  const fs::path stretch = dir_ / "stretch.yaml";
  write(stretch, R"(cables:
  - name: rope
    length: 1.2
    radius: 0.005
    axial_stiffness: 1.0e7
    bending_stiffness: 1.0e-4
    elements: 8
    attachments:
      - {name: a, position: [0, 0, 0], tangent: [1, 0, 0]}
      - name: b
        path:
          - {time: 0, position: [1, 0, 0], tangent: [1, 0, 0]}
          - {time: 1, position: [1.26, 0, 0], tangent: [1, 0, 0]}
    contact: {enabled: false}
trajectory: {steps: 4}
solver: {init_steps: 4, weight_steps: 2}
render: {enabled: false}
)");
  const std::string warning =
      ":10:9: cables[0].attachments[1]: warning: at t = 1 s attachments 'a' and 'b' of cable "
      "'rope' are 1.26 m apart, 5.0 % more than the 1.2 m of cable between them";
  const CommandRun validate = wiresim("validate " + stretch.string());
  EXPECT_EQ(validate.exit_code, 0) << validate.out;
  EXPECT_NE(validate.out.find(stretch.string() + warning), std::string::npos) << validate.out;
  const fs::path out = dir_ / "out_stretch";
  const CommandRun run = wiresim("run -q " + stretch.string() + " -o " + out.string());
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find(stretch.string() + warning), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(out / "results.json"));
}

}  // namespace
