#include "job/units.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace wiresim::job_detail {

std::string Units::format_length(double metres) const {
  return fmt::format("{:.4g} {}", metres / length, length_name);
}

Quantity Units::coordinate() const {
  return {length_name, length, bounds::kMaxCoordinate_m, 0.0};
}

Quantity Units::size() const {
  return {length_name, length, bounds::kMaxCoordinate_m, bounds::kMinSize_m};
}

Quantity Units::angles() const {
  return {angle_name, angle, bounds::kMaxAngle_rad, 0.0};
}

Quantity Units::angle_step() const {
  return {angle_name, angle, bounds::kMaxAngle_rad, bounds::kMinAngleIncrement_rad};
}

Quantity Units::twist_rate() const {
  return {angle_name + "/m", angle, bounds::kMaxTwistRate_radpm, 0.0};
}

Quantity Units::joint_value(bool revolute) const {
  return revolute ? angles() : coordinate();
}

Quantity Units::joint_speed(bool revolute) const {
  return {(revolute ? angle_name : length_name) + "/s", revolute ? angle : length,
          bounds::kMaxSpeed_per_s, 0.0};
}

Units parse_units(Diagnostics& diag, const std::optional<Value>& value) {
  Units units;
  if (!value) return units;
  const MapReader map(diag, *value, {"angle", "length"});
  if (const auto v = map.get("angle")) {
    if (const auto word = read_choice(diag, *v, {"deg", "rad"})) {
      units.angle_name = *word;
      units.angle = *word == "deg" ? std::numbers::pi / 180.0 : 1.0;
    }
  }
  if (const auto v = map.get("length")) {
    if (const auto word = read_choice(diag, *v, {"m", "mm"})) {
      units.length_name = *word;
      units.length = *word == "mm" ? 1.0e-3 : 1.0;
    }
  }
  return units;
}

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d rotation_z_to(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized())
      .toRotationMatrix();
}

std::optional<Eigen::Isometry3d> parse_pose(Diagnostics& diag, const Value& value,
                                            const Units& units) {
  const MapReader map(diag, value, {"position", "rpy"});
  if (!map.is_map()) return std::nullopt;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  bool ok = true;
  if (const auto v = map.get("position")) {
    const auto p = read_vec3(diag, *v, units.coordinate());
    ok = ok && p.has_value();
    if (p) X.translation() = *p;
  }
  if (const auto v = map.get("rpy")) {
    const auto rpy = read_vec3(diag, *v, units.angles());
    ok = ok && rpy.has_value();
    if (rpy) X.linear() = rotation_from_rpy(*rpy);
  }
  if (!ok) return std::nullopt;
  return X;
}

std::optional<Eigen::Vector3d> read_direction(Diagnostics& diag, const Value& value) {
  const auto v = read_vec3(diag, value, bounds::kDirectionComponent);
  if (!v) return std::nullopt;
  const double n = v->norm();
  // Directions are written with O(1) components; anything this short is a zero vector.
  if (!(n > 1e-12)) {
    report(diag, value,
           fmt::format("must be a non-zero direction, got a vector of length {:g}", n));
    return std::nullopt;
  }
  Eigen::Vector3d unit = *v / n;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(unit[i]) < std::numeric_limits<double>::min()) unit[i] = 0.0;
  }
  return unit;
}

}  // namespace wiresim::job_detail
