// `bodies: [{from_robot: collision, inflate, exclude}]`: the contact bodies of a URDF robot's own
// collision geometry, one per <collision> element of every link (job-format.md, "Bodies from the
// robot"), through the same shapes and STL checks as the bodies a job lists itself.
#include <algorithm>
#include <cctype>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "contact/untrusted_file.h"
#include "job/sections.h"
#include "robot/closest_name.h"

namespace wiresim::job_detail {
namespace {

// The links not to make bodies for, in the order given; reports names the URDF lacks.
std::vector<std::string> read_exclude(Context& ctx, const std::optional<Value>& value,
                                      const UrdfChain& chain) {
  std::vector<std::string> out;
  if (!value) return out;
  for (const Value& item : items(ctx.diag, *value)) {
    const auto name = read_string(ctx.diag, item);
    if (!name) continue;
    if (!chain.find_link(*name)) {
      report(ctx.diag, item,
             fmt::format("the robot has no link '{}'{}; its links are {}", excerpt(*name),
                         did_you_mean(*name, chain.link_names()),
                         quoted_link_names(chain.link_names())));
      continue;
    }
    if (std::find(out.begin(), out.end(), *name) == out.end()) out.push_back(*name);
  }
  return out;
}

bool is_stl(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".stl";
}

// The body of collision element k of link frame `link` (geometry from the URDF, in metres
// whatever the job's units); false, reported at value, when it cannot be a contact body.
bool collision_body(Context& ctx, const Value& value, const UrdfChain& chain, int link,
                    std::size_t k, BodySpec& body) {
  const UrdfShape& shape = chain.link(link).collisions[k];
  const UrdfGeometry& g = shape.geometry;
  body.X_LB = shape.X_LG;
  const std::string prefix =
      fmt::format("link '{}', collision {} (URDF line {}): ", excerpt(chain.link_name(link)), k,
                  shape.where.line);
  switch (g.type) {
    case UrdfGeometryType::kSphere:
      body.shape = BodyShape::kSphere;
      body.radius_m = g.radius_m;
      return true;
    case UrdfGeometryType::kCylinder:
      // Both: axis z of the element's frame, centred on its origin.
      body.shape = BodyShape::kCylinder;
      body.radius_m = g.radius_m;
      body.length_m = g.length_m;
      return true;
    case UrdfGeometryType::kBox:
      body.shape = BodyShape::kBox;
      body.half_extents_m = 0.5 * g.box_size_m;
      return true;
    case UrdfGeometryType::kMesh:
      break;
  }
  body.shape = BodyShape::kMesh;
  body.mesh_axis_scale = g.mesh_scale;
  if (!is_stl(g.mesh_path)) {
    report(ctx.diag, value,
           prefix + fmt::format("mesh '{}' is not an STL file: contact bodies need STL meshes "
                                "(convert it, or exclude the link)",
                                excerpt(g.mesh_filename)));
    return false;
  }
  const std::size_t before = ctx.diag.count();
  const auto path = ctx.input_file(value, g.mesh_path.string(), "mesh file");
  if (!path) return false;
  body.mesh_path = *path;
  check_mesh(ctx, value, g.mesh_filename, body, prefix);
  return ctx.diag.count() == before;
}

}  // namespace

void parse_robot_bodies(Context& ctx, const Value& value, const LinkRange& links,
                        std::vector<BodySpec>& bodies, std::set<std::string>& names_out) {
  const MapReader map(ctx.diag, value, {"from_robot", "inflate", "exclude"});
  if (!map.is_map()) return;
  const Value from = *map.get("from_robot");
  const std::size_t before = ctx.diag.count();
  const auto kind = read_choice(ctx.diag, from, {"collision"});
  double inflate_m = 0.0;
  if (const auto v = map.get("inflate")) {
    if (const auto d = non_negative_number(ctx.diag, v, ctx.units.size())) inflate_m = *d;
  }
  if (!kind) return;
  if (!links.has_robot) {
    report(ctx.diag, from, "'from_robot' makes bodies of a robot's links, and this job has none");
    return;
  }
  if (!links.known) return;  // the robot block is broken, and reported
  if (links.urdf == nullptr) {
    report(ctx.diag, from,
           "a DH robot has no collision geometry: 'from_robot' needs a URDF robot "
           "(robot: {urdf: FILE}); list the link envelopes as bodies instead");
    return;
  }
  const UrdfChain& chain = *links.urdf;
  auto entry = std::make_shared<RobotBodiesSpec>();
  entry->inflate_m = inflate_m;
  entry->exclude = read_exclude(ctx, map.get("exclude"), chain);
  const std::vector<std::string>& exclude = entry->exclude;
  if (ctx.diag.count() != before) return;
  std::size_t made = 0;
  for (int link = 0; link < chain.num_links(); ++link) {
    if (std::find(exclude.begin(), exclude.end(), chain.link_name(link)) != exclude.end()) continue;
    for (std::size_t k = 0; k < chain.link(link).collisions.size(); ++k) {
      BodySpec body;
      body.name = fmt::format("{}/collision_{}", chain.link_name(link), k);
      body.link = link;
      body.inflate_m = inflate_m;
      body.from_robot = entry;
      body.mark = ctx.diag.mark(from.mark(), from.path);
      if (!names_out.insert(body.name).second) {
        report(ctx.diag, from,
               fmt::format("body name '{}' is used twice (names must be unique; a second "
                           "'from_robot' entry, or a body named like a robot link's)",
                           excerpt(body.name)));
        continue;
      }
      ++made;
      if (collision_body(ctx, from, chain, link, k, body)) bodies.push_back(std::move(body));
    }
  }
  if (made == 0) {
    report(ctx.diag, from,
           exclude.empty()
               ? std::string("the URDF has no <collision> element on any link")
               : std::string("the URDF has no <collision> element on the links not excluded"));
  }
}

}  // namespace wiresim::job_detail
