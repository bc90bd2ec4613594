// The `robot:` block: a modified-DH table (base and tool transforms, joint rows) or a URDF file
// (job/parse_urdf_robot.cc), the robot's kinematics either way (job-format.md).
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "contact/untrusted_file.h"
#include "job/sections.h"

namespace wiresim::job_detail {
namespace {

// One DH row; link_value receives the row's `link` (the name of the frame it moves), if given.
std::optional<DhJoint> parse_joint(Context& ctx, const Value& value, std::size_t index,
                                   std::optional<Value>& link_value) {
  const MapReader map(ctx.diag, value,
                      {"name", "link", "type", "a", "alpha", "d", "theta", "sign", "offset",
                       "limits", "max_speed"});
  if (!map.is_map()) return std::nullopt;
  link_value = map.get("link");
  const std::size_t before = ctx.diag.count();
  DhJoint j;
  j.name = fmt::format("J{}", index + 1);
  if (const auto v = map.get("name")) {
    if (const auto s = read_string(ctx.diag, *v)) j.name = *s;
  }
  if (const auto v = map.get("type")) {
    if (const auto t = read_choice(ctx.diag, *v, {"revolute", "prismatic"})) {
      j.type = *t == "prismatic" ? JointType::kPrismatic : JointType::kRevolute;
    }
  }
  const bool revolute = j.type == JointType::kRevolute;
  // The joint's own variable is in angle units for a revolute joint, length units otherwise.
  const Quantity q_unit = ctx.units.joint_value(revolute);
  const auto number = [&](std::string_view key, const Quantity& quantity, double& out) {
    if (const auto v = map.get(key)) {
      if (const auto x = read_quantity(ctx.diag, *v, quantity)) out = *x;
    }
  };
  number("a", ctx.units.coordinate(), j.a_prev);
  number("alpha", ctx.units.angles(), j.alpha_prev);
  // The driven parameter comes from q and offset; a constant for it here would be a second
  // offset (DhChain rejects that), so the key is not accepted at all.
  const std::string_view driven = revolute ? "theta" : "d";
  if (const auto v = map.get(driven)) {
    report(ctx.diag, *v,
           fmt::format("a {} joint drives '{}'; put its constant part in 'offset'",
                       revolute ? "revolute" : "prismatic", driven));
  }
  if (revolute) {
    number("d", ctx.units.coordinate(), j.d);
  } else {
    number("theta", ctx.units.angles(), j.theta);
  }
  number("offset", q_unit, j.offset);
  if (const auto v = map.get("sign")) {
    if (const auto s = read_number(ctx.diag, *v)) {
      if (*s == 1.0 || *s == -1.0) {
        j.sign = *s;
      } else {
        report(ctx.diag, *v, "must be 1 or -1, got " + as_written(*v));
      }
    }
  }
  if (const auto v = map.get("limits")) {
    if (const auto lim = read_numbers(ctx.diag, *v, 2, q_unit)) {
      if ((*lim)[0] > (*lim)[1]) {
        report(ctx.diag, *v,
               fmt::format("lower limit {} is above upper limit {}",
                           as_written(v->item(0, v->node[0])), as_written(v->item(1, v->node[1]))));
      } else {
        j.lower = (*lim)[0];
        j.upper = (*lim)[1];
      }
    }
  }
  if (const auto speed =
          positive_number(ctx.diag, map.get("max_speed"), ctx.units.joint_speed(revolute))) {
    j.max_speed = *speed;
  }
  if (ctx.diag.count() != before) return std::nullopt;
  return j;
}

// The link frame names of a DH robot: base, then per row its `link` or link_<i> (the names of
// the same bodies in the usual URDFs, e.g. configs/robots/kuka_kr210r2700extra). Reports a
// name that is not text, is 'world' or is used twice.
std::vector<std::string> dh_link_names(Context& ctx, const std::vector<Value>& rows,
                                       const std::vector<std::optional<Value>>& links) {
  std::vector<std::string> names{"base"};
  std::set<std::string> used{"base"};
  for (std::size_t i = 0; i < links.size(); ++i) {
    std::string name = fmt::format("link_{}", i + 1);
    const Value& where = links[i] ? *links[i] : rows[i];
    if (links[i]) {
      if (const auto s = read_string(ctx.diag, *links[i])) {
        name = *s;
        if (name == "world") {
          report(ctx.diag, where, "'world' is the world frame; name the link otherwise");
        }
      }
    }
    if (!used.insert(name).second) {
      report(ctx.diag, where, fmt::format("link name '{}' is used twice", excerpt(name)));
    }
    names.push_back(std::move(name));
  }
  return names;
}

std::optional<RobotSpec> parse_dh_robot(Context& ctx, const MapReader& map, const Value& value) {
  const std::size_t before = ctx.diag.count();
  RobotSpec robot;
  for (std::string_view key : {"base_link", "tip_link", "hold"}) {
    if (const auto v = map.get(key)) {
      report(ctx.diag, *v,
             fmt::format("'{}' belongs to a URDF robot ('urdf: FILE'); a DH robot has none", key));
    }
  }
  if (const auto v = map.get("base")) {
    if (const auto X = parse_pose(ctx.diag, *v, ctx.units)) robot.X_W0 = *X;
  }
  if (const auto v = map.get("tool")) {
    if (const auto X = parse_pose(ctx.diag, *v, ctx.units)) robot.X_NT = *X;
  }
  const auto joints = map.require("joints");
  std::vector<std::optional<Value>> link_values;  // per row
  std::vector<Value> rows;
  if (joints) {
    rows = items(ctx.diag, *joints);
    if (joints->node.IsSequence() && rows.empty()) {
      report(ctx.diag, *joints, "a robot needs at least one joint");
    }
    if (rows.size() > static_cast<std::size_t>(bounds::kMaxJoints)) {
      report(ctx.diag, *joints,
             fmt::format("a robot may have at most {} joints, got {}", bounds::kMaxJoints,
                         rows.size()));
      return std::nullopt;
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::optional<DhJoint> j = parse_joint(ctx, rows[i], i, link_values.emplace_back());
      if (!j) continue;
      if (!names.insert(j->name).second) {
        report(ctx.diag, member_or_self(rows[i], "name"),
               fmt::format("joint name '{}' is used twice", excerpt(j->name)));
      }
      robot.dh_joints.push_back(std::move(*j));
    }
  }
  std::vector<std::string> link_names = dh_link_names(ctx, rows, link_values);
  if (ctx.diag.count() != before) return std::nullopt;
  try {
    // The chain's own checks (rigid transforms, finite parameters) as a last line of defence.
    robot.kinematics = std::make_shared<const DhChain>(robot.dh_joints, robot.X_W0, robot.X_NT,
                                                       std::move(link_names));
  } catch (const std::invalid_argument& e) {
    report(ctx.diag, value, e.what());
    return std::nullopt;
  }
  return robot;
}

}  // namespace

std::optional<RobotSpec> parse_robot(Context& ctx, const Value& value) {
  const MapReader map(ctx.diag, value,
                      {"urdf", "base_link", "tip_link", "joints", "hold", "base", "tool"});
  if (!map.is_map()) return std::nullopt;
  if (const auto urdf = map.get("urdf")) return parse_urdf_robot(ctx, map, *urdf);
  return parse_dh_robot(ctx, map, value);
}

}  // namespace wiresim::job_detail
