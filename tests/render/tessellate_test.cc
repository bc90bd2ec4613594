#include "render/tessellate.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace wiresim::render {
namespace {

Eigen::Vector3d vertex(const TriMesh& m, std::size_t i) {
  return {m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]};
}
Eigen::Vector3d normal(const TriMesh& m, std::size_t i) {
  return {m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]};
}

// For a solid that is convex about `centre`, every triangle must be wound counter-clockwise
// seen from outside (its geometric normal points away from the centre) or back-face culling
// would show the inside; and vertex normals must be unit and outward.
void expect_outward(const TriMesh& m, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  ASSERT_GT(m.triangle_count(), 0u);
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const Eigen::Vector3d a = vertex(m, m.indices[3 * t]);
    const Eigen::Vector3d b = vertex(m, m.indices[3 * t + 1]);
    const Eigen::Vector3d c = vertex(m, m.indices[3 * t + 2]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;  // pole triangles of a sphere are degenerate by design
    ASSERT_GT(n.dot((a + b + c) / 3.0 - centre), 0.0) << "triangle " << t;
  }
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    ASSERT_NEAR(normal(m, i).norm(), 1.0, 1e-6);
    ASSERT_GE(normal(m, i).dot(vertex(m, i) - centre), 0.0) << "vertex " << i;
  }
}

TEST(Tessellate, SphereVerticesLieOnSphere) {
  const TriMesh m = tessellate_sphere(0.3, 24, 12);
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    EXPECT_NEAR(vertex(m, i).norm(), 0.3, 1e-6);
  }
  expect_outward(m);
}

TEST(Tessellate, PrimitivesAreClosedAndOutward) {
  expect_outward(tessellate_cylinder(0.1, 0.5, 16));
  expect_outward(tessellate_capsule(0.1, 0.5, 16, 8));
  expect_outward(tessellate_box({0.1, 0.2, 0.3}));
}

TEST(Tessellate, CapsuleSpansItsLengthPlusTwoRadii) {
  const TriMesh m = tessellate_capsule(0.1, 0.5, 16, 8);
  double z0 = 1e9, z1 = -1e9;
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    z0 = std::min(z0, vertex(m, i).z());
    z1 = std::max(z1, vertex(m, i).z());
    // Every vertex is one radius from the axis segment.
    const double zc = std::clamp(vertex(m, i).z(), -0.25, 0.25);
    EXPECT_NEAR((vertex(m, i) - Eigen::Vector3d(0, 0, zc)).norm(), 0.1, 1e-6);
  }
  EXPECT_NEAR(z0, -0.35, 1e-6);
  EXPECT_NEAR(z1, 0.35, 1e-6);
}

TEST(Tessellate, BoxCornersMatchHalfExtents) {
  const TriMesh m = tessellate_box({0.1, 0.2, 0.3});
  EXPECT_EQ(m.vertex_count(), 24u);
  EXPECT_EQ(m.triangle_count(), 12u);
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    EXPECT_NEAR(std::abs(vertex(m, i).x()), 0.1, 1e-6);
    EXPECT_NEAR(std::abs(vertex(m, i).y()), 0.2, 1e-6);
    EXPECT_NEAR(std::abs(vertex(m, i).z()), 0.3, 1e-6);
  }
}

TEST(Tessellate, MeshIsFlatShadedAndValidated) {
  RenderMesh tet;
  tet.vertices_B = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {1, 1, 2}};  // last degenerate
  const TriMesh m = tessellate_mesh(tet);
  EXPECT_EQ(m.triangle_count(), 4u);
  expect_outward(m, Eigen::Vector3d(0.25, 0.25, 0.25));
  tet.triangles.push_back({0, 1, 4});
  EXPECT_THROW((void)tessellate_mesh(tet), std::invalid_argument);
}

TEST(Tessellate, TubeRingsSurroundCentrelineWithoutTwist) {
  RenderCable cable;
  cable.radius_m = 0.02;
  for (int i = 0; i <= 50; ++i) {
    const double a = 3.0 * i / 50.0;  // a helix: curvature and torsion everywhere
    cable.centreline_W.emplace_back(0.3 * std::cos(a), 0.3 * std::sin(a), 0.1 * a);
    cable.field.push_back(i);
  }
  const int sides = 12;
  const TriMesh m = tessellate_tube(cable, 0.0, 50.0, sides);
  ASSERT_EQ(m.vertex_count(), 51u * sides + 2u * (sides + 1));
  ASSERT_EQ(m.colours.size(), 4 * m.vertex_count());
  for (std::size_t i = 0; i < 51; ++i) {
    for (int j = 0; j < sides; ++j) {
      const std::size_t v = i * sides + static_cast<std::size_t>(j);
      const Eigen::Vector3d d = vertex(m, v) - cable.centreline_W[i];
      EXPECT_NEAR(d.norm(), 0.02, 1e-6);
      EXPECT_NEAR(normal(m, v).dot(d.normalized()), 1.0, 1e-5);
    }
    if (i > 0) {
      // Parallel transport: seam vertex j = 0 moves little between neighbouring rings.
      const Eigen::Vector3d prev = normal(m, (i - 1) * sides);
      EXPECT_GT(prev.dot(normal(m, i * sides)), 0.95) << "ring " << i;
    }
  }
  // First ring is coloured with field 0 (viridis start), last with field 50 (viridis end).
  EXPECT_EQ(m.colours[0], 0x44);
  EXPECT_EQ(m.colours[4 * 50 * sides], 0xfd);
}

TEST(Tessellate, TubeRejectsMismatchedField) {
  RenderCable cable;
  cable.centreline_W = {{0, 0, 0}, {1, 0, 0}};
  cable.field = {1.0};
  EXPECT_THROW((void)tessellate_tube(cable, 0.0, 1.0, 8), std::invalid_argument);
  cable.field.clear();
  cable.centreline_W.resize(1);
  EXPECT_EQ(tessellate_tube(cable, 0.0, 1.0, 8).vertex_count(), 0u);
}

}  // namespace
}  // namespace wiresim::render
