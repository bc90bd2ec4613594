// What one frame shows, in plain types the caller fills from its own results. The renderer knows
// nothing about the solver: it draws what is here and nothing else.
//
// Conventions: world frame W with z up (the ground is the plane z = ground.height_m); SI units;
// colours are display RGB in [0, 1].
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wiresim::render {

struct Colour {
  float r = 0.7f;
  float g = 0.7f;
  float b = 0.7f;
};

enum class BodyKind { kPlane, kSphere, kCylinder, kCapsule, kBox, kMesh };

// A triangle soup in a body frame B. Shared and immutable so the renderer can cache its
// tessellation by identity across frames instead of re-hashing the vertices every frame.
struct RenderMesh {
  std::vector<Eigen::Vector3d> vertices_B;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

// A robot link body. Geometry lives in the body frame B, the pose X_WB places it:
//  - sphere: centre at the origin, radius_m;
//  - cylinder: axis z_B, centred at the origin, full length length_m, radius_m, capped;
//  - capsule: axis z_B, hemisphere centres at z = ±length_m/2, radius_m;
//  - box: centred at the origin, half_extents_m along x_B, y_B, z_B;
//  - plane: the plane z_B = 0 with normal +z_B, drawn as a square of half side plane_half_size_m;
//  - mesh: *mesh, flat-shaded.
struct RenderBody {
  BodyKind kind = BodyKind::kSphere;
  double radius_m = 0.05;
  double length_m = 0.1;
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Constant(0.05);
  double plane_half_size_m = 0.5;
  std::shared_ptr<const RenderMesh> mesh;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Colour colour{0.62f, 0.66f, 0.72f};
  // Below 1: drawn blended after everything opaque, without writing depth, so that the cable
  // behind the body shows through it.
  float opacity = 1.0f;
};

// One cable as a tube around a centreline the caller has sampled densely from its Hermite curve.
// field[i] colours point i through the colour map over [Overlay::field_min, field_max]; with an
// empty field the tube is drawn in solid_colour. tangents_W may be empty (then they are taken
// from the polyline).
struct RenderCable {
  std::vector<Eigen::Vector3d> centreline_W;
  std::vector<Eigen::Vector3d> tangents_W;
  std::vector<double> field;
  double radius_m = 0.01;
  Colour solid_colour{0.95f, 0.55f, 0.15f};
};

// A contact sample: drawn as a highlighted ball whose size grows with magnitude (N) relative to
// the largest contact of the frame.
struct ContactMarker {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double magnitude_N = 0.0;
  double radius_m = 0.012;
};

// How an attachment is drawn: a clamp, swivel or pin as a collar; a ring as a flat, wide disc; a
// guide as a long sleeve; a retraction device's entrance as a sleeve with a rod along its axis
// (the rail the cable is drawn in along). Each has its own colour (RenderOptions).
enum class MarkerShape { kCollar, kRing, kGuide, kEntrance };

// An attachment: a marker around the cable, its axis along direction_W. Sliding attachments are
// drawn where the cable passes them (their arc length at the step).
struct ClampMarker {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitX();
  double radius_m = 0.02;
  MarkerShape shape = MarkerShape::kCollar;
};

// A coordinate frame drawn as red/green/blue axes along x/y/z.
struct RenderFrame {
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
  double axis_length_m = 0.1;
};

// 2-D annotations drawn after the 3-D scene. field_min/field_max also scale the cable colours,
// so the caller should fix them for a whole sequence (a frame-by-frame range would make colours
// incomparable between frames). field_max <= field_min maps every value to the middle colour.
// A marker ring around a point of the picture with a box of text beside it (x right, y down
// from the top-left corner, pixels). violated: a limit's worst point (ring in the over-limit
// colour) rather than the frame's current worst (black ring).
struct PixelCallout {
  double x = 0.0;
  double y = 0.0;
  std::vector<std::string> lines;
  bool violated = false;
};

// field_limit: values above it are drawn in the over-limit colour (colormap.h) and the colour
// bar marks it; +infinity: no limit.
struct Overlay {
  std::vector<std::string> lines;  // top-left, one text line each
  bool show_colour_bar = true;
  std::string colour_bar_label;  // quantity and units, e.g. "bending stress [MPa]"
  double field_min = 0.0;
  double field_max = 1.0;
  double field_limit = std::numeric_limits<double>::infinity();
  std::vector<PixelCallout> callouts;
};

// A callout at a world point: the renderer projects it with the frame's camera into
// Overlay::callouts (a point behind the camera or outside the picture gets none).
struct Callout {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  std::vector<std::string> lines;
  bool violated = false;
};

// A finite grid on the ground plane z = height_m, centred at centre_W (x, y).
struct Ground {
  bool visible = true;
  double height_m = 0.0;
  Eigen::Vector2d centre_W = Eigen::Vector2d::Zero();
  double half_size_m = 1.0;
  double spacing_m = 0.1;
};

struct Scene {
  std::vector<RenderBody> bodies;
  std::vector<RenderCable> cables;
  std::vector<ContactMarker> contacts;
  // One per contact, or empty: all in RenderOptions::contact_colour.
  std::vector<Colour> contact_colours;
  std::vector<ClampMarker> clamps;
  std::vector<RenderFrame> frames;
  std::vector<Callout> callouts;
  Overlay overlay;
  Ground ground;
};

}  // namespace wiresim::render
