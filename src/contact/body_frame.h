// Moving a query point into a body's frame B and the body's answer back to the world frame W.
// Every body computes its geometry in B, where it is fixed, so a pose update costs nothing.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "contact/aabb.h"
#include "contact/contact_body.h"

namespace wiresim::internal {

// p_B = X_WB^-1 p_W for a rigid X_WB. R^T (p - t) avoids building the inverse per query.
inline Eigen::Vector3d to_body(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_W) {
  return X_WB.linear().transpose() * (p_W - X_WB.translation());
}

// The projection in_B, whose fields hold B-frame quantities despite their _W names, expressed in
// W. The distance is frame-invariant; the normal rotates; its derivative transforms as a
// bilinear form, R dn_B R^T.
inline SurfaceProjection to_world(const Eigen::Isometry3d& X_WB, const SurfaceProjection& in_B) {
  const Eigen::Matrix3d R_WB = X_WB.linear();
  SurfaceProjection out;
  out.point_W = R_WB * in_B.point_W + X_WB.translation();
  out.normal_W = R_WB * in_B.normal_W;
  out.signed_distance = in_B.signed_distance;
  out.dnormal_dp_W = R_WB * in_B.dnormal_dp_W * R_WB.transpose();
  return out;
}

// The world AABB enclosing a B-frame AABB at pose X_WB (not the tightest box of the solid inside,
// but exact for boxes and cheap: centre moves, half extents map through |R|).
inline Aabb box_to_world(const Eigen::Isometry3d& X_WB, const Aabb& box_B) {
  if (box_B.empty()) return {};
  const Eigen::Vector3d c_W = X_WB * box_B.center();
  const Eigen::Vector3d half_W = X_WB.linear().cwiseAbs() * (0.5 * box_B.extent());
  return {c_W - half_W, c_W + half_W};
}

// A unit vector perpendicular to the unit vector a, the same for the same a. Used where the
// outward normal is not unique (on an axis) and any deterministic choice is as good as another.
inline Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& a) {
  int k = 0;  // the axis least aligned with a gives the best-conditioned cross product
  a.cwiseAbs().minCoeff(&k);
  return a.cross(Eigen::Vector3d::Unit(k)).normalized();
}

}  // namespace wiresim::internal
