// The motion a job plans: its step times (shared with the run) and the checks the loader makes
// of it before anything is solved.
#include "job/planned_motion.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "contact/untrusted_file.h"
#include "job/sections.h"
#include "robot/slerp.h"
#include "robot/trajectory.h"

namespace wiresim {
namespace {

// The uniform grid of a job without a robot, as many steps as the trajectory asks for over the
// motion interval (0 when nothing moves). A double: an absurd step size must not overflow.
double world_grid_steps(const Job& job, const MotionInterval& interval) {
  const TrajectorySpec& t = job.trajectory;
  if (!(interval.end_s > interval.start_s)) return 0.0;
  if (t.step_count > 0) return t.step_count;
  if (t.step_size_s > 0.0) {
    return std::ceil((interval.end_s - interval.start_s) / t.step_size_s - 1e-9);
  }
  return 0.0;
}

StepPlan plan_with(const Job& job, const Trajectory* trajectory) {
  if (trajectory != nullptr) return plan_steps(*trajectory, step_plan_options(job.trajectory));
  const MotionInterval interval = motion_interval(job);
  const int steps = static_cast<int>(world_grid_steps(job, interval));
  StepPlan plan;
  plan.times.reserve(static_cast<std::size_t>(steps) + 1);
  plan.grid_index.reserve(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k) {
    plan.times.push_back(steps == 0
                             ? interval.start_s
                             : interval.start_s + (interval.end_s - interval.start_s) * k / steps);
    plan.grid_index.push_back(k);
  }
  return plan;
}

}  // namespace

StepPlanOptions step_plan_options(const TrajectorySpec& trajectory) {
  StepPlanOptions options;
  options.step_count = trajectory.step_count;
  options.step_size = trajectory.step_size_s;
  options.max_joint_increment = trajectory.max_joint_increment_rad;
  options.max_total_steps = kMaxMotionSteps;
  return options;
}

MotionInterval motion_interval(const Job& job) {
  MotionInterval interval;
  if (job.robot) {
    interval.start_s = job.trajectory.waypoints.front().time;
    interval.end_s = job.trajectory.waypoints.back().time;
    return interval;
  }
  interval.end_s = job.trajectory.duration_s;
  for (const CableSpec& cable : job.cables) {
    for (const AttachmentSpec& a : cable.attachments) {
      if (!a.path.empty()) interval.end_s = std::max(interval.end_s, a.path.back().time_s);
    }
  }
  return interval;
}

StepPlan plan_motion(const Job& job) {
  if (!job.robot) return plan_with(job, nullptr);
  const Trajectory trajectory(job.trajectory.waypoints, job.trajectory.interpolation);
  return plan_with(job, &trajectory);
}

PathPoint path_point(const std::vector<AttachmentKey>& path, double time_s) {
  PathPoint point;
  if (time_s <= path.front().time_s || path.size() == 1) {
    point.p_W = path.front().p_W;
    point.tangent_W = path.front().tangent_W;
    return point;
  }
  if (time_s >= path.back().time_s) {
    point.p_W = path.back().p_W;
    point.tangent_W = path.back().tangent_W;
    return point;
  }
  const auto next = std::upper_bound(path.begin(), path.end(), time_s,
                                     [](double t, const AttachmentKey& k) { return t < k.time_s; });
  const AttachmentKey& k1 = *next;
  const AttachmentKey& k0 = *(next - 1);
  const double tau = (time_s - k0.time_s) / (k1.time_s - k0.time_s);
  point.p_W = (1.0 - tau) * k0.p_W + tau * k1.p_W;
  if (k0.tangent_W && k1.tangent_W) point.tangent_W = slerp(*k0.tangent_W, *k1.tangent_W, tau);
  return point;
}

namespace job_detail {
namespace {

// Where a message about the run as a whole points: the value under key in the mapping under
// section of the root, or the section, or the root.
Value root_member(const Value& root, std::string_view section, std::string_view key) {
  const Value block = member_or_self(root, section);
  return block.path == root.path ? root : member_or_self(block, key);
}

// The value of `elements` of cable `index` (or the cable, or the cables list).
Value cable_elements(const Value& root, std::size_t index) {
  const Value cables = member_or_self(root, "cables");
  if (!cables.node.IsSequence() || index >= cables.node.size()) return cables;
  return member_or_self(cables.item(index, cables.node[index]), "elements");
}

// "J1 = 12.5 deg, J2 = 150 mm": a robot pose in the job's units.
std::string describe_pose(const Context& ctx, const Kinematics& robot, const Eigen::VectorXd& q) {
  std::string out;
  for (int j = 0; j < robot.num_joints(); ++j) {
    const JointInfo& joint = robot.joint_info(j);
    const double x = q[j];
    if (!out.empty()) out += ", ";
    out += joint.type == JointType::kRevolute
               ? fmt::format("{} = {:.4g} {}", excerpt(joint.name), x / ctx.units.angle,
                             ctx.units.angle_name)
               : fmt::format("{} = {}", excerpt(joint.name), ctx.units.format_length(x));
  }
  return out;
}

// The waypoint that ends the segment holding time t (the first waypoint for t at the start).
std::size_t waypoint_ending(const std::vector<Waypoint>& waypoints, double t) {
  const auto it = std::lower_bound(waypoints.begin(), waypoints.end(), t,
                                   [](const Waypoint& w, double time) { return w.time < time; });
  if (it == waypoints.end()) return waypoints.size() - 1;
  return static_cast<std::size_t>(it - waypoints.begin());
}

class PlannedMotionCheck {
 public:
  PlannedMotionCheck(Context& ctx, Job& job, const ParsedTrajectory& trajectory, const Value& root)
      : ctx_(ctx), job_(job), parsed_(trajectory), root_(root) {}

