// Top level of the job loader: file -> resource guard -> YAML tree -> sections in dependency
// order -> one JobError with everything found, or a complete Job.
#include "job/load_job.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "job/sections.h"
#include "job/yaml_guard.h"

namespace wiresim {
namespace job_detail {

std::filesystem::path Context::resolve(const std::string& file) const {
  std::filesystem::path p(file);
  if (p.is_relative()) p = base_dir / p;
  return std::filesystem::absolute(p).lexically_normal();
}

namespace {

// Link frame poses X_WL (L = 0..n) at the first waypoint: where the cable is mounted.
std::vector<Eigen::Isometry3d> start_poses(const RobotSpec& robot, const TrajectorySpec& traj) {
  if (traj.waypoints.empty()) return {};
  const DhChain chain(robot.joints, robot.X_W0, robot.X_NT);
  return chain.link_poses(traj.waypoints.front().q);
}

Job parse_root(Diagnostics& diag, const YAML::Node& root_node, const std::filesystem::path& path) {
  Job job;
  job.path = path;
  job.name = path.stem().string();
  const Value root{root_node, "", YAML::Mark()};
  if (root_node.IsNull()) {
    diag.error(YAML::Mark(), "", "the job file is empty; it needs at least 'cables'");
    return job;
  }
  const MapReader map(diag, root,
                      {"name", "description", "units", "gravity", "robot", "trajectory", "bodies",
                       "cables", "solver", "limits", "render", "x-*"});
  if (!map.is_map()) return job;

  Context ctx{diag, parse_units(diag, map.get("units")), path.parent_path()};
  job.angles_in_degrees = ctx.units.degrees();
  job.lengths_in_mm = ctx.units.length_name == "mm";
  if (const auto v = map.get("name")) {
    if (const auto s = read_string(diag, *v)) job.name = *s;
  }
  if (const auto v = map.get("description")) {
    if (const auto s = read_string(diag, *v)) job.description = *s;
  }
  if (const auto v = map.get("gravity")) {
    if (const auto g = read_direction(diag, *v)) job.gravity_W = *g;
  }

  const auto robot_value = map.get("robot");
  if (robot_value) job.robot = parse_robot(ctx, *robot_value);
  LinkRange links;
  links.has_robot = robot_value.has_value();
  links.known = !links.has_robot || job.robot.has_value();
  links.num_joints = job.robot ? static_cast<int>(job.robot->joints.size()) : 0;

  ParsedTrajectory trajectory = parse_trajectory(
      ctx, map.get("trajectory"), job.robot ? &*job.robot : nullptr, links.has_robot);

  std::set<std::string> body_names;
  bool bodies_listed = true;
  if (const auto v = map.get("bodies")) {
    bodies_listed = v->node.IsSequence();
    if (auto bodies = parse_bodies(ctx, *v, links, body_names)) job.bodies = std::move(*bodies);
  }
  if (const auto v = map.get("limits")) job.limits = parse_limits(ctx, *v, LimitsSpec{});

  CableContext cc;
  cc.links = links;
  if (job.robot && trajectory.ok) cc.X_WL_start = start_poses(*job.robot, trajectory.spec);
  cc.body_names = bodies_listed ? &body_names : nullptr;
  cc.job_limits = job.limits;
  bool cables_ok = false;
  if (const auto v = map.require("cables")) {
    if (auto cables = parse_cables(ctx, *v, cc)) {
      job.cables = std::move(*cables);
      cables_ok = true;
    }
  }
  if (const auto v = map.get("solver")) job.solver = parse_solver(ctx, *v);
  if (const auto v = map.get("render")) {
    job.render = parse_render(ctx, *v);
  } else {
    job.render.cameras.push_back(CameraSpec{});
  }
  finish_motion(ctx, trajectory, links.has_robot, job.cables, cables_ok, root);
  job.trajectory = std::move(trajectory.spec);
  return job;
}

}  // namespace
}  // namespace job_detail

Job parse_job(std::string_view yaml_text, const std::filesystem::path& path_for_messages) {
  using job_detail::Diagnostics;
  Diagnostics diag(path_for_messages.string());
  if (!job_detail::check_yaml_limits(yaml_text, diag)) diag.throw_if_any();
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    diag.error(e.mark, "", "YAML syntax error: " + e.msg);
    diag.throw_if_any();
  }
  Job job = job_detail::parse_root(diag, root, path_for_messages);
  diag.throw_if_any();
  return job;
}

Job load_job(const std::filesystem::path& path) {
  job_detail::Diagnostics diag(path.string());
  const auto fail = [&](const std::string& message) {
    diag.error(SourceMark{path.string(), 0, 0, ""}, message);
    diag.throw_if_any();
  };
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) fail("cannot read the job file: " + ec.message());
  // Checked before reading so a huge file costs nothing; the guard checks the text again.
  if (size > job_detail::YamlLimits{}.max_bytes) {
    fail(fmt::format("file is {} bytes, more than the {} a job file may have", size,
                     job_detail::YamlLimits{}.max_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(std::string("cannot open the job file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail("cannot read the job file");
  return parse_job(text.str(), path);
}

}  // namespace wiresim
