// What the standard views frame: the cable and the bodies it touches, not the whole world. A
// robot fills a third of a picture of its own bounds and the floor the rest; the problem is
// where the cable is.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "render/world_parts.h"
#include "sim/results_json.h"

namespace wiresim::render {

// True when contact_body (ContactResult::body: a job body's name, or "<link>/collision_<k>" for
// a robot link's collision shape) is body b of world or the link b moves with.
[[nodiscard]] bool touches(const WorldRecord& world, const WorldBody& b,
                           const std::string& contact_body);

// Per part of parts (world_parts(world)): whether any cable of step touches it.
[[nodiscard]] std::vector<bool> touched_parts(const WorldRecord& world,
                                              const std::vector<WorldPart>& parts,
                                              const StepResult& step);

// The box the standard views fit, one for the whole sequence so the camera holds still: the
// cable nodes and contact points of every motion step, and every part a cable touches at some
// motion step at each motion step's pose, as far as it lies within a margin (15 % of the
// cable's box diagonal, at least 0.1 m) of the cable's box. Empty without motion steps.
[[nodiscard]] Eigen::AlignedBox3d framing_box(const ResultsFile& results,
                                              const std::vector<WorldPart>& parts);

// The point of cable record `cable` of a step at arc length s_m on its Hermite curve (node_s:
// the cable's mesh; s clamped to the cable).
[[nodiscard]] Eigen::Vector3d cable_point(const std::vector<double>& node_s,
                                          const CableStepResult& cable, double s_m);

}  // namespace wiresim::render
