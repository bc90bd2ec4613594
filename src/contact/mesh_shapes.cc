#include "contact/mesh_shapes.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "contact/body_frame.h"

namespace wiresim {

using Eigen::Vector3d;
using Eigen::Vector3i;

IndexedMesh make_cylinder_mesh(const Vector3d& p_BP0, const Vector3d& p_BP1, double radius,
                               int facets) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("make_cylinder_mesh: radius must be finite and > 0");
  }
  if (facets < 3) throw std::invalid_argument("make_cylinder_mesh: need at least 3 facets");
  const double length = (p_BP1 - p_BP0).norm();
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw std::invalid_argument("make_cylinder_mesh: axis end points must be finite and differ");
  }
  const Vector3d a = (p_BP1 - p_BP0) / length;
  const Vector3d e1 = internal::any_perpendicular(a);
  const Vector3d e2 = a.cross(e1);  // (e1, e2, a) right-handed, so angles grow counter-clockwise

  IndexedMesh mesh;
  const int n = facets;
  // Vertices: bottom ring 0..n-1, top ring n..2n-1, bottom centre 2n, top centre 2n+1.
  mesh.vertices.resize(2 * n + 2);
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / n;
    const Vector3d radial = radius * (std::cos(angle) * e1 + std::sin(angle) * e2);
    mesh.vertices[k] = p_BP0 + radial;
    mesh.vertices[n + k] = p_BP1 + radial;
  }
  mesh.vertices[2 * n] = p_BP0;
  mesh.vertices[2 * n + 1] = p_BP1;
  mesh.triangles.reserve(4 * n);
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    // Side quad: going round (+tangent) then up (+a) is counter-clockwise seen from outside.
    mesh.triangles.emplace_back(k, k1, n + k1);
    mesh.triangles.emplace_back(k, n + k1, n + k);
    mesh.triangles.emplace_back(2 * n, k1, k);              // bottom cap faces -a
    mesh.triangles.emplace_back(2 * n + 1, n + k, n + k1);  // top cap faces +a
  }
  return mesh;
}

IndexedMesh make_box_mesh(const Vector3d& half_extents) {
  if (!half_extents.allFinite() || !(half_extents.array() > 0.0).all()) {
    throw std::invalid_argument("make_box_mesh: half extents must be finite and > 0");
  }
  IndexedMesh mesh;
  // Vertex i has coordinate +e along axis j where bit j of i is set, -e otherwise.
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1) ? half_extents.x() : -half_extents.x(),
                               (i & 2) ? half_extents.y() : -half_extents.y(),
                               (i & 4) ? half_extents.z() : -half_extents.z());
  }
  mesh.triangles = {Vector3i(0, 4, 6), Vector3i(0, 6, 2),   // -x
                    Vector3i(1, 3, 7), Vector3i(1, 7, 5),   // +x
                    Vector3i(0, 1, 5), Vector3i(0, 5, 4),   // -y
                    Vector3i(2, 6, 7), Vector3i(2, 7, 3),   // +y
                    Vector3i(0, 2, 3), Vector3i(0, 3, 1),   // -z
                    Vector3i(4, 5, 7), Vector3i(4, 7, 6)};  // +z
  return mesh;
}

}  // namespace wiresim
