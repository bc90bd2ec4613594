// The cross-product matrix: skew(v) * w = v x w.
#pragma once

#include <Eigen/Core>

namespace wiresim {

[[nodiscard]] inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace wiresim
