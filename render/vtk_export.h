// ParaView files of a run (render.vtk, `wiresim export DIR --vtk`): per exported step a VTK XML
// PolyData file of the cables and one of the bodies that move, one file of the bodies fixed to
// the world, and a .pvd collection that plays them as a time series. Written from the results
// alone (results.json as read, with its world), like the frames.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/results_json.h"

namespace wiresim::render {

// The motion steps exported, as indices into results.run.steps: every render.every-th motion
// step and the last one, the steps the frames show.
[[nodiscard]] std::vector<int> vtk_steps(const ResultsFile& results);

// The cables of one step as a VTK XML PolyData document (ASCII): one polyline per cable through
// its Hermite curve (the elements' own interpolation of the stored node positions and tangents)
// at the arc lengths of the section samples (4 per element and the last node), with their values
// as point data: s (m), stress_max (von Mises, Pa), stress_bending (Pa), axial_strain, curvature
// (1/m), twist_rate (rad/m, when a cable has the rod with torsion; 0 along a torsion-free one),
// contact_line_force
// (N/m: each contact Gauss point's line force at the nearest sample, the largest there), and where
// a cable's limit is set, the utilisations bend_utilisation (min_bend_radius / bend radius),
// stress_utilisation, twist_utilisation and utilisation (the largest of those), 0 for a cable
// without that limit. Cell data: cable (index into results.cables). The step must fit the cable
// records (read_results() checks this); throws std::invalid_argument otherwise.
[[nodiscard]] std::string cables_vtp(const ResultsFile& results, const StepResult& step);

// The bodies of results.run.world as triangles in the world frame, a VTK XML PolyData document
// (its arrays in VTK's base64 binary format, float points: meshes are large and stored as
// floats anyway): those that move, at step's poses (moving = true), or those fixed to the world
// (moving = false; step is then unused). Primitives are tessellated, meshes as stored; planes are
// left out. Cell data: body (index into world.bodies).
[[nodiscard]] std::string bodies_vtp(const ResultsFile& results, const StepResult& step,
                                     bool moving);

// The .pvd collection: per exported step its time and files (parts: 0 cables, 1 moving bodies, 2
// the fixed bodies, the same file at every time).
[[nodiscard]] std::string vtk_collection(const ResultsFile& results, const std::vector<int>& steps);

struct VtkSummary {
  int steps = 0;
  std::vector<std::string> files;  // relative to the output directory
};

// Writes <dir>/vtk/: cables_<step:05d>.vtp and bodies_<step:05d>.vtp per exported step (the
// latter only when a body moves), world.vtp (when a body is fixed) and wiresim.pvd. Throws
// OutputError (sim/output_error.h) naming the file that cannot be written.
VtkSummary write_vtk(const ResultsFile& results, const std::filesystem::path& dir);

}  // namespace wiresim::render
