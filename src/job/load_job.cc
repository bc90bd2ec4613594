// Top level of the job loader: file -> resource guard -> YAML tree -> sections in dependency
// order -> the planned motion -> one JobError with everything found, or a complete Job.
#include "job/load_job.h"

#include <algorithm>
#include <system_error>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "contact/untrusted_file.h"
#include "job/sections.h"
#include "job/yaml_guard.h"

namespace wiresim {
namespace job_detail {

namespace {

// Whether the canonical path lies in the canonical folder root or below it.
bool inside(const std::filesystem::path& path, const std::filesystem::path& root) {
  const std::filesystem::path relative = path.lexically_relative(root);
  return !relative.empty() && *relative.begin() != "..";
}

// The folder, absolute and canonical as far as it exists; "" is the current folder.
std::filesystem::path canonical_folder(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::path absolute =
      folder.empty() ? std::filesystem::current_path(ec) : std::filesystem::absolute(folder, ec);
  if (ec) return folder;  // relative: no canonical path lies inside it
  std::filesystem::path canonical = std::filesystem::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal() : canonical;
}

}  // namespace

std::optional<std::filesystem::path> Context::input_file(const Value& value,
                                                         const std::string& file,
                                                         std::string_view what) const {
  std::filesystem::path p(file);
  if (p.is_relative()) p = root_dir / p;
  std::error_code ec;
  std::filesystem::path canonical;
  if (!ec) canonical = std::filesystem::weakly_canonical(p, ec);
  if (ec) {
    report(diag, value,
           fmt::format("cannot resolve {} '{}': {}", what, excerpt(file), ec.message()));
    return std::nullopt;
  }
  if (!allow_outside && !inside(canonical, root_dir)) {
    report(diag, value,
           fmt::format("{} '{}' lies outside the job file's folder {} (it resolves to {}); a job "
                       "may name only files in its own folder tree, unless wiresim is run with "
                       "--allow-outside",
                       what, excerpt(file), excerpt(root_dir.string(), 200),
                       excerpt(canonical.string(), 200)));
    return std::nullopt;
  }
  // Recorded only where the job writes the name itself (a URDF's meshes are named in the URDF).
  if (files != nullptr && value.node.IsScalar() && value.node.Scalar() == file) {
    files->push_back(JobFileReference{value.path, file, canonical});
  }
  return canonical;
}

namespace {

// Link frame poses X_WL (every link frame) at the first waypoint: where the cable is mounted.
std::vector<Eigen::Isometry3d> start_poses(const RobotSpec& robot, const TrajectorySpec& traj) {
  if (traj.waypoints.empty()) return {};
  return robot.kinematics->link_poses(traj.waypoints.front().q);
}

Job parse_root(Diagnostics& diag, const YAML::Node& root_node, const std::filesystem::path& path,
               const LoadOptions& options) {
  Job job;
  job.path = path;
  job.name = path.stem().string();
  if (!is_printable_text(path.string())) {
    // Every output names the job file; JSON and the reports need text.
    diag.error(SourceMark{diag.file(), 0, 0, ""},
               "the job file's name is not printable UTF-8 text; rename the file");
  }
  const Value root{root_node, "", YAML::Mark()};
  if (root_node.IsNull()) {
    diag.error(YAML::Mark(), "", "the job file is empty; it needs at least 'cables'");
    return job;
  }
  const MapReader map(diag, root,
                      {"name", "description", "units", "gravity", "robot", "trajectory", "bodies",
                       "cables", "solver", "limits", "render", "x-*"});
  if (!map.is_map()) return job;

  Context ctx{diag, parse_units(diag, map.get("units")), canonical_folder(path.parent_path()),
              options.allow_outside, &job.files};
  job.angles_in_degrees = ctx.units.degrees();
  job.lengths_in_mm = ctx.units.length_name == "mm";
  if (const auto v = map.get("name")) {
    if (const auto s = read_string(diag, *v)) job.name = *s;
  }
  if (const auto v = map.get("description")) {
    if (const auto s = read_string(diag, *v, true)) job.description = *s;
  }
  if (const auto v = map.get("gravity")) {
    if (const auto g = read_direction(diag, *v)) job.gravity_W = *g;
  }

  const auto robot_value = map.get("robot");
  if (robot_value) job.robot = parse_robot(ctx, *robot_value);
  LinkRange links;
  links.has_robot = robot_value.has_value();
  links.known = !links.has_robot || job.robot.has_value();
  links.kinematics = job.robot ? job.robot->kinematics.get() : nullptr;
  links.dh = !job.robot || !job.robot->urdf;
  links.urdf = job.robot && job.robot->urdf ? job.robot->urdf->chain.get() : nullptr;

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
  bool field_given = false;
  if (const auto v = map.get("render")) {
    job.render = parse_render(ctx, *v);
    const YAML::Node& render = v->node;
    field_given = render.IsMap() && render["field"];
  } else {
    job.render.cameras.push_back(CameraSpec{});
  }
  // The pictures show what fails most often when nobody chose: the bend against its limit.
  if (!field_given && std::any_of(job.cables.begin(), job.cables.end(), [](const CableSpec& c) {
        return c.limits.min_bend_radius_m.has_value();
      })) {
    job.render.field = ColourField::kBendUtilisation;
  }
  finish_motion(ctx, trajectory, links.has_robot, job.cables, cables_ok, root);
  job.trajectory = std::move(trajectory.spec);
  // The planned motion needs every part of the job; with an error anywhere it is not checked
  // (its findings would follow from that error).
  if (diag.empty()) check_planned_motion(ctx, job, trajectory, root);
  return job;
}

}  // namespace
}  // namespace job_detail

Job parse_job(std::string_view yaml_text, const std::filesystem::path& path_for_messages,
              const LoadOptions& options) {
  using job_detail::Diagnostics;
  Diagnostics diag(path_for_messages.string());
  if (!job_detail::check_no_nul(yaml_text, diag) ||
      !job_detail::check_yaml_limits(yaml_text, diag)) {
    diag.throw_if_any();
  }
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    diag.error(e.mark, "", "YAML syntax error: " + e.msg);
    diag.throw_if_any();
  }
  Job job = job_detail::parse_root(diag, root, path_for_messages, options);
  diag.throw_if_any();
  job.warnings = diag.warnings();
  return job;
}

Job load_job(const std::filesystem::path& path, const LoadOptions& options) {
  job_detail::Diagnostics diag(path.string());
  std::string text;
  try {
    // A regular file of at most the guard's size: a FIFO or a device is refused at once.
    text = read_regular_file(path, job_detail::YamlLimits{}.max_bytes);
  } catch (const std::runtime_error& e) {
    diag.error(SourceMark{path.string(), 0, 0, ""},
               std::string("cannot read the job file: ") + e.what());
    diag.throw_if_any();
  }
  return parse_job(text, path, options);
}

}  // namespace wiresim
