// Contact bodies: one shape each, unique names, valid geometry, readable STL meshes.
#include <numbers>

#include <gtest/gtest.h>

#include "contact/stl_reader.h"
#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;

// kWorldJob with a bodies list; the first body is on line 10.
std::string with_bodies(std::string_view bodies) {
  return std::string(test::kWorldJob) + "bodies:\n" + std::string(bodies);
}

TEST(JobBodies, DuplicateNames) {
  expect_single_error(with_bodies("  - {name: b, sphere: {radius: 0.1}}\n"
                                  "  - {name: b, sphere: {radius: 0.2}}\n"),
                      11, 12, "bodies[1].name", "body name 'b' is used twice");
}

TEST(JobBodies, TwoShapesInOneBody) {
  expect_single_error(
      with_bodies("  - {name: b, sphere: {radius: 0.1}, box: {half_extents: [1, 1, 1]}}\n"), 10, 43,
      "bodies[0].box",
      "give only one of 'plane', 'sphere', 'cylinder', 'capsule', 'box' or 'mesh'");
}

TEST(JobBodies, NoShape) {
  expect_single_error(with_bodies("  - {name: b, link: world}\n"), 10, 5, "bodies[0]",
                      "a body needs a shape");
}

TEST(JobBodies, MisspeltShapeIsOneError) {
  expect_single_error(with_bodies("  - {name: b, spere: {radius: 1}}\n"), 10, 15, "bodies[0].spere",
                      "did you mean 'sphere'?");
}

TEST(JobBodies, CylinderOfZeroLength) {
  expect_single_error(with_bodies("  - {cylinder: {p0: [0, 0, 0], p1: [0, 0, 0], radius: 0.1}}\n"),
                      10, 36, "bodies[0].cylinder.p1", "a cylinder needs p1 different from p0");
}

TEST(JobBodies, ZeroPlaneNormal) {
  expect_single_error(with_bodies("  - {plane: {normal: [0, 0, 0]}}\n"), 10, 22,
                      "bodies[0].plane.normal", "must be a non-zero direction");
}

TEST(JobBodies, NonPositiveHalfExtent) {
  expect_single_error(with_bodies("  - {box: {half_extents: [1, 0, 1]}}\n"), 10, 26,
                      "bodies[0].box.half_extents", "every half extent must be positive");
}

TEST(JobBodies, SphereWithoutRadius) {
  expect_single_error(with_bodies("  - {sphere: {center: [0, 0, 0]}}\n"), 10, 14,
                      "bodies[0].sphere.radius", "missing required key 'radius'");
}

TEST(JobBodies, CapsuleFrameFromItsEndPoints) {
  // Axis from p0 (1, 0, 0) to p1 (1, 2, 0): origin at the midpoint, z_B along +y, length 2.
  const Job job = parse_job(
      with_bodies("  - {name: arm, capsule: {p0: [1, 0, 0], p1: [1, 2, 0], radius: 0.25}}\n"),
      "good.yaml");
  const BodySpec& b = job.bodies.at(0);
  EXPECT_EQ(b.link, kWorldLink);
  EXPECT_DOUBLE_EQ(b.length_m, 2.0);
  EXPECT_LT((b.X_LB.translation() - Eigen::Vector3d(1, 1, 0)).norm(), 1e-15);
  EXPECT_LT((b.X_LB.linear().col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((b.X_LB.linear().transpose() * b.X_LB.linear() - Eigen::Matrix3d::Identity()).norm(),
            1e-15);
}

TEST(JobBodiesMesh, StlIsResolvedScaledAndPlaced) {
  const test::TempDir dir;
  IndexedMesh tetra;
  tetra.vertices = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::filesystem::create_directories(dir.path() / "meshes");
  write_stl_ascii(dir.path() / "meshes" / "tetra.stl", tetra);
  const auto job_file =
      dir.write("job.yaml",
                "units: {length: mm}\n" +
                    test::with(with_bodies("  - {name: t, mesh: {file: meshes/tetra.stl, scale: 2, "
                                           "position: [0, 0, 500], rpy: [0, 0, 90]}}\n"),
                               "length: 2", "length: 2000"));
  const Job job = load_job(job_file);
  const BodySpec& b = job.bodies.at(0);
  EXPECT_EQ(b.shape, BodyShape::kMesh);
  EXPECT_EQ(b.mesh_path, dir.path() / "meshes" / "tetra.stl");
  EXPECT_TRUE(b.mesh_path.is_absolute());
  EXPECT_DOUBLE_EQ(b.mesh_scale, 2 * 0.001);  // file units -> mm (scale), mm -> m (units)
  EXPECT_LT((b.X_LB.translation() - Eigen::Vector3d(0, 0, 0.5)).norm(), 1e-15);
  EXPECT_LT((b.X_LB.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
}

TEST(JobBodiesMesh, BrokenStlIsReportedWithItsFile) {
  const test::TempDir dir;
  const auto stl = dir.write("broken.stl",
                             "solid x\n facet normal 0 0 1\n  outer loop\n"
                             "   vertex 0 0 abc\n");
  const auto job_file = dir.write("job.yaml", with_bodies("  - {mesh: {file: broken.stl}}\n"));
  try {
    (void)load_job(job_file);
    FAIL() << "accepted";
  } catch (const JobError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    const JobDiagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.mark.line, 10);
    EXPECT_EQ(d.mark.column, 19);
    EXPECT_EQ(d.mark.key_path, "bodies[0].mesh.file");
    EXPECT_EQ(d.message.rfind("cannot use mesh file 'broken.stl': ", 0), 0u) << d.message;
    EXPECT_NE(d.message.find(stl.string()), std::string::npos) << d.message;
  }
}

TEST(JobBodiesMesh, MissingStl) {
  const test::TempDir dir;
  const auto job_file = dir.write("job.yaml", with_bodies("  - {mesh: {file: none.stl}}\n"));
  try {
    (void)load_job(job_file);
    FAIL() << "accepted";
  } catch (const JobError& e) {
    EXPECT_NE(std::string(e.what()).find(":10:19: bodies[0].mesh.file: cannot use mesh file "
                                         "'none.stl'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace wiresim
