// A solid bounded by a closed triangle mesh (an STL of a gripper, a fixture, a link's CAD hull).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "contact/bvh.h"
#include "contact/contact_body.h"
#include "contact/indexed_mesh.h"
#include "contact/triangle_closest_point.h"

namespace wiresim {

// project() plus which triangle and feature of it the closest point lies on.
struct MeshProjection {
  SurfaceProjection surface;
  int triangle = -1;  // index into the mesh's kept triangles
  TriangleFeature feature = TriangleFeature::kFace;
};

class TriangleMesh final : public ContactBody {
 public:
  // The solid enclosed by mesh_B (vertices in B, triangles counter-clockwise seen from outside).
  // The mesh should be closed and edge-manifold for inside/outside to be right everywhere; an open
  // mesh is treated as solid behind its faces. Zero-area triangles are dropped. Throws
  // std::invalid_argument if no triangle of positive area remains, an index is out of range or a
  // vertex is not finite.
  explicit TriangleMesh(const IndexedMesh& mesh_B);

  // Nearest triangle by BVH search; the sign comes from the angle-weighted pseudo-normal of the
  // nearest feature (Baerentzen & Aanaes 2005), so a deep penetration still pushes out. The
  // normal is the gradient of the true signed distance: the face normal on a face,
  // +-(p - x)/|p - x| on an edge or vertex, whose curvature is +-(I - n n^T - e e^T)/|p - x|
  // (edge direction e) or +-(I - n n^T)/|p - x| (vertex), + outside (convex) and - inside
  // (a concave feature). On the surface itself the pseudo-normal is used and the curvature is 0.
  [[nodiscard]] SurfaceProjection project(const Eigen::Vector3d& p_W) const override;
  // hint: a triangle index to start the search from (ContactBody::project_near), or -1.
  [[nodiscard]] MeshProjection project_detailed(const Eigen::Vector3d& p_W, int hint = -1) const;
  [[nodiscard]] SurfaceProjection project_near(const Eigen::Vector3d& p_W,
                                               int& hint) const override;
  // The world box around the B-frame bounds (conservative under rotation).
  [[nodiscard]] Aabb bounds_W() const override;
  // False when box_W (moved into B, conservatively) overlaps no BVH leaf, so that no triangle
  // crosses it, and its centre is outside: then all of it is outside. Saves the Gauss-point
  // queries of cable elements near the mesh's bounds but far from its surface.
  [[nodiscard]] bool may_touch(const Aabb& box_W) const override;
  // Half the smallest extent of the B-frame bounds (like a box's half side); for a flat (open)
  // mesh half the smallest non-zero one, as zero would stall increment limiting.
  [[nodiscard]] double feature_size() const override { return feature_size_; }
  // True when the mesh is closed (every edge shared by exactly two of its triangles): then the
  // pseudo-normal sign makes signed_distance the true signed distance of the solid. A closed mesh
  // whose shells overlap is not one solid and has no consistent sign inside the overlap; the
  // collision meshes of robot descriptions are single watertight shells or disjoint ones.
  [[nodiscard]] bool distance_is_lipschitz() const override { return closed_; }
  [[nodiscard]] std::string kind() const override { return "mesh"; }

  [[nodiscard]] int vertex_count() const { return static_cast<int>(vertices_.size()); }
  [[nodiscard]] int triangle_count() const { return static_cast<int>(triangles_.size()); }
  [[nodiscard]] int dropped_triangle_count() const { return dropped_triangles_; }
  [[nodiscard]] const Aabb& bounds_B() const { return bvh_.bounds(); }
  [[nodiscard]] const Bvh& bvh() const { return bvh_; }

 private:
  struct Triangle {
    std::array<int, 3> v;
    Eigen::Vector3d normal;                      // unit face normal
    std::array<Eigen::Vector3d, 3> edge_normal;  // unit pseudo-normal of edge k = (v[k], v[k+1])
  };

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3d> vertex_normals_;  // unit angle-weighted pseudo-normals
  std::vector<Triangle> triangles_;
  Bvh bvh_;
  int dropped_triangles_ = 0;
  double feature_size_ = 0.0;
  bool closed_ = false;
  double on_surface_tolerance_ = 0.0;  // below this |p - x| the direction p - x is noise
};

}  // namespace wiresim
