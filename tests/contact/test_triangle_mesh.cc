#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "contact/box.h"
#include "contact/mesh_shapes.h"
#include "contact/triangle_mesh.h"
#include "projection_checks.h"

namespace wiresim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::Vector3i;

const Vector3d kHalf(0.5, 0.7, 0.9);

// A 2m-pointed star prism, z in [0, 1]: vertex k of each ring at angle k pi / m, radius 1 for
// even k and 0.5 for odd k, so the odd vertical edges are reflex (concave).
IndexedMesh star_prism(int m) {
  IndexedMesh mesh;
  const int n = 2 * m;
  for (int ring = 0; ring < 2; ++ring) {
    for (int k = 0; k < n; ++k) {
      const double angle = std::numbers::pi * k / m;
      const double r = k % 2 == 0 ? 1.0 : 0.5;
      mesh.vertices.emplace_back(r * std::cos(angle), r * std::sin(angle), double(ring));
    }
  }
  mesh.vertices.emplace_back(0.0, 0.0, 0.0);
  mesh.vertices.emplace_back(0.0, 0.0, 1.0);
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    mesh.triangles.emplace_back(k, k1, n + k1);
    mesh.triangles.emplace_back(k, n + k1, n + k);
    mesh.triangles.emplace_back(2 * n, k1, k);
    mesh.triangles.emplace_back(2 * n + 1, n + k, n + k1);
  }
  return mesh;
}

// The outward normal of the star's side from ring vertex i to i + 1.
Vector3d star_side_normal(const IndexedMesh& star, int i, int j) {
  return (star.vertices[j] - star.vertices[i]).cross(Vector3d::UnitZ()).normalized();
}

TEST(TriangleMesh, BoxMeshFaceEdgeVertexRegions) {
  const TriangleMesh mesh(make_box_mesh(kHalf));
  // Face: above the +z face, off its diagonal.
  MeshProjection face = mesh.project_detailed(Vector3d(0.1, -0.3, 1.4));
  EXPECT_EQ(face.feature, TriangleFeature::kFace);
  EXPECT_NEAR(face.surface.signed_distance, 0.5, 1e-15);
  EXPECT_TRUE(face.surface.normal_W.isApprox(Vector3d::UnitZ()));
  EXPECT_TRUE(face.surface.point_W.isApprox(Vector3d(0.1, -0.3, 0.9)));
  EXPECT_TRUE(face.surface.dnormal_dp_W.isZero());
  // Edge: beyond the (+x, +y) edge, distance sqrt(0.3^2 + 0.4^2) = 0.5.
  MeshProjection edge = mesh.project_detailed(Vector3d(0.8, 1.1, 0.2));
  EXPECT_TRUE(is_edge(edge.feature));
  const Vector3d n_edge(0.6, 0.8, 0.0);
  EXPECT_NEAR(edge.surface.signed_distance, 0.5, 1e-15);
  EXPECT_TRUE(edge.surface.normal_W.isApprox(n_edge, 1e-14));
  EXPECT_TRUE(edge.surface.point_W.isApprox(Vector3d(0.5, 0.7, 0.2)));
  EXPECT_TRUE(
      edge.surface.dnormal_dp_W.isApprox((Matrix3d::Identity() - n_edge * n_edge.transpose() -
                                          Vector3d::UnitZ() * Vector3d::UnitZ().transpose()) /
                                             0.5,
                                         1e-13));
  // Vertex: beyond (-,-,-) by (-1, -2, -2): distance 3.
  MeshProjection vertex = mesh.project_detailed(Vector3d(-1.5, -2.7, -2.9));
  EXPECT_TRUE(is_vertex(vertex.feature));
  const Vector3d n_vertex = Vector3d(-1.0, -2.0, -2.0) / 3.0;
  EXPECT_NEAR(vertex.surface.signed_distance, 3.0, 1e-14);
  EXPECT_TRUE(vertex.surface.normal_W.isApprox(n_vertex, 1e-14));
  EXPECT_TRUE(vertex.surface.dnormal_dp_W.isApprox(
      (Matrix3d::Identity() - n_vertex * n_vertex.transpose()) / 3.0, 1e-13));
}

