// Files a job names (STL meshes, CSV waypoints) are untrusted: only regular files are read, only
// inside the job file's folder tree (canonical paths, symlinks resolved) unless allowed, and a
// mesh must have triangles the contact code can use.
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "contact/mesh_shapes.h"
#include "contact/stl_reader.h"
#include "job_test_support.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;
using test::kWorldJob;

// kWorldJob with one mesh body; its `file:` value is on line 10, column 19.
std::string mesh_job(const std::string& file, const std::string& extra = "") {
  return std::string(kWorldJob) + "bodies:\n  - {mesh: {file: " + file + extra + "}}\n";
}

// kRobotJob with its waypoints in a CSV file; the `csv:` value is on line 6, column 8.
std::string csv_job(const std::string& file) {
  return test::with(test::kRobotJob,
                    "  waypoints:\n    - {time: 0, joints: [0, 0.1]}\n"
                    "    - {time: 2, joints: [45, 0.2]}\n",
                    "  csv: " + file + "\n");
}

// The single diagnostic of a job that must be rejected.
JobDiagnostic single_error(const fs::path& job_file, const LoadOptions& options = {}) {
  try {
    (void)load_job(job_file, options);
  } catch (const JobError& e) {
    EXPECT_EQ(e.diagnostics().size(), 1u) << e.what();
    return e.diagnostics().front();
  }
  ADD_FAILURE() << job_file << " was accepted";
  return {};
}

void expect_at(const JobDiagnostic& d, int line, int column, const std::string& key_path,
               const std::string& fragment) {
  EXPECT_EQ(d.mark.line, line) << format_diagnostic(d);
  EXPECT_EQ(d.mark.column, column) << format_diagnostic(d);
  EXPECT_EQ(d.mark.key_path, key_path) << format_diagnostic(d);
  EXPECT_NE(d.message.find(fragment), std::string::npos) << format_diagnostic(d);
}

