#include "render/robot_parts.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "contact/stl_reader.h"

namespace wiresim::render {
namespace {

bool is_stl(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".stl";
}

bool drawable(const UrdfShape& shape) {
  return shape.geometry.type != UrdfGeometryType::kMesh || is_stl(shape.geometry.mesh_path);
}

// STL meshes by file and scale: a URDF that uses one file for its visual and collision shapes,
// or for several links, reads it once and the renderer tessellates it once.
using MeshCache = std::map<std::pair<std::string, std::tuple<double, double, double>>,
                           std::shared_ptr<const RenderMesh>>;

std::shared_ptr<const RenderMesh> mesh_of(const UrdfGeometry& g, MeshCache& cache) {
  const auto key = std::make_pair(
      g.mesh_path.string(), std::make_tuple(g.mesh_scale.x(), g.mesh_scale.y(), g.mesh_scale.z()));
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  const IndexedMesh m = read_stl(g.mesh_path);
  auto mesh = std::make_shared<RenderMesh>();
  mesh->vertices_B.reserve(m.vertices.size());
  for (const Eigen::Vector3d& v : m.vertices)
    mesh->vertices_B.push_back(v.cwiseProduct(g.mesh_scale));
  for (const Eigen::Vector3i& t : m.triangles) mesh->triangles.push_back({t[0], t[1], t[2]});
  cache.emplace(key, mesh);
  return mesh;
}

RobotPart part_of(int link, const UrdfShape& shape, MeshCache& cache) {
  RobotPart part;
  part.link = link;
  part.X_LG = shape.X_LG;
  RenderBody& b = part.body;
  const UrdfGeometry& g = shape.geometry;
  switch (g.type) {
    case UrdfGeometryType::kSphere:
      b.kind = BodyKind::kSphere;
      b.radius_m = g.radius_m;
      part.bounds_G = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-g.radius_m),
                                          Eigen::Vector3d::Constant(g.radius_m));
      break;
    case UrdfGeometryType::kCylinder:
      // Both: axis z of G, centred on its origin.
      b.kind = BodyKind::kCylinder;
      b.radius_m = g.radius_m;
      b.length_m = g.length_m;
      part.bounds_G =
          Eigen::AlignedBox3d(Eigen::Vector3d(-g.radius_m, -g.radius_m, -0.5 * g.length_m),
                              Eigen::Vector3d(g.radius_m, g.radius_m, 0.5 * g.length_m));
      break;
    case UrdfGeometryType::kBox:
      b.kind = BodyKind::kBox;
      b.half_extents_m = 0.5 * g.box_size_m;
      part.bounds_G = Eigen::AlignedBox3d(-b.half_extents_m, b.half_extents_m);
      break;
    case UrdfGeometryType::kMesh:
      b.kind = BodyKind::kMesh;
      b.mesh = mesh_of(g, cache);
      for (const Eigen::Vector3d& v : b.mesh->vertices_B) part.bounds_G.extend(v);
      break;
  }
  b.colour = kLinkColour;
  if (shape.rgba) {
    b.colour = Colour{static_cast<float>((*shape.rgba)[0]), static_cast<float>((*shape.rgba)[1]),
                      static_cast<float>((*shape.rgba)[2])};
  }
  return part;
}

}  // namespace

std::vector<RobotPart> robot_parts(const Job& job) {
  std::vector<RobotPart> parts;
  if (!job.robot || !job.robot->urdf || !job.robot->urdf->chain) return parts;
  const UrdfChain& chain = *job.robot->urdf->chain;
  MeshCache cache;
  for (int link = 0; link < chain.num_links(); ++link) {
    const UrdfLink& l = chain.link(link);
    const bool visuals = std::any_of(l.visuals.begin(), l.visuals.end(), drawable);
    for (const UrdfShape& shape : visuals ? l.visuals : l.collisions) {
      if (!drawable(shape)) continue;
      try {
        parts.push_back(part_of(link, shape, cache));
      } catch (const std::exception& e) {
        throw std::runtime_error("link '" + chain.link_name(link) + "': mesh '" +
                                 shape.geometry.mesh_filename + "': " + e.what());
      }
    }
  }
  return parts;
}

void place_robot_parts(const std::vector<RobotPart>& parts, const Motion& motion,
                       std::vector<RenderBody>& bodies) {
  for (const RobotPart& part : parts) {
    bodies.push_back(part.body);
    bodies.back().X_WB = motion.X_WL(part.link) * part.X_LG;
  }
}

}  // namespace wiresim::render