TEST(TriangleMesh, FlatDiagonalBehavesLikeTheFace) {
  // Above the diagonal (-,-,+)-(+,+,+) that splits the +z face: Ericson reports an edge, but
  // the edge is flat, so the answer is the face's: no curvature.
  const TriangleMesh mesh(make_box_mesh(kHalf));
  const SurfaceProjection s = mesh.project(Vector3d(0.1, 0.14, 1.4));
  EXPECT_NEAR(s.signed_distance, 0.5, 1e-15);
  EXPECT_TRUE(s.normal_W.isApprox(Vector3d::UnitZ()));
  EXPECT_LT(s.dnormal_dp_W.norm(), 1e-12);
}

TEST(TriangleMesh, InsideAClosedMeshIsNegativeAndPushesOut) {
  const TriangleMesh mesh(make_box_mesh(kHalf));
  const SurfaceProjection s = mesh.project(Vector3d(0.1, 0.6, -0.2));
  EXPECT_NEAR(s.signed_distance, -0.1, 1e-15);
  EXPECT_TRUE(s.normal_W.isApprox(Vector3d::UnitY()));
  EXPECT_TRUE(s.point_W.isApprox(Vector3d(0.1, 0.7, -0.2)));
  // The centre: deepest point, nearest face -x or +x at 0.5.
  const SurfaceProjection centre = mesh.project(Vector3d::Zero());
  testing::expect_invariants(centre, Vector3d::Zero());
  EXPECT_NEAR(centre.signed_distance, -0.5, 1e-15);
  EXPECT_NEAR(std::abs(centre.normal_W.x()), 1.0, 1e-15);
}

TEST(TriangleMesh, AgreesWithTheAnalyticBoxEverywhere) {
  // A convex mesh's signed distance is the box's exactly, in and out, under a pose.
  TriangleMesh mesh(make_box_mesh(kHalf));
  Box box(kHalf);
  mesh.set_pose(testing::skew_pose());
  box.set_pose(testing::skew_pose());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vector3d p_W = testing::skew_pose() * Vector3d(u(rng), u(rng), u(rng));
    const SurfaceProjection m = mesh.project(p_W);
    const SurfaceProjection b = box.project(p_W);
    testing::expect_invariants(m, p_W);
    ASSERT_NEAR(m.signed_distance, b.signed_distance, 1e-12) << p_W.transpose();
    ASSERT_TRUE((m.normal_W - b.normal_W).norm() < 1e-9) << p_W.transpose();
    ASSERT_TRUE((m.point_W - b.point_W).norm() < 1e-12) << p_W.transpose();
    ASSERT_TRUE((m.dnormal_dp_W - b.dnormal_dp_W).norm() < 1e-9) << p_W.transpose();
  }
}

TEST(TriangleMesh, ReflexEdgeInsideHasNegativeCurvature) {
  const IndexedMesh star = star_prism(5);
  const TriangleMesh mesh(star);
  // Inner vertex 1 is reflex; the sides (0,1) and (1,2) meet there.
  const Vector3d n_e = (star_side_normal(star, 0, 1) + star_side_normal(star, 1, 2)).normalized();
  const Vector3d c = star.vertices[1] + Vector3d(0.0, 0.0, 0.4);
  const Vector3d p = c - 0.05 * n_e;  // behind the notch, inside
  const MeshProjection hit = mesh.project_detailed(p);
  EXPECT_TRUE(is_edge(hit.feature));
  EXPECT_NEAR(hit.surface.signed_distance, -0.05, 1e-14);
  EXPECT_TRUE(hit.surface.normal_W.isApprox(n_e, 1e-12));
  EXPECT_TRUE(hit.surface.point_W.isApprox(c, 1e-12));
  const Matrix3d expected = -(Matrix3d::Identity() - n_e * n_e.transpose() -
                              Vector3d::UnitZ() * Vector3d::UnitZ().transpose()) /
                            0.05;
  EXPECT_TRUE(hit.surface.dnormal_dp_W.isApprox(expected, 1e-10));
  // Outside in the notch the nearest point is on a side face, nearer than the edge.
  const MeshProjection notch = mesh.project_detailed(c + 0.05 * n_e);
  EXPECT_EQ(notch.feature, TriangleFeature::kFace);
  EXPECT_NEAR(notch.surface.signed_distance, 0.05 * n_e.dot(star_side_normal(star, 0, 1)), 1e-14);
}

