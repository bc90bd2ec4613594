// `bodies: [{from_robot: collision}]`: one contact body per URDF collision element, on its link,
// placed by the element's origin, and every mistake reported at its key.
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "contact/mesh_shapes.h"
#include "contact/stl_reader.h"
#include "job_test_support.h"

namespace wiresim {
namespace {

// base_link: a box 0.1 m above its origin; arm (turned by j1): a cylinder along x from x = 0.2
// to 0.8 and a sphere at x = 1; tool (fixed at x = 1.2 on arm): a 20 mm cube mesh in mm scaled
// to m; marker: nothing.
constexpr std::string_view kCellUrdf = R"(<robot name="cell">
  <link name="base_link">
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><box size="0.4 0.2 0.2"/></geometry></collision>
  </link>
  <link name="arm">
    <collision><origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.6"/></geometry></collision>
    <collision name="knob"><origin xyz="1 0 0"/><geometry><sphere radius="0.08"/></geometry></collision>
  </link>
  <link name="tool">
    <collision><geometry><mesh filename="meshes/cube.stl" scale="0.001 0.002 0.001"/></geometry></collision>
  </link>
  <link name="marker"/>
  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="arm"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="arm"/><child link="tool"/><origin xyz="1.2 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="j3" type="fixed">
    <parent link="arm"/><child link="marker"/><origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
</robot>
)";

// The job's bodies list starts on line 6.
std::string cell_job(std::string_view bodies) {
  return std::string(R"(robot:
  urdf: cell.urdf
trajectory:
  waypoints: [{time: 0, joints: [0]}, {time: 1, joints: [30]}]
  steps: 2
bodies:
)") + std::string(bodies) +
         R"(cables:
  - name: c
    length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {position: [0, -1, 0], tangent: [1, 0, 0]}
      - {position: [1, -1, 0], tangent: [1, 0, 0]}
)";
}

// A folder with cell.urdf, its cube mesh (20 mm edges, in mm) and job.yaml.
struct Cell {
  test::TempDir dir;
  std::filesystem::path job;
  explicit Cell(std::string_view bodies, std::string_view urdf = kCellUrdf) {
    std::filesystem::create_directories(dir.path() / "meshes");
    write_stl_binary(dir.path() / "meshes" / "cube.stl",
                     make_box_mesh(Eigen::Vector3d(10, 10, 10)));
    dir.write("cell.urdf", urdf);
    job = dir.write("job.yaml", cell_job(bodies));
  }
};

