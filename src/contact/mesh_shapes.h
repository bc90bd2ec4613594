// Closed triangle meshes of simple solids, built in memory: test fixtures and the "mesh vs
// analytic body" benchmarks, whose exact answers are known.
#pragma once

#include <Eigen/Core>

#include "contact/indexed_mesh.h"

namespace wiresim {

// The prism with `facets` sides inscribed in the cylinder p_BP0 -> p_BP1 of the given radius,
// closed by two fan-triangulated caps: 2 facets + 2 vertices and 4 facets triangles. Its surface
// is within radius (1 - cos(pi / facets)) of the cylinder's (the Hausdorff distance, reached at
// mid-facet), which bounds the difference of the signed distances. Side k spans the angles
// 2 pi [k, k + 1] / facets, measured from e1 = any_perpendicular(axis) towards axis x e1.
// Throws std::invalid_argument unless radius > 0, facets >= 3 and the end points differ.
[[nodiscard]] IndexedMesh make_cylinder_mesh(const Eigen::Vector3d& p_BP0,
                                             const Eigen::Vector3d& p_BP1, double radius,
                                             int facets);

// The box |p(i)| <= half_extents(i) as 8 vertices and 12 triangles.
// Throws std::invalid_argument unless every half extent is > 0.
[[nodiscard]] IndexedMesh make_box_mesh(const Eigen::Vector3d& half_extents);

}  // namespace wiresim
