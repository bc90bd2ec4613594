#include "contact/inflated_body.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "contact/body_frame.h"

namespace wiresim {

InflatedBody::InflatedBody(std::unique_ptr<ContactBody> inner, double inflate_m)
    : inner_(std::move(inner)), inflate_m_(inflate_m) {
  if (!inner_) throw std::invalid_argument("InflatedBody: no inner body");
  if (!(inflate_m_ >= 0.0) || !std::isfinite(inflate_m_)) {
    throw std::invalid_argument("InflatedBody: the margin must be finite and >= 0");
  }
  inner_->set_pose(Eigen::Isometry3d::Identity());
  bounds_B_ = inner_->bounds_W();  // at the identity pose: the B-frame bounds
  if (bounds_B_.empty() || !bounds_B_.lo.allFinite() || !bounds_B_.hi.allFinite()) {
    throw std::invalid_argument("InflatedBody: the inner body must be bounded");
  }
}

SurfaceProjection InflatedBody::project(const Eigen::Vector3d& p_W) const {
  int no_hint = -1;
  return project_near(p_W, no_hint);
}

SurfaceProjection InflatedBody::project_near(const Eigen::Vector3d& p_W, int& hint) const {
  SurfaceProjection in_B = inner_->project_near(internal::to_body(pose(), p_W), hint);
  in_B.point_W += inflate_m_ * in_B.normal_W;
  in_B.signed_distance -= inflate_m_;
  return internal::to_world(pose(), in_B);
}

Aabb InflatedBody::bounds_W() const {
  return internal::box_to_world(pose(), bounds_B_).inflated(inflate_m_);
}

bool InflatedBody::may_touch(const Aabb& box_W) const {
  // A point within the margin of the inner solid lies within the margin of the box's points:
  // the inner body may touch the box grown by the margin.
  return inner_->may_touch(internal::box_to_world(pose().inverse(), box_W).inflated(inflate_m_));
}

double InflatedBody::feature_size() const {
  return inner_->feature_size() + inflate_m_;
}

}  // namespace wiresim