TEST(TriangleMesh, DerivativesUnderPoseInEveryRegion) {
  const IndexedMesh star = star_prism(5);
  TriangleMesh mesh(star);
  const Eigen::Isometry3d X_WB = testing::skew_pose();
  mesh.set_pose(X_WB);
  const Vector3d n_e = (star_side_normal(star, 0, 1) + star_side_normal(star, 1, 2)).normalized();
  const Vector3d outer = star.vertices[2];  // a convex (outer) vertical edge at z = 0
  const Vector3d radial = outer.normalized();
  const std::vector<Vector3d> points_B = {
      Vector3d(0.1, 0.05, 1.3),                                 // face, outside (top cap)
      Vector3d(0.1, 0.05, 0.9),                                 // face, inside (top cap)
      outer + Vector3d(0.0, 0.0, 0.6) + 0.2 * radial,           // convex edge, outside
      outer + Vector3d(0.0, 0.0, -0.3) + 0.2 * radial,          // vertex, outside
      star.vertices[1] + Vector3d(0.0, 0.0, 0.4) - 0.05 * n_e,  // reflex edge, inside
      Vector3d(0.05, 0.02, 0.5) + 0.3 * radial,                 // deep inside, a side face
  };
  const std::vector<bool> expect_edge = {false, false, true, false, true, false};
  for (std::size_t i = 0; i < points_B.size(); ++i) {
    const MeshProjection hit = mesh.project_detailed(X_WB * points_B[i]);
    EXPECT_EQ(is_edge(hit.feature), expect_edge[i]) << i;
    testing::expect_consistent_derivatives(mesh, X_WB * points_B[i]);
  }
}

TEST(TriangleMesh, ZeroAreaTrianglesAreDroppedWithoutNaN) {
  IndexedMesh box = make_box_mesh(kHalf);
  box.vertices.push_back(0.5 * (box.vertices[0] + box.vertices[1]));  // mid-edge
  box.triangles.emplace_back(0, 1, 8);                                // collinear
  box.triangles.emplace_back(3, 3, 5);                                // repeated index
  const TriangleMesh mesh(box);
  EXPECT_EQ(mesh.triangle_count(), 12);
  EXPECT_EQ(mesh.dropped_triangle_count(), 2);
  for (const Vector3d& p :
       {Vector3d(0.0, -0.7, -0.9), Vector3d(0.0, -1.0, -1.0), Vector3d(0.0, -0.69, -0.89)}) {
    testing::expect_invariants(mesh.project(p), p);
  }
  EXPECT_NEAR(mesh.project(Vector3d(0.0, -1.0, -1.3)).signed_distance, 0.5, 1e-15);
}

