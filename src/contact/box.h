// A solid rectangular box: a fixture, a control cabinet, a link's simplified envelope.
#pragma once

#include <string>

#include <Eigen/Core>

#include "contact/contact_body.h"

namespace wiresim {

class Box final : public ContactBody {
 public:
  // The box |p_B(i)| <= half_extents(i), centred on B's origin, its edges along B's axes.
  // Throws std::invalid_argument unless every half extent is finite and > 0.
  explicit Box(const Eigen::Vector3d& half_extents);

  // Outside: closest point on a face, edge or vertex. Inside: the nearest face (ties: the lowest
  // axis, the + side).
  [[nodiscard]] SurfaceProjection project(const Eigen::Vector3d& p_W) const override;
  [[nodiscard]] Aabb bounds_W() const override;
  // Half of the smallest side.
  [[nodiscard]] double feature_size() const override { return half_extents_.minCoeff(); }
  [[nodiscard]] bool distance_is_lipschitz() const override { return true; }
  [[nodiscard]] std::string kind() const override { return "box"; }

  [[nodiscard]] const Eigen::Vector3d& half_extents() const { return half_extents_; }

 private:
  Eigen::Vector3d half_extents_;
};

}  // namespace wiresim
