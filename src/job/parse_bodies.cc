// The `bodies:` list: rigid contact bodies on robot links or in the world.
#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "contact/stl_reader.h"
#include "contact/triangle_mesh.h"
#include "contact/untrusted_file.h"
#include "job/sections.h"
#include "job/suggest.h"

namespace wiresim::job_detail {

// TriangleMesh drops triangles of zero area, and weld_vertices those with two equal corners.
void check_mesh(Context& ctx, const Value& file_value, const std::string& file,
                const BodySpec& body, const std::string& prefix) {
  StlFile stl;
  try {
    stl = read_stl_file(body.mesh_path);
  } catch (const std::exception& e) {
    report(ctx.diag, file_value,
           prefix + fmt::format("cannot use mesh file '{}': {}", excerpt(file), e.what()));
    return;
  }
  double extent = 0.0;
  for (Eigen::Vector3d& v : stl.mesh.vertices) {
    v = body.mesh_scale * v.cwiseProduct(body.mesh_axis_scale);
    extent = std::max(extent, v.cwiseAbs().maxCoeff());
  }
  if (!(extent <= bounds::kMaxCoordinate_m)) {
    report(ctx.diag, file_value,
           prefix +
               fmt::format("mesh file '{}' reaches {} from its origin with scale {:g}, beyond the "
                           "{} a coordinate may have: is the scale right?",
                           excerpt(file), ctx.units.format_length(extent),
                           body.mesh_scale / ctx.units.length * body.mesh_axis_scale.maxCoeff(),
                           ctx.units.format_length(bounds::kMaxCoordinate_m)));
    return;
  }
  try {
    const TriangleMesh mesh(stl.mesh);
    const std::size_t kept = static_cast<std::size_t>(mesh.triangle_count());
    if (kept < stl.facets) {
      ctx.diag.warning(
          file_value.mark(), file_value.path,
          prefix + fmt::format("{} of the {} triangles of mesh file '{}' have zero area "
                               "(degenerate) and are left out of contact",
                               stl.facets - kept, stl.facets, excerpt(file)));
    }
  } catch (const std::invalid_argument&) {
    report(ctx.diag, file_value,
           prefix + fmt::format(
                        "mesh file '{}' has no usable triangle: all {} of its triangles have zero "
                        "area (degenerate)",
                        excerpt(file), stl.facets));
  }
}

namespace {

const std::vector<std::string_view> kShapes = {"plane",   "sphere", "cylinder",
                                               "capsule", "box",    "mesh"};

// Reads one shape block into body (geometry and X_LB); returns false on any problem.
bool parse_shape(Context& ctx, const std::string& shape, const Value& value, BodySpec& body) {
  const Quantity position = ctx.units.coordinate();
  const Quantity size = ctx.units.size();
  Diagnostics& diag = ctx.diag;
  const std::size_t before = diag.count();
  if (shape == "plane") {
    body.shape = BodyShape::kPlane;
    const MapReader map(diag, value, {"point", "normal"});
    if (!map.is_map()) return false;
    if (const auto v = map.get("point")) {
      if (const auto p = read_vec3(diag, *v, position)) body.X_LB.translation() = *p;
    }
    if (const auto v = map.require("normal")) {
      if (const auto n = read_direction(diag, *v)) body.X_LB.linear() = rotation_z_to(*n);
    }
  } else if (shape == "sphere") {
    body.shape = BodyShape::kSphere;
    const MapReader map(diag, value, {"center", "radius"});
    if (!map.is_map()) return false;
    if (const auto v = map.get("center")) {
      if (const auto c = read_vec3(diag, *v, position)) body.X_LB.translation() = *c;
    }
    if (const auto r = positive_number(diag, map.require("radius"), size)) body.radius_m = *r;
  } else if (shape == "cylinder" || shape == "capsule") {
    body.shape = shape == "cylinder" ? BodyShape::kCylinder : BodyShape::kCapsule;
    const MapReader map(diag, value, {"p0", "p1", "radius"});
    if (!map.is_map()) return false;
    const auto p0v = map.require("p0");
    const auto p1v = map.require("p1");
    const auto p0 = p0v ? read_vec3(diag, *p0v, position) : std::nullopt;
    const auto p1 = p1v ? read_vec3(diag, *p1v, position) : std::nullopt;
    if (const auto r = positive_number(diag, map.require("radius"), size)) body.radius_m = *r;
    if (p0 && p1) {
      const Eigen::Vector3d axis = *p1 - *p0;
      body.length_m = axis.norm();
      body.X_LB.translation() = 0.5 * (*p0 + *p1);
      if (body.length_m >= bounds::kMinSize_m) {
        body.X_LB.linear() = rotation_z_to(axis);
      } else if (body.shape == BodyShape::kCylinder) {
        // A capsule of zero length is a sphere; a cylinder of zero length has no lateral surface.
        report(diag, *p1v,
               fmt::format("a cylinder needs p1 different from p0 (at least {} apart)",
                           ctx.units.format_length(bounds::kMinSize_m)));
      } else if (body.length_m > 0.0) {
        // Its axis direction would be rounding noise.
        report(diag, *p1v,
               fmt::format("p1 is only {} from p0: give the same point for a sphere, or at least "
                           "{} apart",
                           ctx.units.format_length(body.length_m),
                           ctx.units.format_length(bounds::kMinSize_m)));
      }
    }
  } else if (shape == "box") {
    body.shape = BodyShape::kBox;
    const MapReader map(diag, value, {"center", "half_extents", "rpy"});
    if (!map.is_map()) return false;
    if (const auto v = map.get("center")) {
      if (const auto c = read_vec3(diag, *v, position)) body.X_LB.translation() = *c;
    }
    if (const auto v = map.get("rpy")) {
      if (const auto rpy = read_vec3(diag, *v, ctx.units.angles())) {
        body.X_LB.linear() = rotation_from_rpy(*rpy);
      }
    }
    if (const auto v = map.require("half_extents")) {
      if (const auto h = read_vec3(diag, *v, size)) {
        if (h->minCoeff() > 0.0) {
          body.half_extents_m = *h;
        } else {
          report(diag, *v, "every half extent must be positive");
        }
      }
    }
  } else {
    body.shape = BodyShape::kMesh;
    const MapReader map(diag, value, {"file", "scale", "position", "rpy"});
    if (!map.is_map()) return false;
    if (const auto v = map.get("position")) {
      if (const auto p = read_vec3(diag, *v, position)) body.X_LB.translation() = *p;
    }
    if (const auto v = map.get("rpy")) {
      if (const auto rpy = read_vec3(diag, *v, ctx.units.angles())) {
        body.X_LB.linear() = rotation_from_rpy(*rpy);
      }
    }
    // scale converts STL coordinates to the file's length unit; then on to metres.
    double scale = 1.0;
    const bool scale_ok = !map.has("scale") || [&] {
      const auto s = positive_number(diag, map.get("scale"), bounds::kMeshScale);
      if (s) scale = *s;
      return s.has_value();
    }();
    body.mesh_scale = scale * ctx.units.length;
    if (const auto v = map.require("file")) {
      if (const auto file = read_string(diag, *v)) {
        if (const auto path = ctx.input_file(*v, *file, "mesh file")) {
          body.mesh_path = *path;
          // Read here so a broken file is reported with the job, not mid-run.
          if (scale_ok) check_mesh(ctx, *v, *file, body, "");
        }
      }
    }
  }
  return diag.count() == before;
}

std::optional<BodySpec> parse_body(Context& ctx, const Value& value, std::size_t index,
                                   const LinkRange& links, std::set<std::string>& names) {
  std::vector<std::string_view> known = {"name", "link"};
  known.insert(known.end(), kShapes.begin(), kShapes.end());
  const MapReader map(ctx.diag, value, known);
  if (!map.is_map()) return std::nullopt;
  const std::size_t before = ctx.diag.count();
  BodySpec body;
  body.name = fmt::format("body_{}", index);
  if (const auto v = map.get("name")) {
    if (const auto s = read_string(ctx.diag, *v)) body.name = *s;
  }
  if (!names.insert(body.name).second) {
    report(ctx.diag, member_or_self(value, "name"),
           fmt::format("body name '{}' is used twice (names must be unique)", excerpt(body.name)));
  }
  body.mark = ctx.diag.mark(value.mark(), value.path);
  if (const auto link = parse_link(ctx, map.get("link"), links)) body.link = *link;
  const std::size_t before_shape = ctx.diag.count();
  if (const auto shape = map.one_of(kShapes, false)) {
    parse_shape(ctx, std::string(*shape), *map.get(*shape), body);
  } else if (ctx.diag.count() == before_shape && !map.misspelt_any(kShapes)) {
    // (not when already reported as two shapes or as a misspelt shape key)
    report(ctx.diag, value, fmt::format("a body needs a shape: one of {}", quoted_list(kShapes)));
  }
  if (ctx.diag.count() != before) return std::nullopt;
  return body;
}

}  // namespace

std::optional<std::vector<BodySpec>> parse_bodies(Context& ctx, const Value& value,
                                                  const LinkRange& links,
                                                  std::set<std::string>& names_out) {
  const std::size_t before = ctx.diag.count();
  std::vector<BodySpec> bodies;
  const std::vector<Value> list = items(ctx.diag, value);
  for (std::size_t i = 0; i < list.size(); ++i) {
    // (through a const node: a non-const operator[] would add the key to the document)
    const YAML::Node& node = list[i].node;
    if (node.IsMap() && node["from_robot"]) {
      parse_robot_bodies(ctx, list[i], links, bodies, names_out);
    } else if (auto body = parse_body(ctx, list[i], i, links, names_out)) {
      bodies.push_back(std::move(*body));
    }
  }
  if (ctx.diag.count() != before) return std::nullopt;
  return bodies;
}

}  // namespace wiresim::job_detail
