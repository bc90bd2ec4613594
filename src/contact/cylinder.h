// A finite solid cylinder with flat end caps: a pipe, a post, a motor housing.
#pragma once

#include <string>

#include <Eigen/Core>

#include "contact/contact_body.h"

namespace wiresim {

class Cylinder final : public ContactBody {
 public:
  // Disc of the given radius swept along the axis p_BP0 -> p_BP1, closed by two flat caps.
  // Throws std::invalid_argument unless radius > 0, p_BP0 != p_BP1 and the inputs are finite.
  Cylinder(const Eigen::Vector3d& p_BP0, const Eigen::Vector3d& p_BP1, double radius);

  // Closest point on the lateral surface, a cap disc or a rim circle. Inside, the nearest of
  // lateral surface and caps. On the axis (where the lateral normal is not unique) the normal is
  // a fixed perpendicular of the axis and the curvature zero.
  [[nodiscard]] SurfaceProjection project(const Eigen::Vector3d& p_W) const override;
  // Exact: each end disc spans radius * sqrt(1 - a_i^2) along world axis i.
  [[nodiscard]] Aabb bounds_W() const override;
  // min(radius, length / 2): the thinner of the two dimensions the cable can be pushed through.
  [[nodiscard]] double feature_size() const override;
  [[nodiscard]] bool distance_is_lipschitz() const override { return true; }
  [[nodiscard]] std::string kind() const override { return "cylinder"; }

  [[nodiscard]] const Eigen::Vector3d& p0_B() const { return p_BP0_; }
  [[nodiscard]] const Eigen::Vector3d& p1_B() const { return p_BP1_; }
  [[nodiscard]] double radius() const { return radius_; }
  [[nodiscard]] double length() const { return length_; }

 private:
  Eigen::Vector3d p_BP0_;
  Eigen::Vector3d p_BP1_;
  Eigen::Vector3d axis_B_;  // unit P0 -> P1
  double length_;
  double radius_;
};

}  // namespace wiresim
