#include "sim/results_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "job/cable_mesh.h"
#include "sim/json_writer.h"
#include "sim/step_metrics.h"

namespace wiresim {
namespace {

using nlohmann::json;

Eigen::Vector3d vec(const json& j) {
  return Eigen::Vector3d(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

// JSON has no infinity: a straight cable's bend radius is written as null.
double from_null(const json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

// json's get<int>() casts without a range check: undefined behaviour for a double out of range
// (1e300), a silent wrap for a large integer (4294967296 -> 0). Integer fields are read here.
int integer(const json& j) {
  constexpr int kMin = std::numeric_limits<int>::min();
  constexpr int kMax = std::numeric_limits<int>::max();
  if (j.is_number_unsigned()) {
    if (j.get<std::uint64_t>() <= static_cast<std::uint64_t>(kMax)) return j.get<int>();
  } else if (j.is_number_integer()) {
    const auto i = j.get<std::int64_t>();
    if (i >= kMin && i <= kMax) return static_cast<int>(i);
  } else if (j.is_number_float()) {
    const double d = j.get<double>();
    if (d == std::trunc(d) && d >= kMin && d <= kMax) return static_cast<int>(d);
  }
  throw std::runtime_error("expected an integer in [" + std::to_string(kMin) + ", " +
                           std::to_string(kMax) + "], found " +
                           (j.is_number() ? j.dump() : std::string("a ") + j.type_name()));
}

// An optional integer field of an object.
int integer_or(const json& object, const char* key, int fallback) {
  const auto it = object.find(key);
  return it == object.end() ? fallback : integer(*it);
}

Phase phase_from(const std::string& name) {
  if (name == "init") return Phase::kInit;
  if (name == "weight") return Phase::kWeight;
  if (name == "motion") return Phase::kMotion;
  throw std::runtime_error("unknown phase '" + name + "'");
}

void write_cable_step(JsonWriter& w, const CableStepResult& c) {
  w.begin_object();
  w.key("nodes").begin_array();
  for (const Eigen::Vector3d& p : c.nodes_W) w.value(p);
  w.end_array();
  w.key("tangents").begin_array();
  for (const Eigen::Vector3d& t : c.tangents_W) w.value(t);
  w.end_array();
  w.key("reactions").begin_array();
  for (const ReactionResult& r : c.reactions) {
    w.begin_object().key("attachment").value(r.attachment).key("force").value(r.force_N);
    w.key("moment").value(r.moment_Nm).end_object();
  }
  w.end_array();
  w.key("contact").begin_array();
  for (const ContactResult& k : c.contact) {
    w.begin_object().key("element").value(k.element).key("gauss_point").value(k.gauss_point);
    w.key("s").value(k.s_m).key("gap").value(k.gap_m).key("line_force").value(k.line_force_N_m);
    w.key("weight").value(k.weight_m).key("body").value(k.body).key("point").value(k.point_W);
    w.key("normal").value(k.normal_W).end_object();
  }
  w.end_array();
  w.key("sections").begin_array();
  for (const SectionSample& x : c.sections) {
    w.begin_object().key("s").value(x.s_m).key("axial_strain").value(x.axial_strain);
    w.key("curvature").value(x.curvature_1_m).key("axial_force").value(x.axial_force_N);
    w.key("bending_moment").value(x.bending_moment_Nm);
    w.key("bend_radius").value(x.bend_radius_m);  // null when straight (infinite)
    w.key("stress_axial").value(x.stress_axial_Pa).key("stress_bending").value(x.stress_bending_Pa);
    w.key("stress_max").value(x.stress_max_Pa).end_object();
  }
  w.end_array();
  w.key("iterations").value(c.iterations).key("cutbacks").value(c.cutbacks);
  w.key("snap_throughs").value(c.snap_throughs);
  w.key("negative_eigenvalues").value(c.negative_eigenvalues);
  w.end_object();
}

CableStepResult cable_step_from(const json& j) {
  CableStepResult c;
  for (const json& p : j.at("nodes")) c.nodes_W.push_back(vec(p));
  for (const json& t : j.at("tangents")) c.tangents_W.push_back(vec(t));
  for (const json& r : j.at("reactions")) {
    c.reactions.push_back({r.at("attachment").get<std::string>(), vec(r.at("force")),
                           vec(r.at("moment"))});
  }
  for (const json& k : j.at("contact")) {
    ContactResult x;
    x.element = integer(k.at("element"));
    x.gauss_point = integer(k.at("gauss_point"));
    x.s_m = k.at("s").get<double>();
    x.gap_m = k.at("gap").get<double>();
    x.line_force_N_m = k.at("line_force").get<double>();
    x.weight_m = k.at("weight").get<double>();
    x.body = k.at("body").get<std::string>();
    x.point_W = vec(k.at("point"));
    x.normal_W = vec(k.at("normal"));
    c.contact.push_back(x);
  }
  for (const json& s : j.at("sections")) {
    SectionSample x;
    x.s_m = s.at("s").get<double>();
    x.axial_strain = s.at("axial_strain").get<double>();
    x.curvature_1_m = s.at("curvature").get<double>();
    x.axial_force_N = s.at("axial_force").get<double>();
    x.bending_moment_Nm = s.at("bending_moment").get<double>();
    x.bend_radius_m = from_null(s.at("bend_radius"));
    x.stress_axial_Pa = s.at("stress_axial").get<double>();
    x.stress_bending_Pa = s.at("stress_bending").get<double>();
    x.stress_max_Pa = s.at("stress_max").get<double>();
    c.sections.push_back(x);
  }
  c.iterations = integer(j.at("iterations"));
  c.cutbacks = integer(j.at("cutbacks"));
  c.snap_throughs = integer_or(j, "snap_throughs", 0);
  c.negative_eigenvalues = integer(j.at("negative_eigenvalues"));
  return c;
}

}  // namespace

std::string results_json(const Job& job, const RunResult& result) {
  const RunSummary& s = result.summary;
  JsonWriter w;
  w.begin_object().line_break();
  w.key("schema").value(kResultsSchema).line_break();
  w.key("job").begin_object().key("name").value(job.name).key("path").value(job.path.string());
  w.key("angle_unit").value(job.angles_in_degrees ? "deg" : "rad").end_object().line_break();
  w.key("summary").begin_object().key("status").value(s.ok ? "ok" : "failed");
  w.key("steps").value(s.steps).key("motion_steps").value(s.motion_steps);
  w.key("newton_iterations").value(s.newton_iterations);
  w.key("motion_newton_iterations").value(s.motion_newton_iterations);
  w.key("iterations_per_motion_step")
      .value(s.motion_steps > 0 ? double(s.motion_newton_iterations) / s.motion_steps : 0.0);
  w.key("cutbacks").value(s.cutbacks).key("unstable_steps").value(s.unstable_steps);
  w.key("snap_throughs").value(s.snap_throughs);
  w.key("motion_snap_throughs").value(s.motion_snap_throughs);
  w.key("solve_seconds").value(s.solve_seconds);
  if (!s.ok) w.key("failure").value(s.failure);
  w.end_object().line_break();
  w.key("cables").begin_array();
  for (const CableSpec& c : job.cables) {
    w.begin_object().key("name").value(c.name).key("radius").value(c.radius_m);
    w.key("length").value(c.length_m).key("elements").value(c.elements);
    w.key("node_s").value(cable_node_s(c));
    w.key("attachments").begin_array();
    for (const AttachmentSpec& a : c.attachments) {
      w.begin_object().key("name").value(a.name).key("s").value(a.s_m).key("link").value(a.link);
      w.key("clamp").value(a.tangent_L.has_value()).end_object();
    }
    w.end_array().end_object();
  }
  w.end_array().line_break();
  w.key("embedded_attachments").begin_array();
  for (const EmbeddedAttachment& e : result.embedded_attachments) {
    w.begin_object().key("cable").value(e.cable).key("attachment").value(e.attachment);
    w.key("body").value(e.body).key("clearance").value(e.clearance_m).key("time").value(e.time_s);
    w.end_object();
  }
  w.end_array().line_break();
  w.key("steps").begin_array();
  for (const StepResult& step : result.steps) {
    w.line_break().begin_object();
    w.key("index").value(step.index).key("time").value(step.time_s);
    w.key("phase").value(phase_name(step.phase)).key("progress").value(step.phase_progress);
    w.key("joints").value(step.joints).key("iterations").value(step.iterations);
    w.key("cutbacks").value(step.cutbacks).key("snap_throughs").value(step.snap_throughs);
    w.key("cables").begin_array();
    for (const CableStepResult& c : step.cables) write_cable_step(w, c);
    w.end_array().end_object();
  }
  w.line_break().end_array().line_break();
  w.end_object();
  return w.take() + "\n";
}

RunResult read_results(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  }
  // Comparing, not value(): that throws json's own exception for a non-object or a non-string.
  if (!j.is_object() || !j.contains("schema") || j.at("schema") != kResultsSchema) {
    throw std::runtime_error(path.string() + ": not a " + std::string(kResultsSchema) + " file");
  }
  RunResult result;
  try {
    const json& s = j.at("summary");
    result.summary.ok = s.at("status").get<std::string>() == "ok";
    result.summary.failure = s.value("failure", "");
    result.summary.steps = integer(s.at("steps"));
    result.summary.motion_steps = integer(s.at("motion_steps"));
    result.summary.newton_iterations = integer(s.at("newton_iterations"));
    result.summary.motion_newton_iterations = integer(s.at("motion_newton_iterations"));
    result.summary.cutbacks = integer(s.at("cutbacks"));
    result.summary.unstable_steps = integer_or(s, "unstable_steps", 0);
    result.summary.snap_throughs = integer_or(s, "snap_throughs", 0);
    result.summary.motion_snap_throughs = integer_or(s, "motion_snap_throughs", 0);
    result.summary.solve_seconds = s.at("solve_seconds").get<double>();
    for (const json& e : j.value("embedded_attachments", json::array())) {
      result.embedded_attachments.push_back(
          {e.at("cable").get<std::string>(), e.at("attachment").get<std::string>(),
           e.at("body").get<std::string>(), e.at("clearance").get<double>(),
           e.at("time").get<double>()});
    }
    for (const json& step : j.at("steps")) {
      StepResult r;
      r.index = integer(step.at("index"));
      r.time_s = step.at("time").get<double>();
      r.phase = phase_from(step.at("phase").get<std::string>());
      r.phase_progress = step.value("progress", 1.0);
      r.joints = step.at("joints").get<std::vector<double>>();
      r.iterations = integer(step.at("iterations"));
      r.cutbacks = integer(step.at("cutbacks"));
      r.snap_throughs = integer_or(step, "snap_throughs", 0);
      for (const json& c : step.at("cables")) r.cables.push_back(cable_step_from(c));
      result.steps.push_back(std::move(r));
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  return result;
}

std::string steps_csv(const Job& job, const RunResult& result) {
  std::string out = "index,time_s,phase,iterations,cutbacks";
  for (const CableSpec& c : job.cables) {
    out += fmt::format(",{0}.max_stress_Pa,{0}.min_bend_radius_m,{0}.max_axial_strain,"
                       "{0}.max_contact_line_force_N_m,{0}.max_clamp_force_N", c.name);
  }
  out += "\n";
  for (const StepResult& step : result.steps) {
    out += fmt::format("{},{:.9g},{},{},{}", step.index, step.time_s, phase_name(step.phase),
                       step.iterations, step.cutbacks);
    for (const CableStepResult& c : step.cables) {
      const CableStepWorst w = worst_of(c);
      out += fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", w.max_stress_Pa,
                         w.min_bend_radius_m, w.max_axial_strain, w.max_contact_line_force_N_m,
                         w.max_clamp_force_N);
    }
    out += "\n";
  }
  return out;
}

}  // namespace wiresim
