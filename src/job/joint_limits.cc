// The robot's own joint limits against the planned trajectory: warnings, since a job may study
// a motion a controller would refuse, but the user should know it would.
#include <algorithm>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "contact/untrusted_file.h"
#include "job/sections.h"

namespace wiresim::job_detail {
namespace {

// The waypoint that ends the segment holding time t (the first waypoint for t at the start).
std::size_t waypoint_ending_at(const std::vector<Waypoint>& waypoints, double t) {
  const auto it = std::lower_bound(waypoints.begin(), waypoints.end(), t,
                                   [](const Waypoint& w, double time) { return w.time < time; });
  return it == waypoints.end() ? waypoints.size() - 1
                               : static_cast<std::size_t>(it - waypoints.begin());
}

}  // namespace

void warn_joint_limits(Context& ctx, const Job& job, const WaypointOrigin& origin,
                       const Trajectory& trajectory) {
  const Kinematics& robot = *job.robot->kinematics;
  std::vector<LimitViolation> violations =
      trajectory.check_position_limits(robot.lower_limits(), robot.upper_limits());
  const std::vector<LimitViolation> speeds = trajectory.check_speed_limits(robot.speed_limits());
  violations.insert(violations.end(), speeds.begin(), speeds.end());
  // One warning per joint and kind: the first time it happens.
  std::set<std::pair<int, LimitViolation::Kind>> warned;
  for (const LimitViolation& v : violations) {
    if (!warned.emplace(v.joint, v.kind).second) continue;
    const JointInfo& joint = robot.joint_info(v.joint);
    const bool revolute = joint.type == JointType::kRevolute;
    const auto value = [&](double x) {
      return revolute ? fmt::format("{:.4g} {}", x / ctx.units.angle, ctx.units.angle_name)
                      : ctx.units.format_length(x);
    };
    const std::string message =
        v.kind == LimitViolation::Kind::kSpeed
            ? fmt::format(
                  "joint '{}' moves at up to {}/s at t = {:.6g} s, faster than its "
                  "max_speed {}/s",
                  excerpt(joint.name), value(v.value), v.time, value(v.limit))
            : fmt::format("joint '{}' reaches {} at t = {:.6g} s, beyond its {} limit {}",
                          excerpt(joint.name), value(v.value), v.time,
                          v.kind == LimitViolation::Kind::kBelowLower ? "lower" : "upper",
                          value(v.limit));
    report_at_waypoint(ctx, origin, waypoint_ending_at(job.trajectory.waypoints, v.time),
                       v.joint + 1, message, true);
  }
}

}  // namespace wiresim::job_detail
