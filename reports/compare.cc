#include "reports/compare.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace wiresim::reports {
namespace {

using nlohmann::json;

json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  }
}

double number(const json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

double relative_change(double a, double b) {
  if (a == b) return 0.0;  // also equal infinities
  if (!std::isfinite(a) || !std::isfinite(b)) return std::numeric_limits<double>::infinity();
  return a != 0.0 ? (b - a) / std::abs(a) : b - a;
}

// Envelope maximum (or minimum) of one report quantity over the motion.
double envelope(const json& cable, const char* key, bool minimum) {
  double v = minimum ? std::numeric_limits<double>::infinity() : 0.0;
  for (const json& step : cable.at("steps")) {
    const double x = number(step.at(key));
    v = minimum ? std::min(v, x) : std::max(v, x);
  }
  return v;
}

}  // namespace

std::vector<Change> compare_runs(const std::filesystem::path& old_dir,
                                 const std::filesystem::path& new_dir, double tolerance) {
  const json old_results = read_json(old_dir / "results.json");
  const json new_results = read_json(new_dir / "results.json");
  const json old_report = read_json(old_dir / "report.json");
  const json new_report = read_json(new_dir / "report.json");
  std::vector<Change> changes;
  // Inputs: any difference counts.
  for (const json& a : old_results.at("cables")) {
    for (const json& b : new_results.at("cables")) {
      if (a.at("name") != b.at("name")) continue;
      for (const char* key : {"length", "radius", "elements"}) {
        const double x = a.at(key).get<double>();
        const double y = b.at(key).get<double>();
        if (x != y) changes.push_back({a.at("name"), key, x, y, relative_change(x, y), false});
      }
    }
  }
  // Results: envelopes over the motion, beyond the tolerance.
  struct Quantity {
    const char* key;
    bool minimum;  // smaller is worse
  };
  const Quantity quantities[] = {{"max_stress", false},        {"max_strain", false},
                                 {"min_bend_radius", true},    {"max_contact_force", false},
                                 {"max_clamp_force", false},   {"max_clamp_moment", false},
                                 {"max_tautness", false}};
  for (const json& a : old_report.at("cables")) {
    for (const json& b : new_report.at("cables")) {
      if (a.at("name") != b.at("name")) continue;
      for (const Quantity& q : quantities) {
        const double x = envelope(a, q.key, q.minimum);
        const double y = envelope(b, q.key, q.minimum);
        const double rel = relative_change(x, y);
        if (!(std::abs(rel) > tolerance)) continue;
        const bool worse = q.minimum ? y < x : y > x;
        changes.push_back({a.at("name"), q.key, x, y, rel, worse});
      }
    }
  }
  const double old_iterations = old_results.at("summary").value("iterations_per_motion_step", 0.0);
  const double new_iterations = new_results.at("summary").value("iterations_per_motion_step", 0.0);
  const double rel = relative_change(old_iterations, new_iterations);
  if (std::abs(rel) > std::max(tolerance, 0.05)) {  // solver effort: only a real change matters
    changes.push_back({"", "iterations_per_motion_step", old_iterations, new_iterations, rel,
                       new_iterations > old_iterations});
  }
  return changes;
}

std::string describe(const Change& c) {
  return fmt::format("{:6} {}{}: {:.6g} -> {:.6g} ({:+.3g} %)", c.worse ? "WORSE" : "changed",
                     c.cable.empty() ? "" : "cable '" + c.cable + "' ", c.quantity, c.old_value,
                     c.new_value, 100.0 * c.relative);
}

}  // namespace wiresim::reports
