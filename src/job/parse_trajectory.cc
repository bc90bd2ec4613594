// The `trajectory:` block: joint waypoints (inline or CSV) and the solution-step grid.
#include <algorithm>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "job/sections.h"
#include "robot/csv_waypoints.h"

namespace wiresim::job_detail {
namespace {

// SI factor of each joint's value: angle unit for revolute joints, length unit for prismatic.
Eigen::VectorXd joint_scales(const Context& ctx, const RobotSpec& robot) {
  Eigen::VectorXd s(static_cast<Eigen::Index>(robot.joints.size()));
  for (std::size_t i = 0; i < robot.joints.size(); ++i) {
    s[static_cast<Eigen::Index>(i)] =
        robot.joints[i].type == JointType::kRevolute ? ctx.units.angle : ctx.units.length;
  }
  return s;
}

std::vector<Waypoint> parse_inline_waypoints(Context& ctx, const Value& value,
                                             const RobotSpec* robot) {
  std::vector<Waypoint> out;
  const std::vector<Value> rows = items(ctx.diag, value);
  if (value.node.IsSequence() && rows.empty())
    report(ctx.diag, value, "needs at least one waypoint");
  std::optional<double> previous_time;
  for (const Value& row : rows) {
    const MapReader map(ctx.diag, row, {"time", "joints"});
    if (!map.is_map()) continue;
    const auto time_value = map.require("time");
    const auto joints_value = map.require("joints");
    std::optional<double> time;
    if (time_value) time = read_number(ctx.diag, *time_value);
    if (time && previous_time && !(*time > *previous_time)) {
      report(ctx.diag, *time_value,
             fmt::format("time {} is not after the previous waypoint's {} (times must increase "
                         "strictly)",
                         time_value->node.Scalar(), *previous_time));
    }
    if (time) previous_time = *time;
    if (!time || !joints_value) continue;
    std::optional<Eigen::VectorXd> q;
    if (robot != nullptr) {
      const int n = static_cast<int>(robot->joints.size());
      if (joints_value->node.IsSequence() &&
          joints_value->node.size() != static_cast<std::size_t>(n)) {
        report(ctx.diag, *joints_value,
               fmt::format("has {} joint values, but the robot has {} joints",
                           joints_value->node.size(), n));
        continue;
      }
      q = read_numbers(ctx.diag, *joints_value, n);
      if (q) *q = q->cwiseProduct(joint_scales(ctx, *robot));
    } else {
      // Robot broken: still check the values are numbers, but the count cannot be checked.
      for (const Value& x : items(ctx.diag, *joints_value)) (void)read_number(ctx.diag, x);
    }
    if (q) out.push_back(Waypoint{*time, *q});
  }
  return out;
}

std::vector<Waypoint> read_csv_waypoints(Context& ctx, const Value& value, const RobotSpec* robot) {
  const auto file = read_string(ctx.diag, value);
  if (!file) return {};
  WaypointTable table;
  try {
    table = read_waypoints_csv(ctx.resolve(*file));
  } catch (const std::exception& e) {
    report(ctx.diag, value, fmt::format("cannot use waypoint file '{}': {}", *file, e.what()));
    return {};
  }
  if (robot == nullptr) return {};
  const Eigen::Index n = static_cast<Eigen::Index>(robot->joints.size());
  if (table.waypoints.front().q.size() != n) {
    report(ctx.diag, value,
           fmt::format("waypoint file '{}' has {} joint columns, but the robot has {} joints",
                       *file, table.waypoints.front().q.size(), n));
    return {};
  }
  const Eigen::VectorXd scale = joint_scales(ctx, *robot);
  for (Waypoint& w : table.waypoints) w.q = w.q.cwiseProduct(scale);
  return std::move(table.waypoints);
}

}  // namespace

ParsedTrajectory parse_trajectory(Context& ctx, const std::optional<Value>& value,
                                  const RobotSpec* robot, bool robot_present) {
  ParsedTrajectory out;
  if (!value) return out;
  out.given = true;
  out.block = value;
  const MapReader map(ctx.diag, *value,
                      {"interpolation", "waypoints", "csv", "steps", "step_size",
                       "max_joint_increment", "duration"});
  if (!map.is_map()) return out;
  const std::size_t before = ctx.diag.count();
  TrajectorySpec& spec = out.spec;

  if (robot_present) {
    if (const auto v = map.get("interpolation")) {
      if (const auto word = read_choice(ctx.diag, *v, {"stop", "spline"})) {
        spec.interpolation = *word == "spline" ? Interpolation::kSpline : Interpolation::kStop;
      }
    }
    const auto source = map.one_of({"waypoints", "csv"}, true);
    if (source == "waypoints") {
      spec.waypoints = parse_inline_waypoints(ctx, *map.get("waypoints"), robot);
    } else if (source == "csv") {
      spec.waypoints = read_csv_waypoints(ctx, *map.get("csv"), robot);
    }
    if (const auto inc =
            positive_number(ctx.diag, map.get("max_joint_increment"), ctx.units.angle)) {
      spec.max_joint_increment_rad = *inc;
    }
    if (const auto v = map.get("duration")) {
      report(ctx.diag, *v,
             "a robot job's duration is given by its waypoint times; remove 'duration'");
    }
  } else {
    for (std::string_view key : {"interpolation", "waypoints", "csv", "max_joint_increment"}) {
      if (const auto v = map.get(key)) {
        report(ctx.diag, *v, fmt::format("'{}' needs a robot, and this job has none", key));
      }
    }
    out.duration = map.get("duration");
  }

  const auto grid = map.one_of({"steps", "step_size"}, true);
  if (grid == "steps") {
    if (const auto n = int_in_range(ctx.diag, map.get("steps"), 1, 1'000'000)) spec.step_count = *n;
  } else if (grid == "step_size") {
    if (const auto h = positive_number(ctx.diag, map.get("step_size"))) spec.step_size_s = *h;
  }
  out.ok = ctx.diag.count() == before;
  return out;
}

void finish_motion(Context& ctx, ParsedTrajectory& trajectory, bool robot_present,
                   const std::vector<CableSpec>& cables, bool cables_ok, const Value& root) {
  if (robot_present) {
    if (!trajectory.given) {
      report(ctx.diag, root.child("trajectory", YAML::Node(), root.mark()),
             "missing required key 'trajectory': a job with a robot needs its joint waypoints");
    }
    return;
  }
  if (!cables_ok) return;
  // Without a robot, motion comes only from attachments moving along their paths.
  double path_end = -std::numeric_limits<double>::infinity();
  for (const CableSpec& c : cables) {
    for (const AttachmentSpec& a : c.attachments) {
      if (!a.path.empty()) path_end = std::max(path_end, a.path.back().time_s);
    }
  }
  const bool has_paths = path_end > -std::numeric_limits<double>::infinity();
  if (!trajectory.given) {
    if (has_paths) {
      report(ctx.diag, root.child("trajectory", YAML::Node(), root.mark()),
             "missing key 'trajectory': attachments move along paths, so give trajectory.steps or "
             "trajectory.step_size");
    }
    return;
  }
  if (trajectory.duration) {
    if (const auto d = positive_number(ctx.diag, trajectory.duration)) {
      trajectory.spec.duration_s = *d;
    }
  } else if (has_paths) {
    trajectory.spec.duration_s = path_end;
  } else if (trajectory.block) {
    report(ctx.diag, *trajectory.block,
           "give 'duration': this job has no robot and no attachment paths, so nothing sets the "
           "length of the motion");
  }
}

}  // namespace wiresim::job_detail
