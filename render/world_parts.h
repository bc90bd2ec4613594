// What the pictures draw of a run's world (sim/world_record.h: the job's own bodies and a URDF
// robot's link shapes, as the results recorded them): the geometry made once per sequence, placed
// per frame by the poses the step recorded. Reads result data only.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "render/scene.h"
#include "sim/step_result.h"
#include "sim/world_record.h"

namespace wiresim::render {

// The colour of robot links whose URDF gives none (KUKA-ish orange), as sim/record_world.cc
// records it.
inline constexpr Colour kLinkColour{0.93f, 0.47f, 0.09f};

// One drawn body: its geometry and colour (pose unset) and its axis-aligned bounds in its frame
// B, for camera fitting (the 8 corners placed in the world bound the placed body far tighter
// than a sphere about B's origin). Planes are left out: the ground grid stands in for the floor.
struct WorldPart {
  int body = 0;  // index into WorldRecord::bodies
  RenderBody render;
  Eigen::AlignedBox3d bounds_B;
};

// The parts of world, in its body order, planes left out; meshes shared (made once each).
[[nodiscard]] std::vector<WorldPart> world_parts(const WorldRecord& world);

// The parts at the poses of step (recorded with world), appended to bodies.
void place_world_parts(const WorldRecord& world, const std::vector<WorldPart>& parts,
                       const StepResult& step, std::vector<RenderBody>& bodies);

}  // namespace wiresim::render
