// The `robot:` block of a URDF robot: the file, the serial chain from base_link to tip_link, the
// driven joints in waypoint order and the values of the others (job-format.md, "URDF robots").
#include <memory>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "contact/untrusted_file.h"
#include "job/sections.h"
#include "robot/closest_name.h"
#include "robot/urdf_chain.h"
#include "robot/urdf_error.h"
#include "robot/urdf_reader.h"

namespace wiresim::job_detail {
namespace {

// "FILE:LINE:COLUMN: KEY.PATH: message" of an error in the URDF, the file named as the job
// names it (a user's path, not the machine's canonical one).
std::string urdf_problem(const UrdfError& e, const std::string& file_as_written) {
  std::string where = excerpt(file_as_written);
  if (e.line() > 0) where += fmt::format(":{}:{}", e.line(), e.column());
  if (!e.key_path().empty()) where += ": " + e.key_path();
  return where + ": " + e.message();
}

// The job's side of a URDF robot: the keys as written, for reports at them.
struct UrdfRequest {
  UrdfChainOptions options;
  std::optional<Value> base;
  std::optional<Value> base_link;
  std::optional<Value> tip_link;
  std::vector<Value> joints;                      // joints[i]
  std::vector<std::pair<HeldJoint, Value>> hold;  // hold.<name>
};

std::optional<std::string> read_link_name(Context& ctx, const std::optional<Value>& v) {
  if (!v) return std::string();
  return read_string(ctx.diag, *v);
}

// The keys that need nothing from the file: base pose, base and tip links, driven joints.
UrdfRequest read_request(Context& ctx, const MapReader& map) {
  UrdfRequest r;
  r.base = map.get("base");
  if (r.base) {
    if (const auto X = parse_pose(ctx.diag, *r.base, ctx.units)) r.options.X_WB = *X;
  }
  if (const auto v = map.get("tool")) {
    report(ctx.diag, *v,
           "a URDF robot's tool frames are its links (name one with 'link:'); remove 'tool'");
  }
  r.base_link = map.get("base_link");
  r.tip_link = map.get("tip_link");
  if (const auto s = read_link_name(ctx, r.base_link)) r.options.base_link = *s;
  if (const auto s = read_link_name(ctx, r.tip_link)) r.options.tip_link = *s;
  if (const auto v = map.get("joints")) {
    r.joints = items(ctx.diag, *v);
    if (v->node.IsSequence() && r.joints.empty()) {
      report(ctx.diag, *v,
             "list the driven joints by name, or leave 'joints' out to drive every movable "
             "joint of the chain");
    }
    if (r.joints.size() > static_cast<std::size_t>(bounds::kMaxJoints)) {
      report(ctx.diag, *v,
             fmt::format("a robot may have at most {} joints, got {}", bounds::kMaxJoints,
                         r.joints.size()));
      r.joints.clear();
    }
    for (const Value& j : r.joints) {
      if (const auto s = read_string(ctx.diag, j)) r.options.joints.push_back(*s);
    }
  }
  return r;
}

// hold: {joint: value}; each value in the unit of its joint's type, so after the file is read.
void read_hold(Context& ctx, const MapReader& map, const UrdfModel& model, UrdfRequest& r) {
  const auto v = map.get("hold");
  if (!v) return;
  if (!v->node.IsMap()) {
    report_expected(ctx.diag, *v, "a mapping of joint names to joint values");
    return;
  }
  std::vector<std::string> joint_names;
  for (const UrdfJoint& j : model.joints) joint_names.push_back(j.name);
  for (const auto& entry : v->node) {
    const std::string name = entry.first.Scalar();
    const Value value = v->child(name, entry.second, entry.first.Mark());
    const std::optional<int> joint = model.find_joint(name);
    if (!joint) {
      report(ctx.diag, value,
             fmt::format("no joint '{}' in the URDF{}", excerpt(name),
                         did_you_mean(name, joint_names)));
      continue;
    }
    const bool revolute =
        model.joints[static_cast<std::size_t>(*joint)].type != UrdfJointType::kPrismatic;
    const UrdfJoint& urdf_joint = model.joints[static_cast<std::size_t>(*joint)];
    const auto x = read_quantity(ctx.diag, value, ctx.units.joint_value(revolute));
    if (x && (*x < urdf_joint.lower || *x > urdf_joint.upper)) {
      // Here rather than in UrdfChain: the message speaks the job's units.
      const auto in_units = [&](double q) {
        return revolute ? fmt::format("{:.6g} {}", q / ctx.units.angle, ctx.units.angle_name)
                        : ctx.units.format_length(q);
      };
      report(ctx.diag, value,
             fmt::format("{} lies outside the limits of joint '{}', [{}, {}]", in_units(*x),
                         excerpt(name), in_units(urdf_joint.lower), in_units(urdf_joint.upper)));
    } else if (x) {
      r.options.hold[name] = *x;
      r.hold.emplace_back(
          HeldJoint{name, revolute ? JointType::kRevolute : JointType::kPrismatic, *x}, value);
    }
  }
}

// Where the job asked for what UrdfChain refused: the key its option() names.
Value option_value(const UrdfRequest& r, const Value& urdf_value, const std::string& option) {
  if (option == "base_link" && r.base_link) return *r.base_link;
  if (option == "tip_link" && r.tip_link) return *r.tip_link;
  if (option == "X_WB" && r.base) return *r.base;
  if (option.starts_with("joints[")) {
    const std::size_t i = std::stoul(option.substr(7));
    if (i < r.joints.size()) return r.joints[i];
  }
  if (option.starts_with("hold.")) {
    for (const auto& [held, value] : r.hold) {
      if (option.substr(5) == held.name) return value;
    }
  }
  return urdf_value;
}

}  // namespace

std::optional<RobotSpec> parse_urdf_robot(Context& ctx, const MapReader& map,
                                          const Value& urdf_value) {
  const std::size_t before = ctx.diag.count();
  UrdfRequest request = read_request(ctx, map);
  const auto file = read_string(ctx.diag, urdf_value);
  if (!file) return std::nullopt;
  const auto path = ctx.input_file(urdf_value, *file, "URDF file");
  if (!path) return std::nullopt;
  std::optional<UrdfModel> model;
  try {
    model = read_urdf(*path);
  } catch (const UrdfError& e) {
    report(ctx.diag, urdf_value,
           fmt::format("cannot use URDF file '{}': {}", excerpt(*file), urdf_problem(e, *file)));
    return std::nullopt;
  }
  // UrdfChain's messages name the file: as the job names it, not the machine's canonical path.
  model->file = *file;
  read_hold(ctx, map, *model, request);
  if (ctx.diag.count() != before) return std::nullopt;
  RobotSpec robot;
  robot.X_W0 = request.options.X_WB;
  std::shared_ptr<const UrdfChain> chain;
  try {
    chain = std::make_shared<const UrdfChain>(std::move(*model), request.options);
  } catch (const UrdfOptionError& e) {
    report(ctx.diag, option_value(request, urdf_value, e.option()), e.message());
    return std::nullopt;
  } catch (const std::invalid_argument& e) {
    report(ctx.diag, urdf_value, fmt::format("URDF file '{}': {}", excerpt(*file), e.what()));
    return std::nullopt;
  }
  UrdfRobotSpec urdf;
  urdf.file = *path;
  urdf.base_link = chain->link_name(0);
  urdf.tip_link = chain->link_name(chain->tip_link());
  for (const JointInfo& j : chain->joint_infos()) urdf.joints.push_back(j.name);
  for (const auto& held : request.hold) urdf.hold.push_back(held.first);
  urdf.chain = chain;
  robot.urdf = std::move(urdf);
  robot.kinematics = std::move(chain);
  return robot;
}

}  // namespace wiresim::job_detail
