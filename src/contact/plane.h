// A half-space: the ground, a table, a wall. The solid lies behind the plane.
#pragma once

#include <string>

#include <Eigen/Core>

#include "contact/contact_body.h"

namespace wiresim {

class Plane final : public ContactBody {
 public:
  // The solid {p_B : n_B . (p_B - p_BO) <= 0} behind the plane through p_BO with outward normal
  // n_B (normalised here). Throws std::invalid_argument if n_B is zero or an input is not finite.
  Plane(const Eigen::Vector3d& p_BO, const Eigen::Vector3d& n_B);

  [[nodiscard]] SurfaceProjection project(const Eigen::Vector3d& p_W) const override;
  // Infinite except on the one side an axis-aligned plane bounds (a floor: hi.z = height).
  [[nodiscard]] Aabb bounds_W() const override;
  // +infinity: a flat face never limits the increment.
  [[nodiscard]] double feature_size() const override;
  [[nodiscard]] bool distance_is_lipschitz() const override { return true; }
  [[nodiscard]] std::string kind() const override { return "plane"; }

  [[nodiscard]] const Eigen::Vector3d& normal_B() const { return n_B_; }
  // n_B . p_BO: the signed distance is n_B . p_B - offset_B, no cancellation of p_B - p_BO.
  [[nodiscard]] double offset_B() const { return offset_B_; }

 private:
  Eigen::Vector3d n_B_;
  double offset_B_;
};

}  // namespace wiresim