  void run() {
    long long nodes = 0;
    for (const CableSpec& cable : job_.cables) nodes += cable.elements + 1;
    nodes_ = nodes;
    const double bytes_per_step = static_cast<double>(nodes) * kResultBytesPerNodeStep;
    budget_steps_ = std::floor(kResultMemoryBudgetBytes / bytes_per_step);
    const SolverSpec& solver = job_.solver;
    fixed_steps_ = solver.init_steps + 2.0 * solver.weight_steps + 1.0;
    if (fixed_steps_ > budget_steps_) {
      report_fixed_steps();
      return;
    }
    motion_limit_ = std::min(static_cast<double>(kMaxMotionSteps), budget_steps_ - fixed_steps_);
    std::optional<Trajectory> trajectory;
    if (job_.robot) {
      trajectory.emplace(job_.trajectory.waypoints, job_.trajectory.interpolation);
      if (!check_joint_range(*trajectory) || !check_step_count(*trajectory)) return;
      warn_joint_limits(ctx_, job_, parsed_.origin, *trajectory);
    } else if (!check_world_step_count()) {
      return;
    }
    check_poses(plan_with(job_, trajectory ? &*trajectory : nullptr), trajectory);
  }

 private:
  [[nodiscard]] std::string budget_message(double motion_steps) const {
    const double recorded = fixed_steps_ + motion_steps;
    return fmt::format(
        "the run would keep {:.0f} steps ({} init, {} weight and contact ramp, {:.0f} motion, "
        "the start) of {} cable nodes in memory, about {:.3g} GiB of results, more than the "
        "{:.0f} GiB a run may take ({:.0f} KiB per node and step; docs/job-format.md, 'Memory "
        "budget'): use fewer steps or fewer elements",
        recorded, job_.solver.init_steps, 2 * job_.solver.weight_steps, motion_steps, nodes_,
        recorded * static_cast<double>(nodes_) * kResultBytesPerNodeStep / (1024.0 * 1024 * 1024),
        kResultMemoryBudgetBytes / (1024.0 * 1024 * 1024), kResultBytesPerNodeStep / 1024.0);
  }

  // Too many init and weight steps for the cable nodes: the larger of the two when written,
  // else the elements of the largest cable.
  void report_fixed_steps() {
    const bool init_larger = job_.solver.init_steps >= 2 * job_.solver.weight_steps;
    Value where = root_member(root_, "solver", init_larger ? "init_steps" : "weight_steps");
    if (where.path.empty() || where.path == "solver") {
      std::size_t largest = 0;
      for (std::size_t c = 1; c < job_.cables.size(); ++c) {
        if (job_.cables[c].elements > job_.cables[largest].elements) largest = c;
      }
      where = cable_elements(root_, largest);
    }
    report(ctx_.diag, where, budget_message(0.0));
  }

  // Where a message about the motion grid points: `steps` or `step_size`, else the trajectory.
  [[nodiscard]] Value grid_value() const {
    if (parsed_.grid) return *parsed_.grid;
    if (parsed_.block) return *parsed_.block;
    return root_;
  }