std::vector<JobDiagnostic> errors_of(const std::filesystem::path& job) {
  try {
    (void)load_job(job);
  } catch (const JobError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

void expect_one_error(const Cell& cell, int line, int column, const std::string& key_path,
                      const std::string& fragment) {
  const std::vector<JobDiagnostic> errors = errors_of(cell.job);
  ASSERT_EQ(errors.size(), 1u) << (errors.empty() ? "" : format_diagnostic(errors[1]));
  const JobDiagnostic& d = errors[0];
  EXPECT_EQ(d.mark.line, line) << format_diagnostic(d);
  EXPECT_EQ(d.mark.column, column) << format_diagnostic(d);
  EXPECT_EQ(d.mark.key_path, key_path) << format_diagnostic(d);
  EXPECT_NE(d.message.find(fragment), std::string::npos) << d.message;
}

const BodySpec& body_named(const Job& job, const std::string& name) {
  for (const BodySpec& b : job.bodies) {
    if (b.name == name) return b;
  }
  throw std::runtime_error("no body " + name);
}

TEST(JobRobotBodies, OneBodyPerCollisionElementOnItsLink) {
  const Cell cell(
      "  - {name: floor, plane: {normal: [0, 0, 1]}}\n"
      "  - {from_robot: collision}\n");
  const Job job = load_job(cell.job);
  ASSERT_EQ(job.bodies.size(), 5u);  // the floor, then base_link 1, arm 2, tool 1, marker 0
  EXPECT_EQ(job.bodies[0].name, "floor");
  EXPECT_FALSE(job.bodies[0].from_robot);
  const Kinematics& k = *job.robot->kinematics;
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"base_link/collision_0", "base_link"},
      {"arm/collision_0", "arm"},
      {"arm/collision_1", "arm"},
      {"tool/collision_0", "tool"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const BodySpec& b = job.bodies[i + 1];
    EXPECT_EQ(b.name, expected[i].first);
    EXPECT_EQ(k.link_name(b.link), expected[i].second);
    ASSERT_TRUE(b.from_robot);
    EXPECT_EQ(b.from_robot, job.bodies[1].from_robot);  // one entry
    EXPECT_EQ(b.inflate_m, 0.0);
  }
  const BodySpec& box = body_named(job, "base_link/collision_0");
  EXPECT_EQ(box.shape, BodyShape::kBox);
  EXPECT_LT((box.half_extents_m - Eigen::Vector3d(0.2, 0.1, 0.1)).norm(), 1e-15);
  EXPECT_LT((box.X_LB.translation() - Eigen::Vector3d(0, 0, 0.1)).norm(), 1e-15);
  const BodySpec& cylinder = body_named(job, "arm/collision_0");
  EXPECT_EQ(cylinder.shape, BodyShape::kCylinder);
  EXPECT_DOUBLE_EQ(cylinder.radius_m, 0.05);
  EXPECT_DOUBLE_EQ(cylinder.length_m, 0.6);
  // The element's z axis, the cylinder's, is the link's x after pitch 90 deg.
  EXPECT_LT((cylinder.X_LB.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  const BodySpec& sphere = body_named(job, "arm/collision_1");
  EXPECT_EQ(sphere.shape, BodyShape::kSphere);
  EXPECT_DOUBLE_EQ(sphere.radius_m, 0.08);
  const BodySpec& mesh = body_named(job, "tool/collision_0");
  EXPECT_EQ(mesh.shape, BodyShape::kMesh);
  EXPECT_EQ(mesh.mesh_path, cell.dir.path() / "meshes" / "cube.stl");
  EXPECT_DOUBLE_EQ(mesh.mesh_scale, 1.0);  // a URDF is in metres whatever the job's units
  EXPECT_EQ(mesh.mesh_axis_scale, Eigen::Vector3d(0.001, 0.002, 0.001));
}

TEST(JobRobotBodies, InflateAndExclude) {
  const Cell cell("  - {from_robot: collision, inflate: 5, exclude: [arm, marker]}\n");
  // (lengths in m: 5 m is a lot, but valid)
  const Job job = load_job(cell.job);
  ASSERT_EQ(job.bodies.size(), 2u);
  EXPECT_EQ(job.bodies[0].name, "base_link/collision_0");
  EXPECT_EQ(job.bodies[1].name, "tool/collision_0");
  EXPECT_DOUBLE_EQ(job.bodies[0].inflate_m, 5.0);
  EXPECT_EQ(job.bodies[0].from_robot->exclude, (std::vector<std::string>{"arm", "marker"}));
}

TEST(JobRobotBodies, CablesNameTheGeneratedBodies) {
  const Cell cell("  - {from_robot: collision}\n");
  const std::string text =
      test::with(cell_job("  - {from_robot: collision}\n"), "youngs_modulus: 1.0e9\n",
                 "youngs_modulus: 1.0e9\n    contact: {bodies: [arm/collision_1, "
                 "tool/colision_0]}\n");
  const auto job = cell.dir.write("job.yaml", text);
  const std::vector<JobDiagnostic> errors = errors_of(job);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].mark.key_path, "cables[0].contact.bodies[1]");
  EXPECT_NE(errors[0].message.find("did you mean 'tool/collision_0'?"), std::string::npos)
      << errors[0].message;
  const std::string good = test::with(text, "tool/colision_0", "tool/collision_0");
  const Job ok = load_job(cell.dir.write("job.yaml", good));
  EXPECT_EQ(ok.cables[0].contact.bodies,
            (std::vector<std::string>{"arm/collision_1", "tool/collision_0"}));
}

TEST(JobRobotBodies, UnknownLinkInExcludeWithDidYouMean) {
  const Cell cell("  - {from_robot: collision, exclude: [arm, tol]}\n");
  expect_one_error(cell, 7, 44, "bodies[0].exclude[1]",
                   "the robot has no link 'tol' (did you mean 'tool'?); its links are "
                   "'base_link', 'arm', 'tool', 'marker'");
}

TEST(JobRobotBodies, NegativeInflate) {
  const Cell cell("  - {from_robot: collision, inflate: -0.005}\n");
  expect_one_error(cell, 7, 38, "bodies[0].inflate", "must not be negative, got -0.005");
}

TEST(JobRobotBodies, UnknownKindAndKeys) {
  const Cell cell("  - {from_robot: colision, name: robot}\n");
  const std::vector<JobDiagnostic> errors = errors_of(cell.job);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].mark.key_path, "bodies[0].from_robot");
  EXPECT_NE(errors[0].message.find("did you mean 'collision'?"), std::string::npos)
      << errors[0].message;
  EXPECT_EQ(errors[1].mark.key_path, "bodies[0].name");
}

