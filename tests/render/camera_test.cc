#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace wiresim::render {
namespace {

TEST(Camera, ParsesViewNames) {
  for (const View v : {View::kIso, View::kFront, View::kSide, View::kTop}) {
    EXPECT_EQ(parse_view(view_name(v)), v);
  }
  EXPECT_FALSE(parse_view("back").has_value());
}

TEST(Camera, TargetProjectsToImageCentre) {
  const Camera cam = Camera::look_at({2.0, -3.0, 1.5}, {0.1, 0.2, 0.3}, {0.0, 0.0, 1.0}, 40.0);
  const Projection p = cam.project({0.1, 0.2, 0.3}, 160, 120);
  EXPECT_NEAR(p.x, 80.0, 1e-9);
  EXPECT_NEAR(p.y, 60.0, 1e-9);
  EXPECT_TRUE(p.in_front);
  EXPECT_NEAR(p.depth, std::sqrt(1.9 * 1.9 + 3.2 * 3.2 + 1.2 * 1.2), 1e-9);
}

// A point up and to the right of the target must land up (smaller y) and right in the picture,
// and a point behind the eye must be flagged.
TEST(Camera, ImageAxesFollowWorldAxesInFrontView) {
  const Camera cam = Camera::look_at({0.0, -5.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 30.0);
  const Projection p = cam.project({0.5, 0.0, 0.5}, 200, 100);
  EXPECT_GT(p.x, 100.0);
  EXPECT_LT(p.y, 50.0);
  // Square pixels: equal world offsets give equal pixel offsets horizontally and vertically.
  EXPECT_NEAR(p.x - 100.0, 50.0 - p.y, 1e-9);
  EXPECT_FALSE(cam.project({0.0, -6.0, 0.0}, 200, 100).in_front);
}

TEST(Camera, RejectsDegenerateInput) {
  EXPECT_THROW(Camera::look_at({0, 0, 1}, {0, 0, 0}, {0, 0, 1}, 40.0), std::invalid_argument);
  EXPECT_THROW(Camera::look_at({0, 0, 0}, {0, 0, 0}, {0, 0, 1}, 40.0), std::invalid_argument);
  EXPECT_THROW(Camera::look_at({1, 0, 0}, {0, 0, 0}, {0, 0, 1}, 0.0), std::invalid_argument);
  EXPECT_THROW(Camera::fit({1, 1, 1}, {0, 0, 0}, View::kIso, 1.0), std::invalid_argument);
}

// Every corner of the box is inside the picture for every named view and aspect, and the box is
// not lost in the middle: its projection spans most of the limiting image dimension.
TEST(Camera, FitContainsAndFillsBoxForEveryView) {
  const Eigen::Vector3d lo(-0.4, -0.2, 0.0);
  const Eigen::Vector3d hi(0.9, 0.6, 1.3);
  for (const View view : {View::kIso, View::kFront, View::kSide, View::kTop}) {
    for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{400, 400}, std::pair{300, 600}}) {
      const Camera cam = Camera::fit(lo, hi, view, static_cast<double>(w) / h);
      double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d c((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                (i & 4) ? hi.z() : lo.z());
        const Projection p = cam.project(c, w, h);
        SCOPED_TRACE(std::string(view_name(view)) + " " + std::to_string(w) + "x" +
                     std::to_string(h) + " corner " + std::to_string(i));
        EXPECT_TRUE(p.in_front);
        EXPECT_GT(p.depth, cam.near_m());
        EXPECT_LT(p.depth, cam.far_m());
        EXPECT_GE(p.x, 0.0);
        EXPECT_LE(p.x, w);
        EXPECT_GE(p.y, 0.0);
        EXPECT_LE(p.y, h);
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
      }
      EXPECT_GT(std::max((x1 - x0) / w, (y1 - y0) / h), 0.7) << view_name(view);
    }
  }
}

TEST(Camera, FitOfPointBoxIsUsable) {
  const Camera cam = Camera::fit({1, 1, 1}, {1, 1, 1}, View::kTop, 1.0);
  const Projection p = cam.project({1, 1, 1}, 100, 100);
  EXPECT_NEAR(p.x, 50.0, 1e-9);
  EXPECT_NEAR(p.y, 50.0, 1e-9);
  EXPECT_TRUE(p.in_front);
}

}  // namespace
}  // namespace wiresim::render
