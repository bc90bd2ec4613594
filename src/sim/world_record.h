// What the run's pictures and exports draw besides the cables, recorded with the results
// (results.json "world", wiresim.results/2): every drawn body's geometry once, meshes as files
// in the output directory, and per step the poses of the bodies that move. With it the results
// stand on their own: `wiresim render` and the exports read neither the job nor its STL files.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "contact/indexed_mesh.h"
#include "job/job.h"
#include "sim/step_result.h"

namespace wiresim {

enum class WorldShape { kPlane, kSphere, kCylinder, kCapsule, kBox, kMesh };

// "plane", "sphere", "cylinder", "capsule", "box", "mesh".
[[nodiscard]] const char* world_shape_name(WorldShape shape);

// A mesh as stored: file relative to the output directory (binary STL), and its contents in the
// body frame B, scale applied, coordinates rounded to float and welded as the STL reader welds
// them, so the copy read back from the file is equal to this one, index for index.
struct WorldMesh {
  std::string file;  // "meshes/<k>.stl"
  std::shared_ptr<const IndexedMesh> mesh;
};

// One drawn body. Geometry in its frame B (as render/scene.h's RenderBody):
//  sphere: centre at the origin; cylinder, capsule: axis z_B, centred, full length length_m (a
//  capsule's hemisphere centres at +-length_m / 2); box: centred, half_extents_m; plane: z_B = 0,
//  normal +z_B; mesh: meshes[mesh].
struct WorldBody {
  std::string name;  // the job's body name, or "<link>/visual_<k>" for a robot link's shape
  WorldShape shape = WorldShape::kSphere;
  double radius_m = 0.0;
  double length_m = 0.0;
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
  int mesh = -1;  // index into WorldRecord::meshes; -1 unless a mesh
  std::array<float, 3> colour{0.72f, 0.74f, 0.78f};  // display RGB in [0, 1]
  int link = kWorldLink;                             // the robot link it moves with
  // -1: fixed to the world at X_WB; else its index into StepResult::body_poses.
  int moving = -1;
  RecordedPose X_WB;
};

struct WorldRecord {
  std::vector<WorldMesh> meshes;
  std::vector<WorldBody> bodies;
  int moving_bodies = 0;                // entries of StepResult::body_poses
  std::vector<std::string> link_names;  // robot links (StepResult::link_poses); empty: no robot
};

// Pose of body b at a step: its own pose when fixed, else the step's.
[[nodiscard]] Eigen::Isometry3d body_pose(const WorldBody& b, const StepResult& step);

}  // namespace wiresim
