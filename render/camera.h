// Pinhole camera: look-at pose plus a symmetric perspective frustum. The same matrices feed
// OpenGL and project(), so a test can ask where a world point lands in the picture.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace wiresim::render {

// Named views of a z-up world. front looks along +y (x right), side along -x (y right), top down
// along -z (x right, y up in the picture), iso from the (+x, -y, +z) octant. close_up looks as
// iso does, at a box about the worst point of a run (render/frames.h).
enum class View { kIso, kFront, kSide, kTop, kCloseUp };

// "iso", "front", "side", "top", "close_up" -> View; anything else -> nullopt.
[[nodiscard]] std::optional<View> parse_view(std::string_view name);
[[nodiscard]] std::string_view view_name(View view);

// Where a world point lands: x to the right and y down from the top-left corner of a
// width x height picture, in pixels (pixel (i, j) covers [i, i+1) x [j, j+1)); depth is the
// distance in front of the camera along its axis, m; in_front is false behind the near plane.
struct Projection {
  double x = 0.0;
  double y = 0.0;
  double depth = 0.0;
  bool in_front = false;
};

class Camera {
 public:
  // A user camera. vertical_fov_deg in (0, 180); up must not be parallel to target - eye and
  // eye != target (throws std::invalid_argument). Near and far planes follow from the eye-target
  // distance d: [d/100, 100 d].
  static Camera look_at(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                        const Eigen::Vector3d& up_W, double vertical_fov_deg);

  // The camera of a named view that sees all of the box [lo_W, hi_W] with a margin, for pictures
  // of the given aspect (width / height). Call it once per sequence with the bounds of the whole
  // sequence so the camera does not jump between frames. A flat or point box is inflated to a
  // 0.1 m cube; an empty one (lo > hi) throws std::invalid_argument.
  static Camera fit(const Eigen::Vector3d& lo_W, const Eigen::Vector3d& hi_W, View view,
                    double aspect, double vertical_fov_deg = 35.0);

  // World -> eye transform (OpenGL convention: the camera looks down -z_E, y_E up).
  [[nodiscard]] Eigen::Matrix4d view_matrix() const;
  // Eye -> clip transform for pictures of the given aspect (width / height).
  [[nodiscard]] Eigen::Matrix4d projection_matrix(double aspect) const;
  // See Projection.
  [[nodiscard]] Projection project(const Eigen::Vector3d& p_W, int width, int height) const;

  [[nodiscard]] const Eigen::Vector3d& eye() const { return eye_W_; }
  [[nodiscard]] const Eigen::Vector3d& target() const { return target_W_; }
  [[nodiscard]] const Eigen::Vector3d& up() const { return up_W_; }
  [[nodiscard]] double vertical_fov_rad() const { return fov_y_rad_; }
  [[nodiscard]] double near_m() const { return near_m_; }
  [[nodiscard]] double far_m() const { return far_m_; }

 private:
  Camera(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W, const Eigen::Vector3d& up_W,
         double fov_y_rad, double near_m, double far_m);

  Eigen::Vector3d eye_W_;
  Eigen::Vector3d target_W_;
  Eigen::Vector3d up_W_;
  double fov_y_rad_;
  double near_m_;
  double far_m_;
};

}  // namespace wiresim::render
