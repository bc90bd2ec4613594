// Recording the world of a run (sim/world_record.h) from its job: the one place after the solve
// that reads the job's meshes and evaluates its motion for the pictures.
#pragma once

#include <string>

#include "job/job.h"
#include "sim/run.h"
#include "sim/world_record.h"

namespace wiresim {

// The drawn world of job: the bodies the job lists itself (not those taken from its robot's
// collision shapes), then each URDF robot link's visual shapes (its collision shapes when it has
// no visual one that can be drawn: a visual mesh that is not STL, e.g. COLLADA, cannot), link by
// link, shapes in file order. Reads the STL files (each file and scale once). Fills
// result.world and every step's body_poses and link_poses from the job's motion at the step's
// time. Throws std::runtime_error naming the body or link and the file when a mesh cannot be read.
void record_world(const Job& job, RunResult& result);

// The contents of mesh's file: little-endian binary STL (float coordinates, which mesh already
// holds exactly), facets in triangle order.
[[nodiscard]] std::string world_mesh_stl(const WorldMesh& mesh);

}  // namespace wiresim