  void report_grid(double grid_steps) {
    if (grid_steps > kMaxMotionSteps) {
      report(ctx_.diag, grid_value(),
             fmt::format("this gives {:.6g} motion steps, more than the {} a plan may have",
                         grid_steps, kMaxMotionSteps));
    } else {
      report(ctx_.diag, grid_value(), budget_message(grid_steps));
    }
  }

  bool check_world_step_count() {
    const double steps = world_grid_steps(job_, motion_interval(job_));
    if (steps <= motion_limit_) return true;
    report_grid(steps);
    return false;
  }

  // A spline through unevenly timed waypoints can swing far past them between waypoints; the
  // joint values it reaches must stay within the bounds the waypoints themselves obey.
  bool check_joint_range(const Trajectory& trajectory) {
    const Kinematics& robot = *job_.robot->kinematics;
    const int n = robot.num_joints();
    Eigen::VectorXd bound(n);
    for (int j = 0; j < n; ++j) {
      bound[j] = robot.joint_info(j).type == JointType::kRevolute ? bounds::kMaxAngle_rad
                                                                  : bounds::kMaxCoordinate_m;
    }
    const std::vector<LimitViolation> violations = trajectory.check_position_limits(-bound, bound);
    if (violations.empty()) return true;
    for (const LimitViolation& v : violations) {
      const JointInfo& joint = robot.joint_info(v.joint);
      const bool revolute = joint.type == JointType::kRevolute;
      const std::size_t k = waypoint_ending(job_.trajectory.waypoints, v.time);
      const std::string reached =
          revolute ? fmt::format("{:.4g} {}", v.value / ctx_.units.angle, ctx_.units.angle_name)
                   : ctx_.units.format_length(v.value);
      report_at_waypoint(
          ctx_, parsed_.origin, k, v.joint + 1,
          fmt::format("the spline through the waypoints swings joint '{}' to {} at t = {:.6g} s, "
                      "beyond the bounds of a joint value: the waypoint times are too uneven for "
                      "'interpolation: spline' (use 'stop', or even out the times)",
                      excerpt(joint.name), reached, v.time));
      break;  // one is enough: the others follow from the same spline
    }
    return false;
  }

  bool check_step_count(const Trajectory& trajectory) {
    StepPlanOptions options = step_plan_options(job_.trajectory);
    options.max_total_steps = static_cast<int>(motion_limit_);
    const StepCount count = count_steps(trajectory, options);
    if (!count.exceeded) return true;
    if (count.grid_exceeded) {
      report_grid(grid_step_count(trajectory.end_time() - trajectory.start_time(), options));
      return false;
    }
    const JointInfo& joint = job_.robot->kinematics->joint_info(count.joint);
    const bool revolute = joint.type == JointType::kRevolute;
    const double unit = revolute ? ctx_.units.angle : ctx_.units.length;
    const std::string unit_name = revolute ? ctx_.units.angle_name : ctx_.units.length_name;
    const std::size_t k = waypoint_ending(job_.trajectory.waypoints,
                                          0.5 * (count.interval_start + count.interval_end));
    report_at_waypoint(
        ctx_, parsed_.origin, k, count.joint + 1,
        fmt::format("joint '{}' moves at up to {:.4g} {}/s between t = {:.6g} and {:.6g} s, so "
                    "steps of at most max_joint_increment ({:.4g} {}) need {:.4g} steps there: "
                    "the plan would have more than {:.0f} motion steps, {}; slow the motion "
                    "down or raise max_joint_increment",
                    excerpt(joint.name), count.peak_speed / unit, unit_name, count.interval_start,
                    count.interval_end, job_.trajectory.max_joint_increment_rad / ctx_.units.angle,
                    ctx_.units.angle_name, count.substeps, motion_limit_,
                    motion_limit_ >= kMaxMotionSteps ? "the most a plan may have"
                                                     : "beyond the memory budget of the results"));
    return false;
  }

  struct Stretch {
    double ratio = 0.0;
    double time_s = 0.0;
    Eigen::VectorXd q;
    double chord_m = 0.0;
    std::size_t from = 0;  // the attachment the span starts at
  };

