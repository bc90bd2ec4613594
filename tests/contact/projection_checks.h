// Shared checks of the SurfaceProjection invariants for the contact body tests.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "contact/contact_body.h"

namespace wiresim::testing {

// A pose with a rotation about a skew axis and an offset, so that no frame mix-up cancels out.
inline Eigen::Isometry3d skew_pose() {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).matrix();
  X_WB.translation() = Eigen::Vector3d(0.3, -0.2, 0.5);
  return X_WB;
}

// The invariants every projection guarantees (contact_body.h).
inline void expect_invariants(const SurfaceProjection& s, const Eigen::Vector3d& p_W) {
  EXPECT_TRUE(s.point_W.allFinite());
  EXPECT_TRUE(s.normal_W.allFinite());
  EXPECT_TRUE(std::isfinite(s.signed_distance));
  EXPECT_TRUE(s.dnormal_dp_W.allFinite());
  EXPECT_NEAR(s.normal_W.norm(), 1.0, 1e-12);
  EXPECT_NEAR(s.signed_distance, (p_W - s.point_W).dot(s.normal_W), 1e-12);
  EXPECT_LT((s.dnormal_dp_W - s.dnormal_dp_W.transpose()).norm(),
            1e-12 * std::max(1.0, s.dnormal_dp_W.norm()));
}

// Central differences: normal_W must be the gradient of signed_distance and dnormal_dp_W the
// derivative of normal_W, relative error < tol. p_W must be away from region boundaries.
inline void expect_consistent_derivatives(const ContactBody& body, const Eigen::Vector3d& p_W,
                                          double h = 1e-6, double tol = 1e-6) {
  SCOPED_TRACE(::testing::Message() << body.kind() << " at p_W = " << p_W.transpose());
  const SurfaceProjection s = body.project(p_W);
  expect_invariants(s, p_W);
  Eigen::Vector3d gradient;
  Eigen::Matrix3d dnormal;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d dp = h * Eigen::Vector3d::Unit(i);
    const SurfaceProjection plus = body.project(p_W + dp);
    const SurfaceProjection minus = body.project(p_W - dp);
    gradient[i] = (plus.signed_distance - minus.signed_distance) / (2.0 * h);
    dnormal.col(i) = (plus.normal_W - minus.normal_W) / (2.0 * h);
  }
  EXPECT_LT((gradient - s.normal_W).norm(), tol)
      << "gradient " << gradient.transpose() << " normal " << s.normal_W.transpose();
  EXPECT_LT((dnormal - s.dnormal_dp_W).norm(), tol * std::max(1.0, s.dnormal_dp_W.norm()))
      << "finite differences\n"
      << dnormal << "\nanalytic\n"
      << s.dnormal_dp_W;
}

}  // namespace wiresim::testing
