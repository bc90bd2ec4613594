#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "contact/body_frame.h"
#include "contact/cylinder.h"
#include "contact/mesh_shapes.h"
#include "contact/triangle_mesh.h"
#include "projection_checks.h"

namespace wiresim {
namespace {

using Eigen::Vector3d;

// Divergence theorem: a closed, outward-oriented mesh has this positive volume.
double enclosed_volume(const IndexedMesh& mesh) {
  double six_v = 0.0;
  for (const auto& t : mesh.triangles) {
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return six_v / 6.0;
}

TEST(MeshShapes, CylinderMeshIsClosedAndOutward) {
  const int n = 12;
  const IndexedMesh mesh =
      make_cylinder_mesh(Vector3d(0.1, 0.2, 0.3), Vector3d(0.5, 0.2, 1.3), 0.4, n);
  EXPECT_EQ(mesh.vertices.size(), std::size_t{2 * n + 2});
  EXPECT_EQ(mesh.triangles.size(), std::size_t{4 * n});
  const double length = Vector3d(0.4, 0.0, 1.0).norm();
  // Inscribed n-gon area n/2 R^2 sin(2 pi / n) times the length.
  EXPECT_NEAR(enclosed_volume(mesh), 0.5 * n * 0.16 * std::sin(2.0 * std::numbers::pi / n) * length,
              1e-14);
  EXPECT_THROW((void)make_cylinder_mesh(Vector3d::Zero(), Vector3d::UnitZ(), 0.4, 2),
               std::invalid_argument);
  EXPECT_THROW((void)make_cylinder_mesh(Vector3d::Zero(), Vector3d::Zero(), 0.4, 8),
               std::invalid_argument);
}

TEST(MeshShapes, BoxMeshIsClosedAndOutward) {
  const IndexedMesh mesh = make_box_mesh(Vector3d(0.5, 1.0, 1.5));
  EXPECT_EQ(mesh.triangles.size(), 12U);
  EXPECT_NEAR(enclosed_volume(mesh), 1.0 * 2.0 * 3.0, 1e-14);
  EXPECT_THROW((void)make_box_mesh(Vector3d(0.5, 0.0, 1.0)), std::invalid_argument);
}

// The tessellation error at mid-facet is exactly R (1 - cos(pi / n)) (the facet plane is at
// R cos(pi / n) from the axis) and it bounds the error everywhere (Hausdorff distance of nested
// convex solids), so the mesh converges to the analytic cylinder as n^-2.
TEST(MeshShapes, TessellatedCylinderConvergesToTheAnalyticOne) {
  const double radius = 0.3;
  const Vector3d p0(0.0, 0.0, 0.0);
  const Vector3d p1(0.0, 0.0, 1.0);
  Cylinder exact(p0, p1, radius);
  exact.set_pose(testing::skew_pose());
  const Vector3d e1 = internal::any_perpendicular(Vector3d::UnitZ());
  const Vector3d e2 = Vector3d::UnitZ().cross(e1);
  double previous_error = 1.0;
  for (const int n : {8, 16, 32, 64, 128}) {
    TriangleMesh mesh(make_cylinder_mesh(p0, p1, radius, n));
    mesh.set_pose(testing::skew_pose());
    const double bound = radius * (1.0 - std::cos(std::numbers::pi / n));
    const double mid = std::numbers::pi / n;  // the middle of side 0
    const Vector3d p_B = 0.7 * (std::cos(mid) * e1 + std::sin(mid) * e2) + 0.3 * Vector3d::UnitZ();
    const Vector3d p_W = testing::skew_pose() * p_B;
    const double error = mesh.project(p_W).signed_distance - exact.project(p_W).signed_distance;
    EXPECT_NEAR(error, bound, 1e-14) << n;
    std::mt19937 rng(static_cast<unsigned>(n));
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    std::uniform_real_distribution<double> z(-0.4, 1.4);
    double worst = 0.0;
    for (int trial = 0; trial < 500; ++trial) {
      const Vector3d q_W = testing::skew_pose() * Vector3d(u(rng), u(rng), z(rng));
      const double e =
          std::abs(mesh.project(q_W).signed_distance - exact.project(q_W).signed_distance);
      worst = std::max(worst, e);
    }
    EXPECT_LE(worst, bound + 1e-13) << n;
    EXPECT_LT(error, 0.26 * previous_error) << n;  // quadratic convergence: ratio -> 1/4
    previous_error = error;
  }
}

}  // namespace
}  // namespace wiresim
