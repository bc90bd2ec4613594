#include "render/world_parts.h"

#include <memory>

namespace wiresim::render {

std::vector<WorldPart> world_parts(const WorldRecord& world) {
  std::vector<std::shared_ptr<const RenderMesh>> meshes;
  meshes.reserve(world.meshes.size());
  for (const WorldMesh& m : world.meshes) {
    auto mesh = std::make_shared<RenderMesh>();
    mesh->vertices_B = m.mesh->vertices;
    mesh->triangles.reserve(m.mesh->triangles.size());
    for (const Eigen::Vector3i& t : m.mesh->triangles)
      mesh->triangles.push_back({t[0], t[1], t[2]});
    meshes.push_back(std::move(mesh));
  }
  std::vector<WorldPart> parts;
  for (size_t i = 0; i < world.bodies.size(); ++i) {
    const WorldBody& b = world.bodies[i];
    if (b.shape == WorldShape::kPlane) continue;
    WorldPart part;
    part.body = static_cast<int>(i);
    RenderBody& r = part.render;
    r.radius_m = b.radius_m;
    r.length_m = b.length_m;
    r.half_extents_m = b.half_extents_m;
    r.colour = Colour{b.colour[0], b.colour[1], b.colour[2]};
    const Eigen::Vector3d radius = Eigen::Vector3d::Constant(b.radius_m);
    switch (b.shape) {
      case WorldShape::kSphere:
        r.kind = BodyKind::kSphere;
        part.bounds_B = Eigen::AlignedBox3d(-radius, radius);
        break;
      case WorldShape::kCylinder:
      case WorldShape::kCapsule: {
        r.kind = b.shape == WorldShape::kCylinder ? BodyKind::kCylinder : BodyKind::kCapsule;
        const double z = 0.5 * b.length_m + (b.shape == WorldShape::kCapsule ? b.radius_m : 0.0);
        part.bounds_B = Eigen::AlignedBox3d(Eigen::Vector3d(-b.radius_m, -b.radius_m, -z),
                                            Eigen::Vector3d(b.radius_m, b.radius_m, z));
        break;
      }
      case WorldShape::kBox:
        r.kind = BodyKind::kBox;
        part.bounds_B = Eigen::AlignedBox3d(-b.half_extents_m, b.half_extents_m);
        break;
      case WorldShape::kMesh:
        r.kind = BodyKind::kMesh;
        r.mesh = meshes[static_cast<size_t>(b.mesh)];
        for (const Eigen::Vector3d& v : r.mesh->vertices_B) part.bounds_B.extend(v);
        break;
      case WorldShape::kPlane:
        break;
    }
    parts.push_back(std::move(part));
  }
  return parts;
}

void place_world_parts(const WorldRecord& world, const std::vector<WorldPart>& parts,
                       const StepResult& step, std::vector<RenderBody>& bodies) {
  for (const WorldPart& part : parts) {
    bodies.push_back(part.render);
    bodies.back().X_WB = body_pose(world.bodies[static_cast<size_t>(part.body)], step);
  }
}

}  // namespace wiresim::render
