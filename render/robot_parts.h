// What the pictures draw of a URDF robot: each link's visual shapes, or its collision shapes when
// it has no visual one that can be drawn (a visual mesh that is not STL, e.g. COLLADA, cannot).
// Read once per sequence; placed per frame by the link poses of the motion.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "job/job.h"
#include "render/scene.h"
#include "sim/motion.h"

namespace wiresim::render {

// The colour of robot links whose URDF gives none (KUKA-ish orange).
inline constexpr Colour kLinkColour{0.93f, 0.47f, 0.09f};

// One shape of one link: body holds the geometry (and colour: the visual's rgba, else
// kLinkColour) in the shape's frame G, which X_LG places in the link frame.
struct RobotPart {
  int link = 0;  // link frame, as Motion::X_WL numbers it
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();
  RenderBody body;
  // The shape's axis-aligned bounds in G, for camera fitting (its 8 corners placed in the world
  // bound the placed shape far tighter than a sphere about G's origin).
  Eigen::AlignedBox3d bounds_G;
};

// The parts of job's robot, link by link in link-frame order, shapes in file order; empty for a
// job without a URDF robot (a DH robot is drawn through its bodies). STL meshes are read here
// (the same file for several shapes once). Throws std::runtime_error naming the link and file
// when a mesh cannot be read.
[[nodiscard]] std::vector<RobotPart> robot_parts(const Job& job);

// The parts at the link poses of motion (evaluated at the frame's time), appended to bodies.
void place_robot_parts(const std::vector<RobotPart>& parts, const Motion& motion,
                       std::vector<RenderBody>& bodies);

}  // namespace wiresim::render
