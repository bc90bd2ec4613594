#include "contact/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include <Eigen/Geometry>

#include "contact/body_frame.h"

namespace wiresim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

std::uint64_t edge_key(int i, int j) {
  const auto lo = static_cast<std::uint32_t>(std::min(i, j));
  const auto hi = static_cast<std::uint32_t>(std::max(i, j));
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

// Interior angle of a triangle at corner `at`, between the edges towards `b` and `c`.
double corner_angle(const Vector3d& at, const Vector3d& b, const Vector3d& c) {
  const Vector3d u = b - at;
  const Vector3d w = c - at;
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

// Unit vector along sum, or fallback where the sum cancels (a knife edge folded flat).
Vector3d normalized_or(const Vector3d& sum, const Vector3d& fallback) {
  const double length = sum.norm();
  return length > 1e-12 ? Vector3d(sum / length) : fallback;
}

bool parallel(const Vector3d& unit_a, const Vector3d& unit_b) {
  return unit_a.cross(unit_b).squaredNorm() < 1e-18;
}

}  // namespace

TriangleMesh::TriangleMesh(const IndexedMesh& mesh_B) : vertices_(mesh_B.vertices) {
  if (mesh_B.triangles.empty()) throw std::invalid_argument("TriangleMesh: mesh has no triangles");
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    if (!vertices_[i].allFinite()) {
      throw std::invalid_argument("TriangleMesh: vertex " + std::to_string(i) + " is not finite");
    }
  }
  const int n_vertices = static_cast<int>(vertices_.size());
  std::vector<Aabb> boxes;
  boxes.reserve(mesh_B.triangles.size());
  for (std::size_t t = 0; t < mesh_B.triangles.size(); ++t) {
    const Eigen::Vector3i& idx = mesh_B.triangles[t];
    if ((idx.array() < 0).any() || (idx.array() >= n_vertices).any()) {
      throw std::invalid_argument("TriangleMesh: triangle " + std::to_string(t) +
                                  " has a vertex index out of range");
    }
    const Vector3d& a = vertices_[idx[0]];
    const Vector3d& b = vertices_[idx[1]];
    const Vector3d& c = vertices_[idx[2]];
    const Vector3d area_normal = (b - a).cross(c - a);
    const double longest2 =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    // Relative test: a sliver's normal is rounding noise and would corrupt the pseudo-normals.
    if (!(area_normal.norm() > 1e-12 * longest2)) {
      ++dropped_triangles_;
      continue;
    }
    Triangle tri;
    tri.v = {idx[0], idx[1], idx[2]};
    tri.normal = area_normal.normalized();
    tri.edge_normal.fill(tri.normal);  // replaced by the pseudo-normals below
    triangles_.push_back(tri);
    Aabb box;
    box.extend(a);
    box.extend(b);
    box.extend(c);
    boxes.push_back(box);
  }
  if (triangles_.empty()) {
    throw std::invalid_argument("TriangleMesh: all " + std::to_string(mesh_B.triangles.size()) +
                                " triangles have zero area");
  }

  // Pseudo-normals: edges weight their faces equally (each by the angle pi), vertices by the
  // incident angle, which makes the sign test exact for closed manifold meshes.
  std::unordered_map<std::uint64_t, std::pair<Vector3d, int>> edge_sums;  // normals, faces
  edge_sums.reserve(3 * triangles_.size());
  std::vector<Vector3d> vertex_sums(vertices_.size(), Vector3d::Zero());
  for (const Triangle& tri : triangles_) {
    for (int k = 0; k < 3; ++k) {
      const int i = tri.v[k];
      const int j = tri.v[(k + 1) % 3];
      const int l = tri.v[(k + 2) % 3];
      auto [it, inserted] = edge_sums.try_emplace(edge_key(i, j), Vector3d::Zero(), 0);
      it->second.first += tri.normal;
      ++it->second.second;
      vertex_sums[i] += corner_angle(vertices_[i], vertices_[j], vertices_[l]) * tri.normal;
    }
  }
  vertex_normals_.resize(vertices_.size());
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    vertex_normals_[i] = normalized_or(vertex_sums[i], Vector3d::Zero());
  }
  for (Triangle& tri : triangles_) {
    for (int k = 0; k < 3; ++k) {
      tri.edge_normal[k] =
          normalized_or(edge_sums.at(edge_key(tri.v[k], tri.v[(k + 1) % 3])).first, tri.normal);
    }
  }
  closed_ = std::all_of(edge_sums.begin(), edge_sums.end(),
                        [](const auto& edge) { return edge.second.second == 2; });

  bvh_ = Bvh(boxes);
  const Vector3d extent = bvh_.bounds().extent();
  on_surface_tolerance_ = 1e-12 * extent.norm();
  // Half the thinnest extent, like a box: an increment below it cannot carry a point through.
  feature_size_ = 0.5 * extent.minCoeff();
  if (!(feature_size_ > 0.0)) {
    feature_size_ =
        0.5 * (extent.array() > 0.0).select(extent.array(), extent.maxCoeff()).minCoeff();
  }
}

