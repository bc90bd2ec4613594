#include "sim/results_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "sim/step_metrics.h"

namespace wiresim {
namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3d vec(const json& j) {
  return Eigen::Vector3d(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

// JSON has no infinity: a straight cable's bend radius is written as null.
json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
double from_null(const json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

Phase phase_from(const std::string& name) {
  if (name == "init") return Phase::kInit;
  if (name == "weight") return Phase::kWeight;
  if (name == "motion") return Phase::kMotion;
  throw std::runtime_error("unknown phase '" + name + "'");
}

json cable_step_json(const CableStepResult& c) {
  json nodes = json::array();
  json tangents = json::array();
  for (const auto& p : c.nodes_W) nodes.push_back(vec(p));
  for (const auto& t : c.tangents_W) tangents.push_back(vec(t));
  json reactions = json::array();
  for (const ReactionResult& r : c.reactions) {
    reactions.push_back({{"attachment", r.attachment}, {"force", vec(r.force_N)},
                         {"moment", vec(r.moment_Nm)}});
  }
  json contact = json::array();
  for (const ContactResult& k : c.contact) {
    contact.push_back({{"element", k.element}, {"gauss_point", k.gauss_point}, {"s", k.s_m},
                       {"gap", k.gap_m}, {"line_force", k.line_force_N_m},
                       {"weight", k.weight_m}, {"body", k.body}, {"point", vec(k.point_W)},
                       {"normal", vec(k.normal_W)}});
  }
  json sections = json::array();
  for (const SectionSample& s : c.sections) {
    sections.push_back({{"s", s.s_m}, {"axial_strain", s.axial_strain},
                        {"curvature", s.curvature_1_m}, {"axial_force", s.axial_force_N},
                        {"bending_moment", s.bending_moment_Nm},
                        {"bend_radius", finite_or_null(s.bend_radius_m)},
                        {"stress_axial", s.stress_axial_Pa}, {"stress_bending", s.stress_bending_Pa},
                        {"stress_max", s.stress_max_Pa}});
  }
  return {{"nodes", nodes},
          {"tangents", tangents},
          {"reactions", reactions},
          {"contact", contact},
          {"sections", sections},
          {"iterations", c.iterations},
          {"cutbacks", c.cutbacks},
          {"snap_throughs", c.snap_throughs},
          {"negative_eigenvalues", c.negative_eigenvalues}};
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
    x.element = k.at("element").get<int>();
    x.gauss_point = k.at("gauss_point").get<int>();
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
  c.iterations = j.at("iterations").get<int>();
  c.cutbacks = j.at("cutbacks").get<int>();
  c.snap_throughs = j.value("snap_throughs", 0);
  c.negative_eigenvalues = j.at("negative_eigenvalues").get<int>();
  return c;
}

}  // namespace

json results_to_json(const Job& job, const RunResult& result) {
  const RunSummary& s = result.summary;
  json summary = {{"status", s.ok ? "ok" : "failed"},
                  {"steps", s.steps},
                  {"motion_steps", s.motion_steps},
                  {"newton_iterations", s.newton_iterations},
                  {"motion_newton_iterations", s.motion_newton_iterations},
                  {"iterations_per_motion_step",
                   s.motion_steps > 0 ? double(s.motion_newton_iterations) / s.motion_steps : 0.0},
                  {"cutbacks", s.cutbacks},
                  {"unstable_steps", s.unstable_steps},
                  {"snap_throughs", s.snap_throughs},
                  {"motion_snap_throughs", s.motion_snap_throughs},
                  {"solve_seconds", s.solve_seconds}};
  if (!s.ok) summary["failure"] = s.failure;
  json cables = json::array();
  for (const CableSpec& c : job.cables) {
    json attachments = json::array();
    for (const AttachmentSpec& a : c.attachments) {
      attachments.push_back({{"name", a.name}, {"s", a.s_m}, {"link", a.link},
                             {"clamp", a.tangent_L.has_value()}});
    }
    cables.push_back({{"name", c.name}, {"radius", c.radius_m}, {"length", c.length_m},
                      {"elements", c.elements}, {"attachments", attachments}});
  }
  json steps = json::array();
  for (const StepResult& step : result.steps) {
    json step_cables = json::array();
    for (const CableStepResult& c : step.cables) step_cables.push_back(cable_step_json(c));
    steps.push_back({{"index", step.index},
                     {"time", step.time_s},
                     {"phase", phase_name(step.phase)},
                     {"progress", step.phase_progress},
                     {"joints", step.joints},
                     {"iterations", step.iterations},
                     {"cutbacks", step.cutbacks},
                     {"snap_throughs", step.snap_throughs},
                     {"cables", step_cables}});
  }
  return {{"schema", kResultsSchema},
          {"job", {{"name", job.name}, {"path", job.path.string()},
                   {"angle_unit", job.angles_in_degrees ? "deg" : "rad"}}},
          {"summary", summary},
          {"cables", cables},
          {"steps", steps}};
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
  if (j.value("schema", "") != kResultsSchema) {
    throw std::runtime_error(path.string() + ": not a " + std::string(kResultsSchema) + " file");
  }
  RunResult result;
  try {
    const json& s = j.at("summary");
    result.summary.ok = s.at("status").get<std::string>() == "ok";
    result.summary.failure = s.value("failure", "");
    result.summary.steps = s.at("steps").get<int>();
    result.summary.motion_steps = s.at("motion_steps").get<int>();
    result.summary.newton_iterations = s.at("newton_iterations").get<int>();
    result.summary.motion_newton_iterations = s.at("motion_newton_iterations").get<int>();
    result.summary.cutbacks = s.at("cutbacks").get<int>();
    result.summary.unstable_steps = s.value("unstable_steps", 0);
    result.summary.snap_throughs = s.value("snap_throughs", 0);
    result.summary.motion_snap_throughs = s.value("motion_snap_throughs", 0);
    result.summary.solve_seconds = s.at("solve_seconds").get<double>();
    for (const json& step : j.at("steps")) {
      StepResult r;
      r.index = step.at("index").get<int>();
      r.time_s = step.at("time").get<double>();
      r.phase = phase_from(step.at("phase").get<std::string>());
      r.phase_progress = step.value("progress", 1.0);
      r.joints = step.at("joints").get<std::vector<double>>();
      r.iterations = step.at("iterations").get<int>();
      r.cutbacks = step.at("cutbacks").get<int>();
      r.snap_throughs = step.value("snap_throughs", 0);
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
