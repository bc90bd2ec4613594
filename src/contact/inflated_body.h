// A bounded body grown by a margin: the solid of every point within `inflate_m` of another body's
// solid, for a clearance around a robot link's collision mesh or primitive.
#pragma once

#include <memory>
#include <string>

#include "contact/contact_body.h"

namespace wiresim {

// The Minkowski sum of the solid of `inner` with a ball of radius inflate_m. Outside `inner` its
// signed distance is exactly inner's minus inflate_m, with the same closest direction, so the
// normal and its derivative (the Hessian of the distance) are inner's and only the closest point
// moves out along the normal by inflate_m. Inside `inner` the same shift is used, which keeps
// the distance continuous and its gradient the outward normal: the penalty sees one smooth field.
// The inner body is used in the inflated body's frame B (its own pose stays the identity).
class InflatedBody final : public ContactBody {
 public:
  // Throws std::invalid_argument unless inner is non-null with finite bounds (a plane is
  // unbounded: move it instead) and inflate_m is finite and >= 0.
  InflatedBody(std::unique_ptr<ContactBody> inner, double inflate_m);

  [[nodiscard]] SurfaceProjection project(const Eigen::Vector3d& p_W) const override;
  [[nodiscard]] SurfaceProjection project_near(const Eigen::Vector3d& p_W,
                                               int& hint) const override;
  [[nodiscard]] Aabb bounds_W() const override;
  // The inner feature size grown by the margin (every convex feature's radius grows by it).
  [[nodiscard]] double feature_size() const override;
  // inner's answer for the box shrunk by the margin (in B).
  [[nodiscard]] bool may_touch(const Aabb& box_W) const override;
  [[nodiscard]] bool distance_is_lipschitz() const override {
    return inner_->distance_is_lipschitz();
  }
  [[nodiscard]] std::string kind() const override { return inner_->kind(); }

  [[nodiscard]] const ContactBody& inner() const { return *inner_; }
  [[nodiscard]] double inflate_m() const { return inflate_m_; }

 private:
  std::unique_ptr<ContactBody> inner_;
  double inflate_m_;
  Aabb bounds_B_;  // of the inner solid, in B
};

}  // namespace wiresim