TEST(TriangleMesh, RejectsEmptyAndDegenerateMeshes) {
  EXPECT_THROW((TriangleMesh(IndexedMesh{})), std::invalid_argument);
  try {
    const TriangleMesh mesh(IndexedMesh{{Vector3d::Zero()}, {}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no triangles"), std::string::npos);
  }
  const IndexedMesh flat{{Vector3d::Zero(), Vector3d::UnitX(), Vector3d(2.0, 0.0, 0.0)},
                         {Vector3i(0, 1, 2)}};
  EXPECT_THROW((TriangleMesh(flat)), std::invalid_argument);
  const IndexedMesh out_of_range{{Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY()},
                                 {Vector3i(0, 1, 3)}};
  EXPECT_THROW((TriangleMesh(out_of_range)), std::invalid_argument);
  const IndexedMesh nan{{Vector3d::Zero(), Vector3d::UnitX(), Vector3d(NAN, 0.0, 0.0)},
                        {Vector3i(0, 1, 2)}};
  EXPECT_THROW((TriangleMesh(nan)), std::invalid_argument);
}

TEST(TriangleMesh, SingleTriangleIsFiniteAndHasAUsableFeatureSize) {
  const TriangleMesh tri(IndexedMesh{
      {Vector3d::Zero(), Vector3d(2.0, 0.0, 0.0), Vector3d(0.0, 1.0, 0.0)}, {Vector3i(0, 1, 2)}});
  EXPECT_EQ(tri.feature_size(), 0.5);  // half the smallest non-zero extent
  const SurfaceProjection above = tri.project(Vector3d(0.2, 0.2, 0.3));
  EXPECT_NEAR(above.signed_distance, 0.3, 1e-15);
  const SurfaceProjection on = tri.project(Vector3d(0.2, 0.2, 0.0));
  testing::expect_invariants(on, Vector3d(0.2, 0.2, 0.0));
  const SurfaceProjection at_vertex = tri.project(Vector3d::Zero());
  testing::expect_invariants(at_vertex, Vector3d::Zero());
}

TEST(TriangleMesh, OnlyAClosedMeshHasALipschitzSignedDistance) {
  const TriangleMesh box(make_box_mesh(kHalf));
  const TriangleMesh star(star_prism(5));
  EXPECT_TRUE(box.distance_is_lipschitz());
  EXPECT_TRUE(star.distance_is_lipschitz());
  IndexedMesh open = make_box_mesh(kHalf);
  open.triangles.pop_back();  // a hole: the sign flips off the surface, across the hole's rim
  EXPECT_FALSE(TriangleMesh(open).distance_is_lipschitz());
  EXPECT_FALSE(TriangleMesh(IndexedMesh{{Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY()},
                                        {Vector3i(0, 1, 2)}})
                   .distance_is_lipschitz());
  // What the flag promises, on the star (reflex edges included): |d(p) - d(q)| <= |p - q|.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  std::uniform_real_distribution<double> step(-0.05, 0.05);
  for (int k = 0; k < 2000; ++k) {
    const Vector3d p(coordinate(rng), coordinate(rng), 0.5 + coordinate(rng));
    const Vector3d q = p + Vector3d(step(rng), step(rng), step(rng));
    EXPECT_LE(std::abs(star.project(p).signed_distance - star.project(q).signed_distance),
              (p - q).norm() * (1.0 + 1e-12) + 1e-15);
  }
}

TEST(TriangleMesh, BoundsKindAndFeatureSize) {
  TriangleMesh mesh(make_box_mesh(kHalf));
  EXPECT_EQ(mesh.kind(), "mesh");
  EXPECT_NEAR(mesh.feature_size(), 0.5, 1e-15);  // half the smallest bounding dimension 2 * 0.5
  mesh.set_pose(testing::skew_pose());
  Box box(kHalf);
  box.set_pose(testing::skew_pose());
  EXPECT_TRUE(mesh.bounds_W().lo.isApprox(box.bounds_W().lo, 1e-14));
  EXPECT_TRUE(mesh.bounds_W().hi.isApprox(box.bounds_W().hi, 1e-14));
}

// may_touch lets the broad phase skip cable elements that reach into a mesh's bounds but not
// near its surface. A 64-facet cylinder of radius 0.5 along z, length 4, posed off the origin
// (the prism's faces lie within 0.5 (1 - cos(pi/64)) = 0.6 mm of the cylinder).
TEST(TriangleMesh, MayTouchOnlyBoxesNearOrInsideTheSolid) {
  TriangleMesh mesh(make_cylinder_mesh({0, 0, -2}, {0, 0, 2}, 0.5, 64));
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(1, 2, 3);
  mesh.set_pose(X_WB);
  const auto box = [](const Eigen::Vector3d& centre_B, double half) {
    const Eigen::Vector3d c = centre_B + Eigen::Vector3d(1, 2, 3);
    return Aabb{c.array() - half, c.array() + half};
  };
  // Outside, in the bounds' corner (0.7 m from the axis, the box's nearest point 0.6 m), away
  // from every side facet's box: skipped.
  EXPECT_FALSE(mesh.may_touch(box({0.49, 0.49, 0.0}, 0.01)));
  // A box across the side surface, and one wholly inside (no facet crosses it): kept.
  EXPECT_TRUE(mesh.may_touch(box({0.5, 0.0, 0.0}, 0.01)));
  EXPECT_TRUE(mesh.may_touch(box({0.0, 0.0, 0.0}, 0.1)));
  // Beyond the bounds entirely.
  EXPECT_FALSE(mesh.may_touch(box({3.0, 0.0, 0.0}, 0.1)));
}

}  // namespace
}  // namespace wiresim
