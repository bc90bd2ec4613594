// A segment swept by a ball: the usual envelope of a robot link, smooth (C1) everywhere.
#pragma once

#include <string>

#include <Eigen/Core>

#include "contact/contact_body.h"

namespace wiresim {

class Capsule final : public ContactBody {
 public:
  // Points within radius of the segment p_BP0-p_BP1. Coincident end points give a sphere.
  // Throws std::invalid_argument unless radius > 0 and the inputs are finite.
  Capsule(const Eigen::Vector3d& p_BP0, const Eigen::Vector3d& p_BP1, double radius);

  // On the axis itself (the medial segment) the normal is a fixed perpendicular of the axis and
  // the curvature zero.
  [[nodiscard]] SurfaceProjection project(const Eigen::Vector3d& p_W) const override;
  [[nodiscard]] Aabb bounds_W() const override;
  [[nodiscard]] double feature_size() const override { return radius_; }
  [[nodiscard]] bool distance_is_lipschitz() const override { return true; }
  [[nodiscard]] std::string kind() const override { return "capsule"; }

  [[nodiscard]] const Eigen::Vector3d& p0_B() const { return p_BP0_; }
  [[nodiscard]] const Eigen::Vector3d& p1_B() const { return p_BP1_; }
  [[nodiscard]] double radius() const { return radius_; }

 private:
  Eigen::Vector3d p_BP0_;
  Eigen::Vector3d p_BP1_;
  Eigen::Vector3d axis_B_;  // unit P0 -> P1; +z of B for a sphere
  double length_;
  double radius_;
};

}  // namespace wiresim
