#include "sim/record_world.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "contact/stl_reader.h"
#include "sim/motion.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;

constexpr std::array<float, 3> kObstacleColour{0.72f, 0.74f, 0.78f};  // grey
constexpr std::array<float, 3> kLinkColour{0.93f, 0.47f, 0.09f};      // KUKA-ish orange

bool is_stl(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".stl";
}

bool drawable(const UrdfShape& shape) {
  return shape.geometry.type != UrdfGeometryType::kMesh || is_stl(shape.geometry.mesh_path);
}

// The mesh as its binary STL copy holds it: float coordinates, welded as read_stl welds, and
// welded once more so that the vertex order is that of first appearance in the triangles (what
// reading the copy gives).
IndexedMesh as_stored(const IndexedMesh& m, const Eigen::Vector3d& scale) {
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(3 * m.triangles.size());
  for (const Eigen::Vector3i& t : m.triangles) {
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3f v = m.vertices[t[c]].cwiseProduct(scale).cast<float>();
      corners.push_back(v.cast<double>());
    }
  }
  const IndexedMesh welded = weld_vertices(corners);
  corners.clear();
  for (const Eigen::Vector3i& t : welded.triangles) {
    for (int c = 0; c < 3; ++c) corners.push_back(welded.vertices[t[c]]);
  }
  return weld_vertices(corners);
}

// Meshes by file and scale: a URDF that uses one file for several shapes stores it once.
class MeshTable {
 public:
  explicit MeshTable(WorldRecord& world) : world_(world) {}

  int add(const fs::path& path, const Eigen::Vector3d& scale) {
    const auto key =
        std::make_pair(path.string(), std::make_tuple(scale.x(), scale.y(), scale.z()));
    if (const auto it = index_.find(key); it != index_.end()) return it->second;
    const int k = static_cast<int>(world_.meshes.size());
    WorldMesh mesh;
    mesh.file = fmt::format("meshes/{}.stl", k);
    mesh.mesh = std::make_shared<const IndexedMesh>(as_stored(read_stl(path), scale));
    world_.meshes.push_back(std::move(mesh));
    index_.emplace(key, k);
    return k;
  }

 private:
  WorldRecord& world_;
  std::map<std::pair<std::string, std::tuple<double, double, double>>, int> index_;
};

WorldBody job_body(const BodySpec& spec, MeshTable& meshes) {
  WorldBody b;
  b.name = spec.name;
  b.link = spec.link;
  b.radius_m = spec.radius_m;
  b.length_m = spec.length_m;
  b.half_extents_m = spec.half_extents_m;
  switch (spec.shape) {
    case BodyShape::kPlane:
      b.shape = WorldShape::kPlane;
      break;
    case BodyShape::kSphere:
      b.shape = WorldShape::kSphere;
      break;
    case BodyShape::kCylinder:
      b.shape = WorldShape::kCylinder;
      break;
    case BodyShape::kCapsule:
      b.shape = WorldShape::kCapsule;
      break;
    case BodyShape::kBox:
      b.shape = WorldShape::kBox;
      break;
    case BodyShape::kMesh:
      b.shape = WorldShape::kMesh;
      try {
        b.mesh = meshes.add(spec.mesh_path, spec.mesh_scale * spec.mesh_axis_scale);
      } catch (const std::exception& e) {
        throw std::runtime_error("body '" + spec.name + "': " + e.what());
      }
      break;
  }
  b.colour = spec.link == kWorldLink ? kObstacleColour : kLinkColour;
  return b;
}

// A link shape's geometry; its pose in the link frame is returned in X_LG.
WorldBody link_shape(const std::string& name, int link, const UrdfShape& shape, MeshTable& meshes) {
  WorldBody b;
  b.name = name;
  b.link = link;
  const UrdfGeometry& g = shape.geometry;
  switch (g.type) {
    case UrdfGeometryType::kSphere:
      b.shape = WorldShape::kSphere;
      b.radius_m = g.radius_m;
      break;
    case UrdfGeometryType::kCylinder:  // both: axis z of G, centred on its origin
      b.shape = WorldShape::kCylinder;
      b.radius_m = g.radius_m;
      b.length_m = g.length_m;
      break;
    case UrdfGeometryType::kBox:
      b.shape = WorldShape::kBox;
      b.half_extents_m = 0.5 * g.box_size_m;
      break;
    case UrdfGeometryType::kMesh:
      b.shape = WorldShape::kMesh;
      b.mesh = meshes.add(g.mesh_path, g.mesh_scale);
      break;
  }
  b.colour = kLinkColour;
  if (shape.rgba) {
    b.colour = {static_cast<float>((*shape.rgba)[0]), static_cast<float>((*shape.rgba)[1]),
                static_cast<float>((*shape.rgba)[2])};
  }
  return b;
}

}  // namespace

