// Reading a URDF file (the ROS robot description format) into a UrdfModel. A plain URDF only:
// xacro macros must be expanded first (Debian has no xacro processor; the files under
// configs/robots/ were expanded by hand, docs/robots.md section 4).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

#include "robot/urdf_error.h"
#include "robot/urdf_model.h"

namespace wiresim {

struct UrdfReadOptions {
  // A robot description is a few hundred kB; anything this large is not one.
  std::size_t max_bytes = std::size_t{16} << 20;
};

// Reads the URDF at `file`: its <link>s (visual and collision origins and geometry: mesh with
// filename and scale, box, cylinder, sphere; visual materials), <joint>s of type revolute,
// continuous, prismatic and fixed (origin xyz/rpy, axis, limit lower/upper/velocity, mimic) and
// robot-level <material>s. Other elements (inertial, transmission, gazebo, ...) are ignored.
// Mesh filenames are paths relative to the URDF's folder, absolute paths or file:// URLs;
// each must name an existing regular file.
// Throws UrdfError, positioned at the offending element or attribute, for: a file that is not a
// readable regular file of at most max_bytes; malformed XML; a root other than one <robot>; a
// missing or empty name, a name used twice, a joint type other than the four, a reference to a
// link or joint the file lacks, a number that does not parse or is not finite (also an
// unexpanded xacro expression), a zero axis, lower > upper, a negative velocity, a missing
// revolute/prismatic <limit>, a geometry other than one of the four shapes, a non-positive size,
// a mesh file that does not exist (or a package:// URL, which needs ROS to resolve); and for a
// structure that is not one tree: a link with two parent joints, a loop, more than one root,
// a mimic chain that loops.
[[nodiscard]] UrdfModel read_urdf(const std::filesystem::path& file,
                                  const UrdfReadOptions& options = {});

// The same for URDF text already in memory; `file` names it in messages and mesh filenames are
// resolved against its folder.
[[nodiscard]] UrdfModel parse_urdf(std::string_view text, const std::filesystem::path& file);

}  // namespace wiresim
