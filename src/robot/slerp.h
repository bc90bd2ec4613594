// Great-circle interpolation of directions: how a clamp's tangent turns between two keys.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wiresim {

// The unit vector at fraction tau in [0, 1] of the shortest rotation from unit a to unit b, at
// constant angular speed. For antiparallel a and b the rotation axis is a.unitOrthogonal()
// (deterministic; the path is not unique there).
inline Eigen::Vector3d slerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tau) {
  const double angle = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  if (angle < 1e-12) return a;
  if (std::numbers::pi - angle < 1e-9) {
    return Eigen::AngleAxisd(tau * angle, a.unitOrthogonal()) * a;
  }
  return (std::sin((1.0 - tau) * angle) * a + std::sin(tau * angle) * b) / std::sin(angle);
}

}  // namespace wiresim
