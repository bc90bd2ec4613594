#include "sim/job_json.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "sim/results_json.h"

namespace wiresim {
namespace {

using Json = nlohmann::ordered_json;

// The file's units: SI value / factor = the value as the file writes it.
struct FileUnits {
  double length = 1.0;
  double angle = 1.0;
};

// A value converted to the file's unit or rebuilt from a transform carries round-off of the
// last bits (1200 mm read as 1.2 m gives 1199.9999999999998 back); 15 significant digits are
// what was written.
double written(double x) {
  if (!std::isfinite(x)) return x;
  return std::stod(fmt::format("{:.15g}", x));
}

double length(double metres, const FileUnits& u) {
  return u.length == 1.0 ? metres : written(metres / u.length);
}

double angle(double radians, const FileUnits& u) {
  return u.angle == 1.0 ? radians : written(radians / u.angle);
}

// A vector rebuilt from a rotation: components at round-off level of its size are the zeros the
// file wrote.
Json rebuilt(const Eigen::Vector3d& v, double scale) {
  const double tiny = 1e-12 * v.norm();
  Json out = Json::array();
  for (int i = 0; i < 3; ++i) out.push_back(std::abs(v[i]) <= tiny ? 0.0 : written(v[i] / scale));
  return out;
}

Json vec(const Eigen::Vector3d& v, double scale = 1.0) {
  if (scale == 1.0) return Json::array({v.x(), v.y(), v.z()});
  return Json::array({written(v.x() / scale), written(v.y() / scale), written(v.z() / scale)});
}

// A direction as the loader normalised it; one rebuilt from a rotation (a plane's normal) without
// its round-off components.
Json direction(const Eigen::Vector3d& v, bool from_rotation = false) {
  if (!from_rotation) return vec(v);
  const double tiny = 1e-12 * v.norm();
  Json out = Json::array();
  for (int i = 0; i < 3; ++i) out.push_back(std::abs(v[i]) <= tiny ? 0.0 : v[i]);
  return out;
}

// Roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll) (job/units.h), roll = 0 at gimbal lock.
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R) {
  const double sin_pitch = std::clamp(-R(2, 0), -1.0, 1.0);
  const double pitch = std::asin(sin_pitch);
  if (std::abs(sin_pitch) > 1.0 - 1e-12) {
    return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Json pose(const Eigen::Isometry3d& X, const FileUnits& u) {
  return Json{{"position", rebuilt(X.translation(), u.length)},
              {"rpy", rebuilt(rpy_of(X.linear()), u.angle)}};
}

Json link(int link) {
  return link == kWorldLink ? Json("world") : Json(link);
}

Json joint_json(const DhJoint& j, const FileUnits& u) {
  const bool revolute = j.type == JointType::kRevolute;
  const double q_unit = revolute ? u.angle : u.length;
  const auto q = [&](double x) { return q_unit == 1.0 ? x : written(x / q_unit); };
  Json out{{"name", j.name},
           {"type", revolute ? "revolute" : "prismatic"},
           {"a", length(j.a_prev, u)},
           {"alpha", angle(j.alpha_prev, u)}};
  // The driven parameter is not a key of its joint type (its constant part is `offset`).
  if (revolute) {
    out["d"] = length(j.d, u);
  } else {
    out["theta"] = angle(j.theta, u);
  }
  out["sign"] = j.sign;
  out["offset"] = q(j.offset);
  // Unlimited is the absence of the key: a job file has no word for it.
  if (std::isfinite(j.lower) && std::isfinite(j.upper)) {
    out["limits"] = Json::array({q(j.lower), q(j.upper)});
  }
  if (std::isfinite(j.max_speed)) out["max_speed"] = q(j.max_speed);
  return out;
}

// A URDF robot as its job names it: the file (canonical), the resolved base and tip links, the
// driven joints and the held values in the file's units.
Json urdf_robot_json(const RobotSpec& robot, const FileUnits& u) {
  const UrdfRobotSpec& urdf = *robot.urdf;
  Json hold = Json::object();
  for (const HeldJoint& h : urdf.hold) {
    hold[h.name] = h.type == JointType::kRevolute ? angle(h.value, u) : length(h.value, u);
  }
  return Json{{"urdf", urdf.file.string()},  {"base", pose(robot.X_W0, u)},
              {"base_link", urdf.base_link}, {"tip_link", urdf.tip_link},
              {"joints", urdf.joints},       {"hold", hold}};
}

Json robot_json(const RobotSpec& robot, const FileUnits& u) {
  if (robot.urdf) return urdf_robot_json(robot, u);
  Json joints = Json::array();
  for (std::size_t i = 0; i < robot.dh_joints.size(); ++i) {
    Json joint = joint_json(robot.dh_joints[i], u);
    // A link name is written only where the job gave one (the default is link_<i>).
    const std::string& link = robot.kinematics->link_name(static_cast<int>(i) + 1);
    if (link != fmt::format("link_{}", i + 1)) joint["link"] = link;
    joints.push_back(std::move(joint));
  }
  return Json{{"base", pose(robot.X_W0, u)}, {"tool", pose(robot.X_NT, u)}, {"joints", joints}};
}

Json trajectory_json(const Job& job, const FileUnits& u) {
  const TrajectorySpec& t = job.trajectory;
  Json out = Json::object();
  if (job.robot) {
    out["interpolation"] = t.interpolation == Interpolation::kSpline ? "spline" : "stop";
    Json waypoints = Json::array();
    for (const Waypoint& w : t.waypoints) {
      Json q = Json::array();
      for (Eigen::Index i = 0; i < w.q.size(); ++i) {
        const bool revolute =
            job.robot->kinematics->joint_info(static_cast<int>(i)).type == JointType::kRevolute;
        q.push_back(revolute ? angle(w.q[i], u) : length(w.q[i], u));
      }
      waypoints.push_back(Json{{"time", w.time}, {"joints", q}});
    }
    out["waypoints"] = waypoints;
  }
  if (t.step_count > 0) {
    out["steps"] = t.step_count;
  } else {
    out["step_size"] = t.step_size_s;
  }
  if (job.robot) {
    out["max_joint_increment"] = angle(t.max_joint_increment_rad, u);
  } else {
    out["duration"] = t.duration_s;
  }
  return out;
}

Json body_json(const BodySpec& b, const FileUnits& u) {
  Json shape;
  const char* key = "sphere";
  const Eigen::Vector3d z = b.X_LB.linear().col(2);
  switch (b.shape) {
    case BodyShape::kPlane:
      key = "plane";
      shape =
          Json{{"point", rebuilt(b.X_LB.translation(), u.length)}, {"normal", direction(z, true)}};
      break;
    case BodyShape::kSphere:
      shape = Json{{"center", rebuilt(b.X_LB.translation(), u.length)},
                   {"radius", length(b.radius_m, u)}};
      break;
    case BodyShape::kCylinder:
    case BodyShape::kCapsule: {
      key = b.shape == BodyShape::kCylinder ? "cylinder" : "capsule";
      const Eigen::Vector3d half = 0.5 * b.length_m * z;
      const Eigen::Vector3d c = b.X_LB.translation();
      const double size = c.norm() + b.length_m;  // round-off scale of both ends
      const auto end = [&](const Eigen::Vector3d& p) {
        Json out = Json::array();
        for (int i = 0; i < 3; ++i) {
          out.push_back(std::abs(p[i]) <= 1e-12 * size ? 0.0 : written(p[i] / u.length));
        }
        return out;
      };
      shape = Json{{"p0", end(c - half)}, {"p1", end(c + half)}, {"radius", length(b.radius_m, u)}};
      break;
    }
    case BodyShape::kBox:
      key = "box";
      shape = Json{{"center", rebuilt(b.X_LB.translation(), u.length)},
                   {"half_extents", vec(b.half_extents_m, u.length)},
                   {"rpy", rebuilt(rpy_of(b.X_LB.linear()), u.angle)}};
      break;
    case BodyShape::kMesh:
      key = "mesh";
      shape = Json{{"file", b.mesh_path.string()},
                   {"scale", b.mesh_axis_scale == Eigen::Vector3d::Ones()
                                 ? Json(written(b.mesh_scale / u.length))
                                 : vec(b.mesh_axis_scale * (b.mesh_scale / u.length))},
                   {"position", rebuilt(b.X_LB.translation(), u.length)},
                   {"rpy", rebuilt(rpy_of(b.X_LB.linear()), u.angle)}};
      break;
  }
  Json out{{"name", b.name}, {"link", link(b.link)}};
  out[key] = shape;
  return out;
}

Json attachment_json(const AttachmentSpec& a, const FileUnits& u) {
  Json out{{"name", a.name}, {"type", attachment_kind_name(a.kind)}, {"link", link(a.link)}};
  if (a.path.empty()) {
    out["position"] = vec(a.p_L, u.length);
    if (a.tangent_L) out["tangent"] = direction(*a.tangent_L);
  } else {
    Json path = Json::array();
    for (const AttachmentKey& k : a.path) {
      Json key{{"time", k.time_s}, {"position", vec(k.p_W, u.length)}};
      if (k.tangent_W) key["tangent"] = direction(*k.tangent_W);
      path.push_back(key);
    }
    out["path"] = path;
  }
  if (a.kind == AttachmentKind::kClamp) out["roll"] = angle(a.roll_rad, u);
  out["s"] = length(a.s_m, u);
  if (a.kind == AttachmentKind::kRetraction) {
    out["pull"] = a.pull_N;
    out["spring_rate"] = a.spring_rate_N_m;
    out["stroke"] = Json::array({length(a.stroke_min_m, u), length(a.stroke_max_m, u)});
  } else if (a.travel_min_m && a.travel_max_m) {
    out["travel"] = Json::array({length(*a.travel_min_m, u), length(*a.travel_max_m, u)});
  }
  return out;
}

Json optional_number(const std::optional<double>& x) {
  return x ? Json(*x) : Json(nullptr);
}

// A limits block; null = not checked. min_bend_radius keeps the "10d" form when it was written so.
Json limits_json(const LimitsSpec& l, const FileUnits& u) {
  Json radius = nullptr;
  if (l.min_bend_radius_diameters) {
    radius = fmt::format("{}d", *l.min_bend_radius_diameters);
  } else if (l.min_bend_radius_m) {
    radius = length(*l.min_bend_radius_m, u);
  }
  Json out{
      {"min_bend_radius", radius},
      {"max_stress", optional_number(l.max_stress_Pa)},
      {"max_strain", optional_number(l.max_strain)},
      {"max_contact_force", optional_number(l.max_contact_force_N_m)},
      {"max_clamp_force", optional_number(l.max_clamp_force_N)},
      {"max_tautness", optional_number(l.max_tautness)},
      {"max_twist_rate", l.max_twist_rate_radpm
                             ? Json(angle(*l.max_twist_rate_radpm, u))  // angle unit / m
                             : Json(nullptr)},
      {"max_torque", optional_number(l.max_torque_Nm)},
      {"min_clearance", l.min_clearance_m ? Json(length(*l.min_clearance_m, u)) : Json(nullptr)},
      {"max_body_force", optional_number(l.max_body_force_N)},
      {"min_cable_clearance",
       l.min_cable_clearance_m ? Json(length(*l.min_cable_clearance_m, u)) : Json(nullptr)}};
  // Only when set: the job.json of a job without it stays as it was (`wiresim compare`).
  if (l.max_slip_m) out["max_slip"] = length(*l.max_slip_m, u);
  return out;
}

Json cable_json(const CableSpec& c, const FileUnits& u) {
  Json out{{"name", c.name},
           {"length", length(c.length_m, u)},
           {"elements", c.elements},
           {"gauss_points", c.gauss_points},
           {"radius", length(c.radius_m, u)},
           {"youngs_modulus", c.youngs_modulus_Pa}};
  if (c.axial_stiffness_N) out["axial_stiffness"] = *c.axial_stiffness_N;
  if (c.bending_stiffness_Nm2) out["bending_stiffness"] = *c.bending_stiffness_Nm2;
  // GJ as the run uses it: the resolved value stands for the shear_modulus or poisson_ratio it
  // came from (the loader takes only one of them), so the document reads back to the same job.
  if (c.model == CableModelKind::kTorsion) {
    out["model"] = "torsion";
    out["torsional_stiffness"] = cable_torsional_stiffness(c);
  } else {
    out["model"] = "torsion_free";
  }
  out["weight_per_length"] = c.weight_per_length_N_m;
  Json attachments = Json::array();
  for (const AttachmentSpec& a : c.attachments) attachments.push_back(attachment_json(a, u));
  out["attachments"] = attachments;
  const ContactSpec& k = c.contact;
  // The automatic values the simulation uses (sim/cable_run.cc), where one number says it.
  Json contact{
      {"enabled", k.enabled},
      {"penalty", k.penalty_N_m2},
      {"bodies", k.bodies.empty() ? Json("all") : Json(k.bodies)},
      {"curvature_term", k.curvature_term},
      {"gauss_points", k.gauss_points > 0 ? k.gauss_points : c.gauss_points},
      {"ignore_near_attachments",
       !k.ignore_near_attachments_m ? Json("auto") : Json(length(*k.ignore_near_attachments_m, u))},
      {"smoothing", length(k.smoothing_m, u)},
      {"tolerance", k.tolerance_m > 0.0 ? Json(length(k.tolerance_m, u)) : Json("off")}};
  out["contact"] = contact;
  Json line = Json::array();
  for (const LineLoadSpec& l : c.line_loads) line.push_back(vec(l.force_per_length_N_m));
  Json point = Json::array();
  for (const PointLoadSpec& p : c.point_loads) {
    point.push_back(
        Json{{"s", length(p.s_m, u)}, {"force", vec(p.force_N)}, {"moment", vec(p.moment_Nm)}});
  }
  out["loads"] = Json{{"line", line}, {"point", point}};
  out["limits"] = limits_json(c.limits, u);
  return out;
}

Json solver_json(const SolverSpec& s, const FileUnits& u) {
  return Json{
      {"init_steps", s.init_steps},
      {"weight_steps", s.weight_steps},
      {"max_iterations", s.max_iterations},
      {"max_cutbacks", s.max_cutbacks},
      {"snap_iterations", s.snap_iterations},
      {"follow_path", s.follow_path},
      {"residual_tolerance", s.residual_tolerance},
      {"increment_tolerance", s.increment_tolerance},
      {"max_increment", !s.max_increment_m               ? Json("auto")
                        : std::isinf(*s.max_increment_m) ? Json("off")
                                                         : Json(length(*s.max_increment_m, u))}};
}

Json render_json(const RenderSpec& r, const FileUnits& u) {
  Json views = Json::array();
  const CameraSpec* user = nullptr;
  for (const CameraSpec& c : r.cameras) {
    if (c.view == "user") {
      user = &c;
    } else {
      views.push_back(c.view);
    }
  }
  Json out{{"enabled", r.enabled},
           {"width", r.width},
           {"height", r.height},
           {"every", r.every},
           {"supersample", r.supersample},
           {"field", colour_field_name(r.field)},
           {"views", views}};
  if (user != nullptr && user->eye_W && user->target_W) {
    out["camera"] = Json{{"eye", vec(*user->eye_W, u.length)},
                         {"target", vec(*user->target_W, u.length)},
                         {"up", direction(user->up_W)},
                         {"fov", written(user->fov_deg * std::numbers::pi / 180.0 / u.angle)}};
  }
  out["show_frames"] = r.show_frames;
  out["translucent_links"] = r.translucent_links;
  out["vtk"] = r.vtk;
  out["viewer"] = r.viewer;
  return out;
}

// One step of a key path: a key of a mapping or an index of a sequence.
struct PathStep {
  std::string key;  // empty for an index
  size_t index = 0;
};

std::vector<PathStep> split(const std::string& key_path) {
  std::vector<PathStep> steps;
  size_t i = 0;
  while (i < key_path.size()) {
    if (key_path[i] == '.') {
      ++i;
    } else if (key_path[i] == '[') {
      const size_t close = key_path.find(']', i);
      if (close == std::string::npos) return {};
      PathStep step;
      try {
        step.index = std::stoul(key_path.substr(i + 1, close - i - 1));
      } catch (const std::exception&) {
        return {};
      }
      steps.push_back(step);
      i = close + 1;
    } else {
      const size_t end = key_path.find_first_of(".[", i);
      steps.push_back({key_path.substr(i, end - i), 0});
      i = end == std::string::npos ? key_path.size() : end;
    }
  }
  return steps;
}

bool has(const std::vector<std::string_view>& words, std::string_view word) {
  for (std::string_view w : words) {
    if (w == word) return true;
  }
  return false;
}

bool all_scalars(const Json& array) {
  for (const Json& item : array) {
    if (item.is_structured()) return false;
  }
  return true;
}

// Two-space indented like a job file, but a sequence of numbers (a vector, a waypoint) on one
// line: a key path's value is then one line of the file.
void write(const Json& value, int indent, std::string& out) {
  const std::string pad(static_cast<size_t>(indent + 2), ' ');
  if (value.is_object() && !value.empty()) {
    out += "{\n";
    size_t i = 0;
    for (const auto& [key, item] : value.items()) {
      out += pad + Json(key).dump() + ": ";
      write(item, indent + 2, out);
      out += ++i < value.size() ? ",\n" : "\n";
    }
    out += std::string(static_cast<size_t>(indent), ' ') + "}";
  } else if (value.is_array() && !value.empty() && !all_scalars(value)) {
    out += "[\n";
    for (size_t i = 0; i < value.size(); ++i) {
      out += pad;
      write(value[i], indent + 2, out);
      out += i + 1 < value.size() ? ",\n" : "\n";
    }
    out += std::string(static_cast<size_t>(indent), ' ') + "]";
  } else if (value.is_array()) {
    out += "[";
    for (size_t i = 0; i < value.size(); ++i) out += (i > 0 ? ", " : "") + value[i].dump();
    out += "]";
  } else {
    out += value.dump();
  }
}

}  // namespace

nlohmann::ordered_json job_document(const Job& job) {
  const FileUnits u{job.lengths_in_mm ? 1.0e-3 : 1.0,
                    job.angles_in_degrees ? std::numbers::pi / 180.0 : 1.0};
  Json doc{{"schema", kJobSchema}, {"name", job.name}};
  // No description is its absence: a job file's description is never empty.
  if (!job.description.empty()) doc["description"] = job.description;
  doc["units"] = {{"angle", job.angles_in_degrees ? "deg" : "rad"},
                  {"length", job.lengths_in_mm ? "mm" : "m"}};
  doc["gravity"] = direction(job.gravity_W);
  if (job.robot) doc["robot"] = robot_json(*job.robot, u);
  // A job without a robot and without paths has no motion and no trajectory block.
  if (job.robot || job.trajectory.step_count > 0 || job.trajectory.step_size_s > 0.0) {
    doc["trajectory"] = trajectory_json(job, u);
  }
  Json bodies = Json::array();
  const RobotBodiesSpec* entry = nullptr;
  for (const BodySpec& b : job.bodies) {
    if (!b.from_robot) {
      bodies.push_back(body_json(b, u));
    } else if (b.from_robot.get() != entry) {
      // A `from_robot` entry as written (its bodies follow from the URDF), once for its bodies.
      entry = b.from_robot.get();
      bodies.push_back(Json{{"from_robot", "collision"},
                            {"inflate", length(entry->inflate_m, u)},
                            {"exclude", entry->exclude}});
    }
  }
  doc["bodies"] = bodies;
  Json cables = Json::array();
  for (const CableSpec& c : job.cables) cables.push_back(cable_json(c, u));
  doc["cables"] = cables;
  doc["solver"] = solver_json(job.solver, u);
  doc["limits"] = limits_json(job.limits, u);
  doc["render"] = render_json(job.render, u);
  return doc;
}

std::string job_json(const Job& job) {
  std::string out;
  write(job_document(job), 0, out);
  return out + "\n";
}

std::string job_value_unit(const nlohmann::ordered_json& document, const std::string& key_path) {
  if (!document.is_object()) return "";
  const std::vector<PathStep> steps = split(key_path);
  const Json* value = &document;
  std::vector<const PathStep*> keys;  // the named steps, outermost first
  for (const PathStep& step : steps) {
    if (step.key.empty()) {
      if (!value->is_array() || step.index >= value->size()) return "";
      value = &(*value)[step.index];
    } else {
      if (!value->is_object() || !value->contains(step.key)) return "";
      value = &(*value)[step.key];
      keys.push_back(&step);
    }
  }
  if (!value->is_number() || keys.empty()) return "";
  // A hand-edited document may hold anything: read what is there, defaults for the rest.
  const auto word = [](const Json& object, const char* key, const char* otherwise) {
    const auto it = object.is_object() ? object.find(key) : object.end();
    return it != object.end() && it->is_string() ? it->get<std::string>() : std::string(otherwise);
  };
  const Json* units = document.contains("units") ? &document["units"] : nullptr;
  const std::string length_unit = units != nullptr ? word(*units, "length", "m") : "m";
  const std::string angle_unit = units != nullptr ? word(*units, "angle", "deg") : "deg";
  const std::string& key = keys.back()->key;
  const std::string parent = keys.size() >= 2 ? keys[keys.size() - 2]->key : "";
  // A joint's own values follow its type: robot.joints[i].offset, limits, max_speed and
  // trajectory.waypoints[k].joints[i].
  const auto joint_unit = [&](size_t joint) -> std::string {
    const Json* joints = nullptr;
    if (document.contains("robot") && document["robot"].is_object() &&
        document["robot"].contains("joints")) {
      joints = &document["robot"]["joints"];
    }
    if (joints == nullptr || !joints->is_array() || joint >= joints->size() ||
        !(*joints)[joint].is_object()) {
      return "";
    }
    return word((*joints)[joint], "type", "revolute") == "prismatic" ? length_unit : angle_unit;
  };
  if (!steps.empty() && steps[0].key == "robot" && steps.size() >= 3 && steps[1].key == "joints" &&
      steps[2].key.empty() && has({"offset", "limits", "max_speed"}, key)) {
    const std::string q = joint_unit(steps[2].index);
    return key == "max_speed" && !q.empty() ? q + "/s" : q;
  }
  if (key == "joints" && parent == "waypoints" && steps.back().key.empty()) {
    return joint_unit(steps.back().index);
  }
  if (has({"time", "step_size", "duration"}, key)) return "s";
  if (has({"alpha", "theta", "rpy", "roll", "max_joint_increment", "fov"}, key)) return angle_unit;
  if (key == "max_twist_rate") return angle_unit + "/m";
  if (has({"position",
           "p0",
           "p1",
           "center",
           "point",
           "radius",
           "length",
           "s",
           "travel",
           "stroke",
           "a",
           "d",
           "half_extents",
           "eye",
           "target",
           "min_bend_radius",
           "ignore_near_attachments",
           "smoothing",
           "tolerance",
           "max_increment",
           "inflate",
           "min_clearance",
           "min_cable_clearance",
           "max_slip"},
          key)) {
    return length_unit;
  }
  if (key == "youngs_modulus" || key == "max_stress") return "Pa";
  if (key == "axial_stiffness") return "N";
  if (key == "bending_stiffness" || key == "torsional_stiffness") return "N m2";
  if (key == "max_torque" || key == "moment") return "N m";
  if (key == "penalty") return "N/m2";
  if (key == "weight_per_length" || key == "max_contact_force") return "N/m";
  if (key == "line" && parent == "loads") return "N/m";
  if (key == "force" || key == "max_clamp_force" || key == "max_body_force") return "N";
  if (key == "width" || key == "height") return "px";
  return "";
}

}  // namespace wiresim