MeshProjection TriangleMesh::project_detailed(const Vector3d& p_W, int hint) const {
  const Vector3d p = internal::to_body(pose(), p_W);
  const auto closest = [&](int t) {
    const Triangle& tri = triangles_[t];
    return closest_point_on_triangle(p, vertices_[tri.v[0]], vertices_[tri.v[1]],
                                     vertices_[tri.v[2]]);
  };
  const auto squared_distance = [&](int t) { return (p - closest(t).point).squaredNorm(); };
  BvhHit start;
  if (hint >= 0 && hint < static_cast<int>(triangles_.size())) {
    start = {hint, squared_distance(hint)};
  }
  const BvhHit hit = bvh_.nearest(p, squared_distance, start);
  // Only a non-finite p finds nothing; answering with triangle 0 keeps the output defined.
  const int nearest = std::max(hit.primitive, 0);
  const Triangle& tri = triangles_[nearest];
  const TriangleClosestPoint cp = closest(nearest);

  MeshProjection out;
  out.triangle = nearest;
  out.feature = cp.feature;
  const int k = feature_index(cp.feature);
  Vector3d pseudo_normal = tri.normal;
  if (is_edge(cp.feature)) pseudo_normal = tri.edge_normal[k];
  if (is_vertex(cp.feature) && vertex_normals_[tri.v[k]].squaredNorm() > 0.0) {
    pseudo_normal = vertex_normals_[tri.v[k]];
  }

  SurfaceProjection& s = out.surface;
  s.point_W = cp.point;
  const Vector3d d = p - cp.point;
  const double r = d.norm();
  const double sign = d.dot(pseudo_normal) >= 0.0 ? 1.0 : -1.0;
  if (!(r > on_surface_tolerance_)) {
    s.normal_W = pseudo_normal;
    s.signed_distance = d.dot(pseudo_normal);
  } else if (cp.feature == TriangleFeature::kFace) {
    s.normal_W = tri.normal;  // outward on both sides: p - x is parallel to it
    s.signed_distance = d.dot(tri.normal);
  } else {
    s.normal_W = sign * d / r;
    s.signed_distance = sign * r;
    // The other face at an edge is the mirror image of this one about the edge pseudo-normal.
    const Vector3d& m = tri.edge_normal[k];
    const Vector3d other_face = 2.0 * tri.normal.dot(m) * m - tri.normal;
    const bool on_face_boundary = parallel(s.normal_W, tri.normal) ||
                                  (is_edge(cp.feature) && parallel(s.normal_W, other_face));
    // On the boundary of a face's region the closest point slides with p in the plane, no
    // curvature (this is what makes a flat diagonal of a quad behave like the face it is).
    if (!on_face_boundary) {
      Matrix3d H = Matrix3d::Identity() - s.normal_W * s.normal_W.transpose();
      if (is_edge(cp.feature)) {
        const Vector3d e = (vertices_[tri.v[(k + 1) % 3]] - vertices_[tri.v[k]]).normalized();
        H -= e * e.transpose();
      }
      s.dnormal_dp_W = (sign / r) * H;
    }
  }
  out.surface = internal::to_world(pose(), s);
  return out;
}

SurfaceProjection TriangleMesh::project(const Vector3d& p_W) const {
  return project_detailed(p_W).surface;
}

SurfaceProjection TriangleMesh::project_near(const Vector3d& p_W, int& hint) const {
  const MeshProjection hit = project_detailed(p_W, hint);
  hint = hit.triangle;
  return hit.surface;
}

bool TriangleMesh::may_touch(const Aabb& box_W) const {
  if (box_W.empty()) return false;
  const Aabb box_B = internal::box_to_world(pose().inverse(), box_W);
  if (bvh_.overlaps_leaf(box_B)) return true;
  // No surface in the box: it lies wholly inside or wholly outside; its centre tells which.
  return project(box_W.center()).signed_distance <= 0.0;
}

Aabb TriangleMesh::bounds_W() const {
  return internal::box_to_world(pose(), bvh_.bounds());
}

}  // namespace wiresim