TEST(JobRobotBodies, ADhRobotHasNoCollisionGeometry) {
  const std::string job =
      test::with(test::kRobotJob, "cables:", "bodies:\n  - {from_robot: collision}\ncables:");
  test::expect_single_error(
      job, 11, 18, "bodies[0].from_robot",
      "a DH robot has no collision geometry: 'from_robot' needs a URDF robot");
}

TEST(JobRobotBodies, NeedsARobot) {
  const std::string job = std::string(test::kWorldJob) + "bodies:\n  - {from_robot: collision}\n";
  test::expect_single_error(job, 10, 18, "bodies[0].from_robot",
                            "'from_robot' makes bodies of a robot's links, and this job has none");
}

TEST(JobRobotBodies, MeshThatIsNotStl) {
  Cell cell("  - {from_robot: collision}\n",
            test::with(kCellUrdf, "meshes/cube.stl", "meshes/cube.dae"));
  cell.dir.write("meshes/cube.dae", "<COLLADA/>");
  expect_one_error(cell, 7, 18, "bodies[0].from_robot",
                   "link 'tool', collision 0 (URDF line 11): mesh 'meshes/cube.dae' is not an STL "
                   "file");
}

TEST(JobRobotBodies, BrokenStl) {
  const Cell cell("  - {from_robot: collision}\n");
  cell.dir.write("meshes/cube.stl",
                 "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 abc\n");
  expect_one_error(cell, 7, 18, "bodies[0].from_robot",
                   "link 'tool', collision 0 (URDF line 11): cannot use mesh file "
                   "'meshes/cube.stl': ");
}

TEST(JobRobotBodies, MissingMeshIsReportedAtTheUrdf) {
  Cell cell("  - {from_robot: collision}\n");
  std::filesystem::remove(cell.dir.path() / "meshes" / "cube.stl");
  expect_one_error(cell, 2, 9, "robot.urdf", "mesh file 'meshes/cube.stl' not found");
}

TEST(JobRobotBodies, TwoEntriesMakeTheSameNamesTwice) {
  const Cell cell(
      "  - {from_robot: collision, exclude: [arm, tool]}\n"
      "  - {from_robot: collision, exclude: [base_link, tool]}\n"
      "  - {from_robot: collision, exclude: [arm, base_link]}\n"
      "  - {name: arm/collision_0, sphere: {radius: 0.1}}\n");
  const std::vector<JobDiagnostic> errors = errors_of(cell.job);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].mark.key_path, "bodies[3].name");
  EXPECT_NE(errors[0].message.find("body name 'arm/collision_0' is used twice"), std::string::npos);
}

TEST(JobRobotBodies, EverythingExcluded) {
  const Cell cell("  - {from_robot: collision, exclude: [base_link, arm, tool]}\n");
  expect_one_error(cell, 7, 18, "bodies[0].from_robot",
                   "the URDF has no <collision> element on the links not excluded");
}

}  // namespace
}  // namespace wiresim
