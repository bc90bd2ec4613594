// The contact bodies of `from_robot: collision` where the URDF puts them: a box, a cylinder and
// a sphere at their element origins on a moving link, and an inflated mesh, probed at points
// whose depth is known.
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "contact/mesh_shapes.h"
#include "contact/stl_reader.h"
#include "job/load_job.h"
#include "sim/bodies.h"
#include "sim/motion.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;

// base_link: box 0.4 x 0.2 x 0.2 centred 0.1 m above its origin. arm, 0.5 m up and turned by j1
// about z: a cylinder r = 0.05 along the arm's x from 0.2 to 0.8 (its element turned by pitch
// 90 deg), a sphere r = 0.08 at x = 1. tool at x = 1.2 on the arm: a 20 mm cube (mm, scaled).
constexpr const char* kUrdf = R"(<robot name="cell">
  <link name="base_link">
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><box size="0.4 0.2 0.2"/></geometry></collision>
  </link>
  <link name="arm">
    <collision><origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.6"/></geometry></collision>
    <collision><origin xyz="1 0 0"/><geometry><sphere radius="0.08"/></geometry></collision>
  </link>
  <link name="tool">
    <collision><geometry><mesh filename="cube.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="arm"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="arm"/><child link="tool"/><origin xyz="1.2 0 0" rpy="0 0 0"/>
  </joint>
</robot>
)";

class RobotBodies : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_robot_bodies_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "cell.urdf") << kUrdf;
    write_stl_binary(dir_ / "cube.stl", make_box_mesh(Eigen::Vector3d(10, 10, 10)));
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The job with the robot turned to j1 = 90 deg (a single waypoint: it holds the pose).
  Job job(const std::string& entry) const {
    std::ofstream(dir_ / "job.yaml") << R"(robot: {urdf: cell.urdf}
trajectory: {waypoints: [{time: 0, joints: [90]}], steps: 1}
bodies:
  - )" << entry << R"(
cables:
  - name: c
    length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {position: [-1, -1, 0], tangent: [1, 0, 0]}
      - {position: [0, -1, 0], tangent: [1, 0, 0]}
)";
    return load_job(dir_ / "job.yaml");
  }

  fs::path dir_;
};

// Signed distance of body `name` at p_W with the bodies placed at the job's first pose.
double distance(const Job& job, const std::string& name, const Eigen::Vector3d& p_W) {
  Bodies bodies(job);
  Motion motion(job);
  motion.evaluate(motion.start_time());
  bodies.place(motion);
  for (int i = 0; i < bodies.size(); ++i) {
    if (bodies.body(i).name() == name) return bodies.body(i).project(p_W).signed_distance;
  }
  ADD_FAILURE() << "no body " << name;
  return 0.0;
}

TEST_F(RobotBodies, PrimitivesSitAtTheirElementOrigins) {
  const Job j = job("{from_robot: collision}");
  // The box spans z in [0, 0.2], y in [-0.1, 0.1] (base_link at the world origin): 30 mm below
  // its top face and well inside its x and y extent.
  EXPECT_NEAR(distance(j, "base_link/collision_0", {0.05, 0.02, 0.17}), -0.03, 1e-12);
  EXPECT_NEAR(distance(j, "base_link/collision_0", {0.0, 0.0, 0.25}), 0.05, 1e-12);
  // j1 = 90 deg turns the arm's x to the world's y; the arm's origin is 0.5 m up. A point 20 mm
  // from the cylinder's axis, 0.5 m out along it, lies 30 mm deep; one beyond its end cap
  // (y = 0.8 + 0.01) 10 mm outside, as the axis runs along y from 0.2 to 0.8.
  EXPECT_NEAR(distance(j, "arm/collision_0", {0.02, 0.5, 0.5}), -0.03, 1e-12);
  EXPECT_NEAR(distance(j, "arm/collision_0", {0.0, 0.81, 0.5}), 0.01, 1e-12);
  // With j1 = 0 the same points would be far outside: the cylinder would lie along x.
  EXPECT_GT(distance(j, "arm/collision_0", {0.5, 0.02, 0.5}), 0.4);
  // The sphere at y = 1 (arm x = 1): 50 mm from its centre, 30 mm deep.
  EXPECT_NEAR(distance(j, "arm/collision_1", {0.0, 1.05, 0.5}), -0.03, 1e-12);
  // The cube (10 mm half side, scaled from mm) at y = 1.2: 4 mm inside its +z face.
  EXPECT_NEAR(distance(j, "tool/collision_0", {0.001, 1.2, 0.506}), -0.004, 1e-12);
}

TEST_F(RobotBodies, InflateGrowsEverySolidByItsMargin) {
  const Job j = job("{from_robot: collision, inflate: 0.015}");
  EXPECT_NEAR(distance(j, "base_link/collision_0", {0.05, 0.02, 0.17}), -0.045, 1e-12);
  EXPECT_NEAR(distance(j, "base_link/collision_0", {0.0, 0.0, 0.25}), 0.035, 1e-12);
  EXPECT_NEAR(distance(j, "arm/collision_0", {0.02, 0.5, 0.5}), -0.045, 1e-12);
  EXPECT_NEAR(distance(j, "arm/collision_1", {0.0, 1.05, 0.5}), -0.045, 1e-12);
  // Outside the cube's corner (x, y, z all 5 mm beyond it): the offset surface is rounded there,
  // sqrt(3) * 5 mm from the corner, so the point is 15 - 8.66 mm inside the grown solid.
  const double corner = std::sqrt(3.0) * 0.005;
  EXPECT_NEAR(distance(j, "tool/collision_0", {0.015, 1.215, 0.515}), corner - 0.015, 1e-12);
}

}  // namespace
}  // namespace wiresim
