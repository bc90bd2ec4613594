// The `solver:` and `render:` blocks: numerical and output settings, all with defaults.
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "job/sections.h"

namespace wiresim::job_detail {

SolverSpec parse_solver(Context& ctx, const Value& value) {
  SolverSpec s;
  const MapReader map(
      ctx.diag, value,
      {"init_steps", "weight_steps", "max_iterations", "max_cutbacks", "snap_iterations",
       "follow_path", "residual_tolerance", "increment_tolerance", "max_increment"});
  if (!map.is_map()) return s;
  constexpr int kMany = 1'000'000;
  if (const auto n = int_in_range(ctx.diag, map.get("init_steps"), 1, kMany)) s.init_steps = *n;
  if (const auto n = int_in_range(ctx.diag, map.get("weight_steps"), 1, kMany)) s.weight_steps = *n;
  if (const auto n = int_in_range(ctx.diag, map.get("max_iterations"), 1, 10'000)) {
    s.max_iterations = *n;
  }
  // 2^30 bisections already reach below double resolution of any step.
  if (const auto n = int_in_range(ctx.diag, map.get("max_cutbacks"), 0, 30)) s.max_cutbacks = *n;
  if (const auto n = int_in_range(ctx.diag, map.get("snap_iterations"), 0, 10'000)) {
    s.snap_iterations = *n;
  }
  if (const auto v = map.get("follow_path")) {
    if (const auto b = read_bool(ctx.diag, *v)) s.follow_path = *b;
  }
  if (const auto x = positive_number(ctx.diag, map.get("residual_tolerance"), bounds::kTolerance)) {
    s.residual_tolerance = *x;
  }
  if (const auto x =
          positive_number(ctx.diag, map.get("increment_tolerance"), bounds::kTolerance)) {
    s.increment_tolerance = *x;
  }
  if (const auto v = map.get("max_increment")) {
    if (v->is_word("auto")) {
      s.max_increment_m.reset();
    } else if (v->is_word("off")) {
      s.max_increment_m = std::numeric_limits<double>::infinity();
    } else if (v->is_number()) {
      if (const auto d = positive_number(ctx.diag, v, ctx.units.size())) s.max_increment_m = *d;
    } else {
      report_expected(ctx.diag, *v, "'auto', 'off' or a length");
    }
  }
  return s;
}

namespace {

std::optional<CameraSpec> parse_camera(Context& ctx, const Value& value) {
  const MapReader map(ctx.diag, value, {"eye", "target", "up", "fov"});
  if (!map.is_map()) return std::nullopt;
  const std::size_t before = ctx.diag.count();
  CameraSpec cam;
  cam.view = "user";
  if (const auto v = map.require("eye")) {
    cam.eye_W = read_vec3(ctx.diag, *v, ctx.units.coordinate());
  }
  if (const auto v = map.require("target")) {
    cam.target_W = read_vec3(ctx.diag, *v, ctx.units.coordinate());
  }
  if (const auto v = map.get("up")) {
    if (const auto up = read_direction(ctx.diag, *v)) cam.up_W = *up;
  }
  if (const auto v = map.get("fov")) {
    if (const auto fov = positive_number(ctx.diag, v, ctx.units.angles())) {
      const double deg = *fov * 180.0 / std::numbers::pi;
      if (deg >= 0.1 && deg < 170.0) {
        cam.fov_deg = deg;
      } else {
        report(ctx.diag, *v,
               "a field of view must be between 0.1 and 170 degrees, got " + as_written(*v));
      }
    }
  }
  if (cam.eye_W && cam.target_W && (*cam.eye_W - *cam.target_W).norm() < bounds::kMinSize_m) {
    report(ctx.diag, value, "eye and target are the same point (less than 1 µm apart)");
  }
  if (ctx.diag.count() != before) return std::nullopt;
  return cam;
}

}  // namespace

RenderSpec parse_render(Context& ctx, const Value& value) {
  RenderSpec r;
  const MapReader map(ctx.diag, value,
                      {"enabled", "width", "height", "every", "supersample", "field", "views",
                       "camera", "show_frames", "vtk", "viewer", "translucent_links"});
  if (!map.is_map()) return r;
  if (const auto v = map.get("enabled")) {
    if (const auto b = read_bool(ctx.diag, *v)) r.enabled = *b;
  }
  if (const auto v = map.get("show_frames")) {
    if (const auto b = read_bool(ctx.diag, *v)) r.show_frames = *b;
  }
  if (const auto v = map.get("translucent_links")) {
    if (const auto b = read_bool(ctx.diag, *v)) r.translucent_links = *b;
  }
  if (const auto v = map.get("vtk")) {
    if (const auto b = read_bool(ctx.diag, *v)) r.vtk = *b;
  }
  if (const auto v = map.get("viewer")) {
    if (const auto b = read_bool(ctx.diag, *v)) r.viewer = *b;
  }
  if (const auto n = int_in_range(ctx.diag, map.get("width"), 16, 8192)) r.width = *n;
  if (const auto n = int_in_range(ctx.diag, map.get("height"), 16, 8192)) r.height = *n;
  if (const auto n = int_in_range(ctx.diag, map.get("every"), 1, std::numeric_limits<int>::max())) {
    r.every = *n;
  }
  if (const auto n = int_in_range(ctx.diag, map.get("supersample"), 1, 4)) r.supersample = *n;
  if (const auto v = map.get("field")) {
    if (const auto f =
            read_choice(ctx.diag, *v,
                        {"stress", "bend_utilisation", "axial_strain", "contact_force", "twist"})) {
      r.field = *f == "stress"             ? ColourField::kStress
                : *f == "bend_utilisation" ? ColourField::kBendUtilisation
                : *f == "axial_strain"     ? ColourField::kAxialStrain
                : *f == "contact_force"    ? ColourField::kContactForce
                                           : ColourField::kTwist;
    }
  }
  if (const auto v = map.get("views")) {
    for (const Value& item : items(ctx.diag, *v)) {
      if (const auto view =
              read_choice(ctx.diag, item, {"iso", "front", "side", "top", "close_up"})) {
        CameraSpec cam;
        cam.view = *view;
        r.cameras.push_back(cam);
      }
    }
  }
  if (const auto v = map.get("camera")) {
    if (const auto cam = parse_camera(ctx, *v)) r.cameras.push_back(*cam);
  }
  if (r.cameras.empty()) r.cameras.push_back(CameraSpec{});  // one iso camera
  return r;
}

}  // namespace wiresim::job_detail
