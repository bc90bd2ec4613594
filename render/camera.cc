#include "render/camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

namespace wiresim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Fraction of the half field of view the fitted box may fill; the rest is breathing room.
constexpr double kFitFill = 0.88;

struct ViewDirections {
  Eigen::Vector3d to_eye;  // unit, from target towards the eye
  Eigen::Vector3d up;
};

ViewDirections directions(View view) {
  switch (view) {
    case View::kFront:
      return {-Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    case View::kSide:
      return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
    case View::kTop:
      return {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
    case View::kIso:
    case View::kCloseUp:
      break;
  }
  return {Eigen::Vector3d(1.0, -1.0, 1.0).normalized(), Eigen::Vector3d::UnitZ()};
}

void check_fov(double vertical_fov_deg) {
  if (!(vertical_fov_deg > 0.0 && vertical_fov_deg < 180.0)) {
    throw std::invalid_argument("camera: vertical field of view must be in (0, 180) degrees");
  }
}

}  // namespace

std::optional<View> parse_view(std::string_view name) {
  if (name == "iso") return View::kIso;
  if (name == "front") return View::kFront;
  if (name == "side") return View::kSide;
  if (name == "top") return View::kTop;
  if (name == "close_up") return View::kCloseUp;
  return std::nullopt;
}

std::string_view view_name(View view) {
  switch (view) {
    case View::kIso:
      return "iso";
    case View::kFront:
      return "front";
    case View::kSide:
      return "side";
    case View::kTop:
      return "top";
    case View::kCloseUp:
      return "close_up";
  }
  return "iso";
}

Camera::Camera(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
               const Eigen::Vector3d& up_W, double fov_y_rad, double near_m, double far_m)
    : eye_W_(eye_W),
      target_W_(target_W),
      up_W_(up_W),
      fov_y_rad_(fov_y_rad),
      near_m_(near_m),
      far_m_(far_m) {}

Camera Camera::look_at(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                       const Eigen::Vector3d& up_W, double vertical_fov_deg) {
  check_fov(vertical_fov_deg);
  const Eigen::Vector3d forward = target_W - eye_W;
  const double distance = forward.norm();
  if (!(distance > 0.0) || !std::isfinite(distance)) {
    throw std::invalid_argument("camera: eye and target must be distinct finite points");
  }
  if (forward.normalized().cross(up_W.normalized()).norm() < 1e-6 || !(up_W.norm() > 0.0)) {
    throw std::invalid_argument("camera: up must not be parallel to the viewing direction");
  }
  return {eye_W,
          target_W,
          up_W.normalized(),
          vertical_fov_deg * kPi / 180.0,
          distance / 100.0,
          distance * 100.0};
}

Camera Camera::fit(const Eigen::Vector3d& lo_W, const Eigen::Vector3d& hi_W, View view,
                   double aspect, double vertical_fov_deg) {
  check_fov(vertical_fov_deg);
  if (!(aspect > 0.0)) throw std::invalid_argument("camera: aspect must be positive");
  if ((lo_W.array() > hi_W.array()).any() || !lo_W.allFinite() || !hi_W.allFinite()) {
    throw std::invalid_argument("camera: cannot fit an empty or infinite box");
  }
  Eigen::Vector3d lo = lo_W;
  Eigen::Vector3d hi = hi_W;
  // A degenerate axis would make the fitted distance zero on that axis only; a floor keeps a
  // single point or a planar layout viewable.
  const double floor = std::max(0.1, 0.05 * (hi - lo).maxCoeff());
  for (int k = 0; k < 3; ++k) {
    if (hi[k] - lo[k] < floor) {
      const double mid = 0.5 * (lo[k] + hi[k]);
      lo[k] = mid - 0.5 * floor;
      hi[k] = mid + 0.5 * floor;
    }
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const ViewDirections dirs = directions(view);
  const Eigen::Vector3d back = dirs.to_eye;  // eye = centre + distance * back
  const Eigen::Vector3d right = (-back).cross(dirs.up).normalized();
  const Eigen::Vector3d up = right.cross(-back);
  const double tan_v = std::tan(0.5 * vertical_fov_deg * kPi / 180.0) * kFitFill;
  const double tan_h = tan_v * aspect;

  // Each corner c must satisfy |c.right| <= tan_h (distance - c.back), same for up: the exact
  // smallest distance for this view direction, so the box fills the picture.
  double distance = 0.0;
  double nearest_back = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
    const Eigen::Vector3d r = c - centre;
    const double along = r.dot(back);
    nearest_back = std::max(nearest_back, along);
    distance = std::max(distance, along + std::abs(r.dot(right)) / tan_h);
    distance = std::max(distance, along + std::abs(r.dot(up)) / tan_v);
  }
  const double radius = 0.5 * (hi - lo).norm();
  const double near_m = std::max(1e-3, 0.5 * (distance - nearest_back));
  // The ground grid may reach past the box; a generous far plane costs little depth precision.
  const double far_m = 4.0 * (distance + radius);
  return {centre + distance * back, centre, up, vertical_fov_deg * kPi / 180.0, near_m, far_m};
}

Eigen::Matrix4d Camera::view_matrix() const {
  const Eigen::Vector3d f = (target_W_ - eye_W_).normalized();
  const Eigen::Vector3d s = f.cross(up_W_).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -s.dot(eye_W_);
  V(1, 3) = -u.dot(eye_W_);
  V(2, 3) = f.dot(eye_W_);
  return V;
}

Eigen::Matrix4d Camera::projection_matrix(double aspect) const {
  const double fy = 1.0 / std::tan(0.5 * fov_y_rad_);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = fy / aspect;
  P(1, 1) = fy;
  P(2, 2) = (far_m_ + near_m_) / (near_m_ - far_m_);
  P(2, 3) = 2.0 * far_m_ * near_m_ / (near_m_ - far_m_);
  P(3, 2) = -1.0;
  return P;
}

Projection Camera::project(const Eigen::Vector3d& p_W, int width, int height) const {
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const Eigen::Vector4d p_E = view_matrix() * p_W.homogeneous();
  const Eigen::Vector4d clip = projection_matrix(aspect) * p_E;
  Projection out;
  out.depth = -p_E.z();
  out.in_front = out.depth > near_m_;
  if (clip.w() != 0.0) {
    out.x = 0.5 * (clip.x() / clip.w() + 1.0) * width;
    out.y = 0.5 * (1.0 - clip.y() / clip.w()) * height;
  }
  return out;
}

}  // namespace wiresim::render
