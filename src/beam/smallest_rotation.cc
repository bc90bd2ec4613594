#include "beam/smallest_rotation.h"

#include <stdexcept>

#include <Eigen/Geometry>

namespace wiresim {

bool smallest_rotation_defined(const Eigen::Vector3d& from_unit, const Eigen::Vector3d& to_unit) {
  return 1.0 + from_unit.dot(to_unit) > kSmallestRotationMinOnePlusCos;
}

Eigen::Matrix3d smallest_rotation(const Eigen::Vector3d& from_unit,
                                  const Eigen::Vector3d& to_unit) {
  if (!smallest_rotation_defined(from_unit, to_unit)) {
    throw std::domain_error(
        "smallest rotation: the two directions are (nearly) antiparallel, Lambda_SR is singular");
  }
  const Eigen::Vector3d axis = from_unit.cross(to_unit);
  Eigen::Matrix3d axis_x;
  axis_x << 0.0, -axis.z(), axis.y(), axis.z(), 0.0, -axis.x(), -axis.y(), axis.x(), 0.0;
  return Eigen::Matrix3d::Identity() + axis_x + axis_x * axis_x / (1.0 + from_unit.dot(to_unit));
}

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis_unit, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis_unit).toRotationMatrix();
}

}  // namespace wiresim
