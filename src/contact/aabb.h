// Axis-aligned bounding box, the currency of every broad-phase test.
#pragma once

#include <limits>

#include <Eigen/Core>

namespace wiresim {

struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  [[nodiscard]] bool empty() const { return (lo.array() > hi.array()).any(); }
  void extend(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Aabb& other) {
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
  }
  // Grown by margin on every side.
  [[nodiscard]] Aabb inflated(double margin) const {
    return {lo.array() - margin, hi.array() + margin};
  }
  [[nodiscard]] bool overlaps(const Aabb& other) const {
    return (lo.array() <= other.hi.array()).all() && (other.lo.array() <= hi.array()).all();
  }
  [[nodiscard]] Eigen::Vector3d center() const { return 0.5 * (lo + hi); }
  [[nodiscard]] Eigen::Vector3d extent() const { return hi - lo; }
};

}  // namespace wiresim
