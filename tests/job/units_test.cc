// `units:` converts every length and angle once; forces, stiffnesses and times stay SI.
#include "job/units.h"

#include <numbers>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(JobUnits, RadiansAndMillimetres) {
  const Job job = parse_job(R"(units: {angle: rad, length: mm}
robot:
  base: {position: [100, 0, 0], rpy: [0, 0, 1.5707963267948966]}
  joints:
    - {a: 0, alpha: 0, d: 500, limits: [-3, 3], max_speed: 2}
    - {type: prismatic, a: 300, alpha: 1.5707963267948966, limits: [0, 500], max_speed: 250}
trajectory:
  waypoints: [{time: 0, joints: [0.5, 100]}]
  step_size: 0.1
  max_joint_increment: 0.01
cables:
  - length: 2000
    radius: 10
    youngs_modulus: 1.0e9
    weight_per_length: 3
    attachments:
      - {link: 1, position: [0, 0, 0]}
      - {link: 2, position: [0, 0, 100], tangent: [0, 0, 1], s: 2000}
    contact: {ignore_near_attachments: 50}
solver: {max_increment: 5}
render: {camera: {eye: [1000, 0, 0], target: [0, 0, 0], fov: 0.5}}
)",
                            "units.yaml");
  EXPECT_FALSE(job.angles_in_degrees);
  const RobotSpec& r = *job.robot;
  EXPECT_DOUBLE_EQ(r.X_W0.translation().x(), 0.1);
  EXPECT_LT((r.X_W0.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(r.dh_joints[0].d, 0.5);
  EXPECT_DOUBLE_EQ(r.dh_joints[0].upper, 3.0);      // rad, unchanged
  EXPECT_DOUBLE_EQ(r.dh_joints[0].max_speed, 2.0);  // rad/s
  EXPECT_DOUBLE_EQ(r.dh_joints[1].a_prev, 0.3);
  EXPECT_DOUBLE_EQ(r.dh_joints[1].upper, 0.5);       // prismatic: mm -> m
  EXPECT_DOUBLE_EQ(r.dh_joints[1].max_speed, 0.25);  // mm/s -> m/s
  EXPECT_DOUBLE_EQ(job.trajectory.waypoints[0].q[0], 0.5);
  EXPECT_DOUBLE_EQ(job.trajectory.waypoints[0].q[1], 0.1);
  EXPECT_DOUBLE_EQ(job.trajectory.max_joint_increment_rad, 0.01);
  EXPECT_DOUBLE_EQ(job.trajectory.step_size_s, 0.1);  // seconds are seconds
  const CableSpec& c = job.cables[0];
  EXPECT_DOUBLE_EQ(c.length_m, 2.0);
  EXPECT_DOUBLE_EQ(c.radius_m, 0.01);
  EXPECT_DOUBLE_EQ(c.youngs_modulus_Pa, 1.0e9);    // Pa, not scaled
  EXPECT_DOUBLE_EQ(c.weight_per_length_N_m, 3.0);  // N/m, not scaled
  EXPECT_DOUBLE_EQ(c.attachments[1].s_m, 2.0);
  EXPECT_DOUBLE_EQ(c.attachments[1].p_L.z(), 0.1);
  EXPECT_DOUBLE_EQ(c.contact.ignore_near_attachments_m.value_or(-1.0), 0.05);
  EXPECT_DOUBLE_EQ(job.solver.max_increment_m.value_or(-1.0), 0.005);
  ASSERT_EQ(job.render.cameras.size(), 1u);
  EXPECT_DOUBLE_EQ(job.render.cameras[0].eye_W->x(), 1.0);
  EXPECT_DOUBLE_EQ(job.render.cameras[0].fov_deg, 0.5 * 180 / kPi);  // stored in degrees
}

TEST(JobUnits, DefaultsAreDegreesAndMetres) {
  const Job job = parse_job(std::string(test::kWorldJob) + "gravity: [0, 0, -9.81]\n", "d.yaml");
  EXPECT_TRUE(job.angles_in_degrees);
  EXPECT_EQ(job.gravity_W, Eigen::Vector3d(0, 0, -1));  // only the direction is kept
  EXPECT_EQ(job.cables[0].length_m, 2.0);
  EXPECT_EQ(job.cables[0].elements, 16);
  EXPECT_EQ(job.cables[0].gauss_points, 6);
  EXPECT_FALSE(job.cables[0].contact.ignore_near_attachments_m);  // the adjacent elements
  EXPECT_FALSE(job.solver.max_increment_m);                       // auto
  // "auto" smoothing is resolved by the loader: a quarter of the cable radius.
  EXPECT_DOUBLE_EQ(job.cables[0].contact.smoothing_m, 0.25 * job.cables[0].radius_m);
  ASSERT_EQ(job.render.cameras.size(), 1u);
  EXPECT_EQ(job.render.cameras[0].view, "iso");
  EXPECT_EQ(job.trajectory.step_count, 0);  // nothing moves
}

TEST(JobUnits, RollPitchYawIsFixedAxesXyz) {
  // R = Rz(yaw) Ry(pitch) Rx(roll). With roll = yaw = 90 deg: z -> Rx: -y -> Rz: +x.
  const Eigen::Matrix3d R = job_detail::rotation_from_rpy(Eigen::Vector3d(kPi / 2, 0, kPi / 2));
  EXPECT_LT((R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_LT((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  // Pitch alone turns x toward -z (right-handed about y).
  const Eigen::Matrix3d P = job_detail::rotation_from_rpy(Eigen::Vector3d(0, kPi / 2, 0));
  EXPECT_LT((P * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

TEST(JobUnits, ZToAxisHandlesTheAntiparallelCase) {
  const Eigen::Matrix3d R = job_detail::rotation_z_to(-Eigen::Vector3d::UnitZ());
  EXPECT_LT((R * Eigen::Vector3d::UnitZ() + Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace wiresim
