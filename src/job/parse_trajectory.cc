// The `trajectory:` block: joint waypoints (inline or CSV) and the solution-step grid.
#include <algorithm>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "contact/untrusted_file.h"
#include "job/planned_motion.h"
#include "job/sections.h"
#include "robot/closest_name.h"
#include "robot/csv_waypoints.h"

namespace wiresim::job_detail {
namespace {

// How many problems in a CSV file are reported before the rest of it is left unchecked: a file
// of a million rows written in the wrong unit is one mistake.
constexpr int kMaxCsvProblems = 10;

bool revolute(const RobotSpec& robot, std::size_t j) {
  return robot.kinematics->joint_info(static_cast<int>(j)).type == JointType::kRevolute;
}

int joint_count(const RobotSpec& robot) {
  return robot.kinematics->num_joints();
}

// "A1, A2, A3": the driven joints in the order of the waypoint values.
std::string joint_list(const RobotSpec& robot) {
  std::string out;
  for (const JointInfo& j : robot.kinematics->joint_infos()) {
    out += (out.empty() ? "" : ", ") + excerpt(j.name);
  }
  return out;
}

// Times increase strictly and by at least bounds::kMinTimeStep_s: a waypoint a subnormal or
// rounding-noise step after the previous one makes an infinite speed.
std::optional<std::string> spacing_problem(std::string_view written, double time, double previous) {
  if (!(time > previous)) {
    return fmt::format(
        "time {} is not after the previous waypoint's {} (times must increase "
        "strictly)",
        written, previous);
  }
  if (time - previous < bounds::kMinTimeStep_s) {
    return fmt::format(
        "time {} is only {:.3g} s after the previous waypoint's {}: waypoints must "
        "be at least {:g} s apart",
        written, time - previous, previous, bounds::kMinTimeStep_s);
  }
  return std::nullopt;
}

std::vector<Waypoint> parse_inline_waypoints(Context& ctx, const Value& value,
                                             const RobotSpec* robot, WaypointOrigin& origin) {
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
    if (time_value) time = read_quantity(ctx.diag, *time_value, bounds::kTime);
    if (time && previous_time) {
      if (const auto problem = spacing_problem(as_written(*time_value), *time, *previous_time)) {
        report(ctx.diag, *time_value, *problem);
      }
    }
    if (time) previous_time = *time;
    if (!time || !joints_value) continue;
    std::optional<Eigen::VectorXd> q;
    if (robot != nullptr) {
      const int n = joint_count(*robot);
      if (joints_value->node.IsSequence() &&
          joints_value->node.size() != static_cast<std::size_t>(n)) {
        report(ctx.diag, *joints_value,
               fmt::format("has {} joint values, but the robot has {} joints ({})",
                           joints_value->node.size(), n, joint_list(*robot)));
        continue;
      }
      const std::vector<Value> values = items(ctx.diag, *joints_value);
      if (values.size() != static_cast<std::size_t>(n)) continue;
      q = Eigen::VectorXd(n);
      for (std::size_t j = 0; j < values.size(); ++j) {
        const auto x =
            read_quantity(ctx.diag, values[j], ctx.units.joint_value(revolute(*robot, j)));
        if (x) {
          (*q)[static_cast<Eigen::Index>(j)] = *x;
        } else {
          q.reset();
          break;
        }
      }
    } else {
      // Robot broken: still check the values are numbers, but the count cannot be checked.
      for (const Value& x : items(ctx.diag, *joints_value)) (void)read_number(ctx.diag, x);
    }
    if (q) {
      out.push_back(Waypoint{*time, *q});
      origin.rows.push_back(row);
    }
  }
  return out;
}

// A header that names the robot's joints orders the columns: they are matched by name and the
// values (and their positions, for messages) put into joint order. A header naming none of the
// joints (e.g. q1, q2, ...) leaves the columns in joint order; one naming some of them, or a
// joint twice, is reported at the `csv` key with the header's line and column.
bool match_csv_header(Context& ctx, const Value& value, const std::string& file,
                      const RobotSpec& robot, WaypointTable& table) {
  if (table.joint_names.empty()) return true;
  const Kinematics& k = *robot.kinematics;
  const std::size_t n = table.joint_names.size();
  std::vector<int> joint_of(n, -1);  // header column -> joint
  std::size_t named = 0;
  for (std::size_t c = 0; c < n; ++c) {
    if (const auto j = k.find_joint(table.joint_names[c])) {
      joint_of[c] = *j;
      ++named;
    }
  }
  if (named == 0) return true;
  std::vector<std::string> joint_names;
  for (const JointInfo& j : k.joint_infos()) joint_names.push_back(j.name);
  std::vector<int> column_of(n, -1);  // joint -> header column
  for (std::size_t c = 0; c < n; ++c) {
    const auto at =
        fmt::format("{}:{}:{}: ", excerpt(file), table.header_line, table.header_columns[c]);
    if (joint_of[c] < 0) {
      report(ctx.diag, value,
             fmt::format("{}header column '{}' is no joint of the robot{}; a header names every "
                         "joint or none",
                         at, excerpt(table.joint_names[c]),
                         did_you_mean(table.joint_names[c], joint_names)));
      return false;
    }
    int& column = column_of[static_cast<std::size_t>(joint_of[c])];
    if (column >= 0) {
      report(ctx.diag, value,
             fmt::format("{}joint '{}' is named twice in the header", at,
                         excerpt(table.joint_names[c])));
      return false;
    }
    column = static_cast<int>(c);
  }
  const std::size_t fields = n + 1;
  for (std::size_t w = 0; w < table.waypoints.size(); ++w) {
    const Eigen::VectorXd q = table.waypoints[w].q;
    const std::vector<int> columns(table.columns.begin() + static_cast<long>(w * fields),
                                   table.columns.begin() + static_cast<long>((w + 1) * fields));
    for (std::size_t j = 0; j < n; ++j) {
      const auto c = static_cast<std::size_t>(column_of[j]);
      table.waypoints[w].q[static_cast<Eigen::Index>(j)] = q[static_cast<Eigen::Index>(c)];
      table.columns[w * fields + 1 + j] = columns[1 + c];
    }
  }
  return true;
}

std::vector<Waypoint> read_csv_waypoints(Context& ctx, const Value& value, const RobotSpec* robot,
                                         WaypointOrigin& origin) {
  const auto file = read_string(ctx.diag, value);
  if (!file) return {};
  const auto path = ctx.input_file(value, *file, "waypoint file");
  if (!path) return {};
  WaypointTable table;
  try {
    // Read here rather than by read_waypoints_csv: the message names the file as the job does.
    const CsvLimits limits;
    table = parse_waypoints_csv(read_regular_file(*path, limits.max_bytes), path->string(), limits);
  } catch (const std::exception& e) {
    report(ctx.diag, value,
           fmt::format("cannot use waypoint file '{}': {}", excerpt(*file), e.what()));
    return {};
  }
  if (robot == nullptr) return {};
  const Eigen::Index n = joint_count(*robot);
  if (table.waypoints.front().q.size() != n) {
    report(ctx.diag, value,
           fmt::format("waypoint file '{}' has {} joint columns, but the robot has {} joints",
                       excerpt(*file), table.waypoints.front().q.size(), n));
    return {};
  }
  if (!match_csv_header(ctx, value, *file, *robot, table)) return {};
  origin.csv = value;
  origin.csv_file = *file;
  origin.csv_lines = std::move(table.lines);
  origin.csv_columns = std::move(table.columns);
  // The reader returns the numbers as written; here they get their units and bounds.
  int problems = 0;
  const auto problem_at = [&](std::size_t k, int field, const std::string& message) {
    report_at_waypoint(ctx, origin, k, field, message);
    return ++problems >= kMaxCsvProblems;
  };
  std::vector<Quantity> quantities;
  for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j) {
    quantities.push_back(ctx.units.joint_value(revolute(*robot, j)));
  }
  for (std::size_t k = 0; k < table.waypoints.size(); ++k) {
    Waypoint& w = table.waypoints[k];
    const std::string written_time = fmt::format("{}", w.time);
    std::optional<std::string> problem = quantity_problem(w.time, written_time, bounds::kTime);
    if (!problem && k > 0)
      problem = spacing_problem(written_time, w.time, table.waypoints[k - 1].time);
    if (problem && problem_at(k, 0, *problem)) break;
    bool stop = false;
    for (Eigen::Index j = 0; j < n && !stop; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      if (const auto bad = quantity_problem(w.q[j], fmt::format("{}", w.q[j]), quantities[ju])) {
        stop = problem_at(
            k, static_cast<int>(j) + 1,
            fmt::format("joint '{}': {}",
                        excerpt(robot->kinematics->joint_info(static_cast<int>(j)).name), *bad));
      }
      w.q[j] *= quantities[ju].si_per_unit;
    }
    if (stop) break;
  }
  if (problems >= kMaxCsvProblems) {
    report(ctx.diag, value,
           fmt::format("waypoint file '{}': the rest of the file is not checked after {} problems",
                       excerpt(*file), problems));
  }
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
      spec.waypoints = parse_inline_waypoints(ctx, *map.get("waypoints"), robot, out.origin);
    } else if (source == "csv") {
      spec.waypoints = read_csv_waypoints(ctx, *map.get("csv"), robot, out.origin);
    }
    out.increment = map.get("max_joint_increment");
    if (const auto inc = positive_number(ctx.diag, out.increment, ctx.units.angle_step())) {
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
  if (grid) out.grid = map.get(*grid);
  if (grid == "steps") {
    if (const auto n = int_in_range(ctx.diag, out.grid, 1, kMaxMotionSteps)) spec.step_count = *n;
  } else if (grid == "step_size") {
    if (const auto h = positive_number(ctx.diag, out.grid, bounds::kTimeStep))
      spec.step_size_s = *h;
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
    if (const auto d = positive_number(ctx.diag, trajectory.duration, bounds::kTimeStep)) {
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

void report_at_waypoint(Context& ctx, const WaypointOrigin& origin, std::size_t k, int field,
                        const std::string& message, bool as_warning) {
  const auto emit = [&](const Value& where, const std::string& text) {
    if (as_warning) {
      ctx.diag.warning(where.mark(), where.path, text);
    } else {
      report(ctx.diag, where, text);
    }
  };
  if (origin.csv) {
    const std::size_t fields =
        origin.csv_lines.empty() ? 1 : origin.csv_columns.size() / origin.csv_lines.size();
    emit(*origin.csv,
         fmt::format("{}:{}:{}: {}", excerpt(origin.csv_file), origin.csv_lines[k],
                     origin.csv_columns[k * fields + static_cast<std::size_t>(field)], message));
    return;
  }
  const Value& row = origin.rows[k];
  if (field == 0) {
    emit(member_or_self(row, "time"), message);
    return;
  }
  const Value joints = member_or_self(row, "joints");
  const auto j = static_cast<std::size_t>(field - 1);
  if (joints.node.IsSequence() && j < joints.node.size()) {
    emit(joints.item(j, joints.node[j]), message);
  } else {
    emit(joints, message);
  }
}

}  // namespace wiresim::job_detail