// A FIFO without a writer blocked the loader forever; it is refused at once.
TEST(JobFiles, FifoAsMeshOrCsvIsRefused) {
  const test::TempDir dir;
  ASSERT_EQ(::mkfifo((dir.path() / "pipe.stl").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((dir.path() / "pipe.csv").c_str(), 0600), 0);
  expect_at(single_error(dir.write("mesh.yaml", mesh_job("pipe.stl"))), 10, 19,
            "bodies[0].mesh.file", "it is a FIFO (named pipe), not a regular file");
  expect_at(single_error(dir.write("csv.yaml", csv_job("pipe.csv"))), 6, 8, "trajectory.csv",
            "cannot use waypoint file 'pipe.csv': it is a FIFO (named pipe), not a regular file");
  // The job file itself, too.
  ASSERT_EQ(::mkfifo((dir.path() / "job.yaml").c_str(), 0600), 0);
  const JobDiagnostic job = single_error(dir.path() / "job.yaml");
  EXPECT_EQ(job.message, "cannot read the job file: it is a FIFO (named pipe), not a regular file");
}

// /dev/zero was read until the allocation failed. Outside the job's folder it is not opened at
// all; allowed outside, it is refused as a device.
TEST(JobFiles, DeviceAsMeshIsRefused) {
  const test::TempDir dir;
  const fs::path job = dir.write("job.yaml", mesh_job("/dev/zero"));
  expect_at(single_error(job), 10, 19, "bodies[0].mesh.file",
            "mesh file '/dev/zero' lies outside the job file's folder");
  expect_at(single_error(job, LoadOptions{true}), 10, 19, "bodies[0].mesh.file",
            "it is a character device, not a regular file");
  expect_at(single_error(dir.write("dir.yaml", mesh_job("."))), 10, 19, "bodies[0].mesh.file",
            "it is a directory, not a regular file");
}

// A job from someone else must not read (or quote) files elsewhere on the machine.
TEST(JobFiles, FileOutsideTheJobFolderNeedsAllowOutside) {
  const test::TempDir dir;
  fs::create_directories(dir.path() / "job");
  write_stl_ascii(dir.path() / "secret.stl", make_box_mesh(Eigen::Vector3d(0.1, 0.1, 0.1)));
  dir.write("secret.csv", "time,J1,J2\n0,0,0.1\n2,45,0.2\n# the secret\n");
  const fs::path mesh = dir.write("job/mesh.yaml", mesh_job("../secret.stl"));
  const JobDiagnostic d = single_error(mesh);
  expect_at(d, 10, 19, "bodies[0].mesh.file",
            "mesh file '../secret.stl' lies outside the job file's folder " +
                (dir.path() / "job").string() + " (it resolves to " +
                (dir.path() / "secret.stl").string() + "); a job may name only files in its own " +
                "folder tree, unless wiresim is run with --allow-outside");
  EXPECT_EQ(d.message.find("solid"), std::string::npos);  // nothing of the file is quoted
  const Job allowed = load_job(mesh, LoadOptions{true});
  EXPECT_EQ(allowed.bodies[0].mesh_path, dir.path() / "secret.stl");

  const fs::path csv = dir.write("job/csv.yaml", csv_job("../secret.csv"));
  expect_at(single_error(csv), 6, 8, "trajectory.csv",
            "waypoint file '../secret.csv' lies outside the job file's folder");
  EXPECT_EQ(load_job(csv, LoadOptions{true}).trajectory.waypoints.size(), 2u);
  // An absolute path is judged by where it leads, too.
  const fs::path absolute =
      dir.write("job/abs.yaml", mesh_job((dir.path() / "secret.stl").string()));
  expect_at(single_error(absolute), 10, 19, "bodies[0].mesh.file", "lies outside");
}

// A symlink inside the folder that leads out of it is outside: paths are compared canonically.
TEST(JobFiles, SymlinkEscapeIsOutside) {
  const test::TempDir dir;
  fs::create_directories(dir.path() / "job" / "meshes");
  write_stl_ascii(dir.path() / "elsewhere.stl", make_box_mesh(Eigen::Vector3d(0.1, 0.1, 0.1)));
  fs::create_symlink(dir.path() / "elsewhere.stl", dir.path() / "job" / "meshes" / "link.stl");
  const fs::path job = dir.write("job/job.yaml", mesh_job("meshes/link.stl"));
  expect_at(single_error(job), 10, 19, "bodies[0].mesh.file",
            "(it resolves to " + (dir.path() / "elsewhere.stl").string() + ")");
  // A symlinked folder that leads out is no different.
  fs::create_directory_symlink(dir.path(), dir.path() / "job" / "up");
  expect_at(single_error(dir.write("job/up.yaml", mesh_job("up/elsewhere.stl"))), 10, 19,
            "bodies[0].mesh.file", "lies outside");
  // A symlink that stays inside is fine, and the job keeps the canonical path.
  write_stl_ascii(dir.path() / "job" / "meshes" / "box.stl",
                  make_box_mesh(Eigen::Vector3d(0.1, 0.1, 0.1)));
  fs::create_symlink("box.stl", dir.path() / "job" / "meshes" / "inside.stl");
  const Job inside = load_job(dir.write("job/inside.yaml", mesh_job("meshes/inside.stl")));
  EXPECT_EQ(inside.bodies[0].mesh_path, dir.path() / "job" / "meshes" / "box.stl");
}

std::string facet(const std::string& a, const std::string& b, const std::string& c) {
  return "facet normal 0 0 1\n outer loop\n  vertex " + a + "\n  vertex " + b + "\n  vertex " + c +
         "\n endloop\nendfacet\n";
}

// Zero-area triangles only: the run used to fail with "all triangles have zero area".
TEST(JobFiles, MeshWithoutUsableTrianglesIsRejected) {
  const test::TempDir dir;
  // Collinear corners (kept by welding, dropped by the contact code) and repeated corners.
  dir.write("flat.stl", "solid f\n" + facet("0 0 0", "1 0 0", "2 0 0") +
                            facet("0 0 0", "0 0 0", "0 1 0") + "endsolid f\n");
  expect_at(single_error(dir.write("job.yaml", mesh_job("flat.stl"))), 10, 19,
            "bodies[0].mesh.file",
            "mesh file 'flat.stl' has no usable triangle: all 2 of its triangles have zero area "
            "(degenerate)");
}

TEST(JobFiles, DegenerateTrianglesAmongGoodOnesAreAWarning) {
  const test::TempDir dir;
  std::string text = "solid b\n";
  const IndexedMesh box = make_box_mesh(Eigen::Vector3d(0.1, 0.1, 0.1));
  for (const Eigen::Vector3i& t : box.triangles) {
    const auto corner = [&](int c) {
      const Eigen::Vector3d& v = box.vertices[static_cast<std::size_t>(t[c])];
      return fmt::format("{} {} {}", v.x(), v.y(), v.z());
    };
    text += facet(corner(0), corner(1), corner(2));
  }
  text += facet("0 0 0", "0.05 0 0", "0.1 0 0") + "endsolid b\n";
  dir.write("box.stl", text);
  const Job job = load_job(dir.write("job.yaml", mesh_job("box.stl")));
  ASSERT_EQ(job.warnings.size(), 1u);
  expect_at(job.warnings[0], 10, 19, "bodies[0].mesh.file",
            "1 of the 13 triangles of mesh file 'box.stl' have zero area (degenerate) and are left "
            "out of contact");
}

TEST(JobFiles, MeshScaledBeyondTheBoundsIsRejected) {
  const test::TempDir dir;
  write_stl_ascii(dir.path() / "box.stl", make_box_mesh(Eigen::Vector3d(0.5, 0.5, 0.5)));
  expect_at(single_error(dir.write("job.yaml", mesh_job("box.stl", ", scale: 1e9"))), 10, 19,
            "bodies[0].mesh.file",
            "mesh file 'box.stl' reaches 5e+08 m from its origin with scale 1e+09, beyond the "
            "1e+04 m a coordinate may have");
}

// Every output names the job file (results.json is JSON, which needs UTF-8).
TEST(JobFiles, JobFileNameMustBePrintable) {
  const test::TempDir dir;
  const JobDiagnostic d = single_error(dir.write("job\xFF.yaml", std::string(kWorldJob)));
  EXPECT_EQ(d.mark.line, 0);
  EXPECT_EQ(d.message, "the job file's name is not printable UTF-8 text; rename the file");
}

}  // namespace
}  // namespace wiresim