  // Every planned step: the attachments where the robot and the paths put them (finite, and each
  // span's chord against its arc length) and the bodies (finite poses).
  void check_poses(const StepPlan& plan, const std::optional<Trajectory>& trajectory) {
    const Kinematics* chain = job_.robot ? job_.robot->kinematics.get() : nullptr;
    Eigen::VectorXd q;
    std::vector<Eigen::Isometry3d> X_WL;
    const auto frame = [&](int link) {
      return link == kWorldLink ? Eigen::Isometry3d::Identity()
                                : X_WL[static_cast<std::size_t>(link)];
    };
    std::vector<std::vector<Stretch>> worst(job_.cables.size());
    for (std::size_t c = 0; c < job_.cables.size(); ++c) {
      worst[c].resize(job_.cables[c].attachments.size());
    }
    std::vector<bool> reported_body(job_.bodies.size(), false);
    std::vector<Eigen::Vector3d> p_W;
    for (const double t : plan.times) {
      if (trajectory) {
        trajectory->position(t, q);
        chain->link_poses(q, X_WL);
      }
      // Poses of anything within the bounds are finite; this is the last line of defence.
      for (std::size_t b = 0; b < job_.bodies.size(); ++b) {
        const BodySpec& body = job_.bodies[b];
        if (!reported_body[b] && !(frame(body.link) * body.X_LB).matrix().allFinite()) {
          reported_body[b] = true;
          ctx_.diag.error(body.mark,
                          fmt::format("the body's pose at t = {:.6g} s is not finite", t));
        }
      }
      for (std::size_t c = 0; c < job_.cables.size(); ++c) {
        const CableSpec& cable = job_.cables[c];
        p_W.resize(cable.attachments.size());
        for (std::size_t i = 0; i < cable.attachments.size(); ++i) {
          const AttachmentSpec& a = cable.attachments[i];
          p_W[i] =
              a.path.empty() ? Eigen::Vector3d(frame(a.link) * a.p_L) : path_point(a.path, t).p_W;
          if (!p_W[i].allFinite()) {
            ctx_.diag.error(a.mark, fmt::format("the attachment's position at t = {:.6g} s is not "
                                                "finite",
                                                t));
            return;
          }
          // A span runs between two attachments that hold the cable at its arc length; the cable
          // slides through guides and rings between them, so the chord passes through those.
          if (i == 0 || is_sliding(a.kind)) continue;
          std::size_t from = i - 1;
          double chord = (p_W[i] - p_W[from]).norm();
          while (from > 0 && is_sliding(cable.attachments[from].kind)) {
            chord += (p_W[from] - p_W[from - 1]).norm();
            --from;
          }
          if (is_sliding(cable.attachments[from].kind)) continue;  // a cable start that slides
          const double ratio = chord / (a.s_m - cable.attachments[from].s_m);
          Stretch& w = worst[c][i];
          w.from = from;
          if (ratio > w.ratio) {
            w.ratio = ratio;
            w.time_s = t;
            w.q = q;
            w.chord_m = chord;
          }
        }
      }
    }
    for (std::size_t c = 0; c < job_.cables.size(); ++c) {
      const CableSpec& cable = job_.cables[c];
      for (std::size_t i = 1; i < cable.attachments.size(); ++i) {
        const Stretch& w = worst[c][i];
        if (!(w.ratio > kStretchWarningRatio)) continue;
        const AttachmentSpec& a = cable.attachments[w.from];
        const AttachmentSpec& b = cable.attachments[i];
        const std::string pose =
            job_.robot ? " (" + describe_pose(ctx_, *job_.robot->kinematics, w.q) + ")"
                       : std::string();
        ctx_.diag.warning(
            b.mark,
            fmt::format("at t = {:.4g} s{} attachments '{}' and '{}' of cable '{}' are {} apart, "
                        "{:.1f} % more than the {} of cable between them{}: the span would have to "
                        "stretch that much (the warning starts at {:.0f} %); check the "
                        "attachments' s and positions, or the motion",
                        w.time_s, pose, excerpt(a.name), excerpt(b.name), excerpt(cable.name),
                        ctx_.units.format_length(w.chord_m), 100.0 * (w.ratio - 1.0),
                        ctx_.units.format_length(b.s_m - a.s_m),
                        w.from + 1 < i ? " (along the path through its guides and rings)" : "",
                        100.0 * (kStretchWarningRatio - 1.0)));
      }
    }
  }

  Context& ctx_;
  Job& job_;
  const ParsedTrajectory& parsed_;
  const Value& root_;
  long long nodes_ = 0;
  double budget_steps_ = 0.0;
  double fixed_steps_ = 0.0;
  double motion_limit_ = 0.0;
};

}  // namespace

void check_planned_motion(Context& ctx, Job& job, const ParsedTrajectory& trajectory,
                          const Value& root) {
  PlannedMotionCheck(ctx, job, trajectory, root).run();
}

}  // namespace job_detail
}  // namespace wiresim
