// A solid ball: the simplest curved obstacle, and the closed-form check of the contact curvature.
#pragma once

#include <string>

#include <Eigen/Core>

#include "contact/contact_body.h"

namespace wiresim {

class Sphere final : public ContactBody {
 public:
  // Ball of the given radius about p_BC. Throws std::invalid_argument unless radius > 0 and the
  // inputs are finite.
  Sphere(const Eigen::Vector3d& p_BC, double radius);

  // At the centre itself (the medial point) the normal is +z of B and the curvature zero.
  [[nodiscard]] SurfaceProjection project(const Eigen::Vector3d& p_W) const override;
  [[nodiscard]] Aabb bounds_W() const override;
  [[nodiscard]] double feature_size() const override { return radius_; }
  [[nodiscard]] bool distance_is_lipschitz() const override { return true; }
  [[nodiscard]] std::string kind() const override { return "sphere"; }

  [[nodiscard]] const Eigen::Vector3d& center_B() const { return p_BC_; }
  [[nodiscard]] double radius() const { return radius_; }

 private:
  Eigen::Vector3d p_BC_;
  double radius_;
};

}  // namespace wiresim
