// The file's units (`units: {angle, length}`) and the conversions to SI done once on reading.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "job/yaml_reader.h"

namespace wiresim::job_detail {

struct Units {
  double length = 1.0;                  // metres per file length unit
  double angle = 0.017453292519943295;  // radians per file angle unit
  std::string length_name = "m";
  std::string angle_name = "deg";
  [[nodiscard]] bool degrees() const { return angle_name == "deg"; }
  // "1520 mm": an SI length written back in the file's unit, for messages.
  [[nodiscard]] std::string format_length(double metres) const;
};

// Reads `units:` (absent = defaults: deg, m).
[[nodiscard]] Units parse_units(Diagnostics& diag, const std::optional<Value>& value);

// R = Rz(yaw) Ry(pitch) Rx(roll): roll about the fixed x axis first, then pitch about fixed y,
// then yaw about fixed z (the usual robotics roll-pitch-yaw).
[[nodiscard]] Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy_rad);

// A rotation taking +z to the unit vector axis (the shortest arc; any one for axis = -z).
[[nodiscard]] Eigen::Matrix3d rotation_z_to(const Eigen::Vector3d& axis);

// `{position: [x,y,z], rpy: [r,p,y]}` in file units, both optional (identity); nullopt on error.
[[nodiscard]] std::optional<Eigen::Isometry3d> parse_pose(Diagnostics& diag, const Value& value,
                                                          const Units& units);

// A non-zero direction, normalised; nullopt (reported) for a zero or non-finite vector.
[[nodiscard]] std::optional<Eigen::Vector3d> read_direction(Diagnostics& diag, const Value& value);

}  // namespace wiresim::job_detail