void record_world(const Job& job, RunResult& result) {
  WorldRecord world;
  MeshTable meshes(world);
  // X_LB of every body, to place it per step.
  std::vector<Eigen::Isometry3d> X_LB;
  for (const BodySpec& spec : job.bodies) {
    if (spec.from_robot) continue;  // drawn as the robot's own shapes below
    world.bodies.push_back(job_body(spec, meshes));
    X_LB.push_back(spec.X_LB);
  }
  if (job.robot && job.robot->urdf && job.robot->urdf->chain) {
    const UrdfChain& chain = *job.robot->urdf->chain;
    for (int link = 0; link < chain.num_links(); ++link) {
      const UrdfLink& l = chain.link(link);
      const bool visuals = std::any_of(l.visuals.begin(), l.visuals.end(), drawable);
      int k = 0;
      for (const UrdfShape& shape : visuals ? l.visuals : l.collisions) {
        if (!drawable(shape)) continue;
        const std::string name =
            fmt::format("{}/{}_{}", chain.link_name(link), visuals ? "visual" : "collision", k++);
        try {
          world.bodies.push_back(link_shape(name, link, shape, meshes));
        } catch (const std::exception& e) {
          throw std::runtime_error("link '" + chain.link_name(link) + "': mesh '" +
                                   shape.geometry.mesh_filename + "': " + e.what());
        }
        X_LB.push_back(shape.X_LG);
      }
    }
  }
  Motion motion(job);
  for (WorldBody& b : world.bodies) {
    if (b.link == kWorldLink) {
      b.X_WB = RecordedPose::of(X_LB[static_cast<size_t>(&b - world.bodies.data())]);
    } else {
      b.moving = world.moving_bodies++;
    }
  }
  if (job.robot) {
    for (int link = 0; link < motion.num_links(); ++link) {
      world.link_names.push_back(motion.kinematics()->link_name(link));
    }
  }
  for (StepResult& step : result.steps) {
    motion.evaluate(step.time_s);
    step.body_poses.clear();
    step.link_poses.clear();
    for (size_t i = 0; i < world.bodies.size(); ++i) {
      const WorldBody& b = world.bodies[i];
      if (b.moving >= 0) step.body_poses.push_back(RecordedPose::of(motion.X_WL(b.link) * X_LB[i]));
    }
    for (int link = 0; link < static_cast<int>(world.link_names.size()); ++link) {
      step.link_poses.push_back(RecordedPose::of(motion.X_WL(link)));
    }
  }
  result.world = std::move(world);
}

std::string world_mesh_stl(const WorldMesh& mesh) {
  const IndexedMesh& m = *mesh.mesh;
  std::string out(84 + 50 * m.triangles.size(), '\0');
  const std::string_view banner = "binary STL written by wiresim";
  std::memcpy(out.data(), banner.data(), banner.size());
  size_t at = 80;
  const auto put_u32 = [&](std::uint32_t x) {
    for (int i = 0; i < 4; ++i) out[at++] = static_cast<char>((x >> (8 * i)) & 0xffu);
  };
  const auto put = [&](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) put_u32(std::bit_cast<std::uint32_t>(static_cast<float>(v[i])));
  };
  put_u32(static_cast<std::uint32_t>(m.triangles.size()));
  for (const Eigen::Vector3i& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    const Eigen::Vector3d& b = m.vertices[t[1]];
    const Eigen::Vector3d& c = m.vertices[t[2]];
    put((b - a).cross(c - a).normalized());  // readers ignore it; the corner order orients
    put(a);
    put(b);
    put(c);
    at += 2;  // attribute byte count, 0
  }
  return out;
}

}  // namespace wiresim
