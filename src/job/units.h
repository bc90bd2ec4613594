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

  // The file's lengths and angles with their bounds (job/bounds.h).
  [[nodiscard]] Quantity coordinate() const;  // positions, DH lengths, arc lengths: |x| <= 10 km
  [[nodiscard]] Quantity size() const;        // radii, lengths: 1 µm ... 10 km
  [[nodiscard]] Quantity angles() const;      // |a| <= 1000 turns
  [[nodiscard]] Quantity angle_step() const;  // max_joint_increment: 1e-6 rad ... 1000 turns
  // A twist rate: the file's angle unit per metre whatever the length unit, like the other
  // per-metre values (N/m): "deg/m", |x| <= 1e10 rad/m.
  [[nodiscard]] Quantity twist_rate() const;
  // A joint's value q (angle or length), and its speed (per second).
  [[nodiscard]] Quantity joint_value(bool revolute) const;
  [[nodiscard]] Quantity joint_speed(bool revolute) const;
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

// A non-zero direction (components within ±1e6), normalised; nullopt (reported) for a zero,
// non-finite or out-of-bounds vector. Components that normalise to a subnormal become 0.
[[nodiscard]] std::optional<Eigen::Vector3d> read_direction(Diagnostics& diag, const Value& value);

}  // namespace wiresim::job_detail
