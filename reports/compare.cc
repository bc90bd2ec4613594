#include "reports/compare.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "sim/job_json.h"
#include "sim/results_json.h"

namespace wiresim::reports {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <typename Json>
Json parse_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CompareError(path.string() + ": cannot be read");
  try {
    return Json::parse(in);
  } catch (const std::exception& e) {
    throw CompareError(path.string() + ": not valid JSON: " + e.what());
  }
}

// A value of a JSON document that knows its file and key path, so that a hand-edited or
// truncated file is reported as "FILE: KEY.PATH: expected a number, got a string".
class Node {
 public:
  Node(const std::filesystem::path* file, const json* value, std::string path)
      : file_(file), value_(value), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw CompareError(
        fmt::format("{}: {}{}", file_->string(), path_.empty() ? "" : path_ + ": ", message));
  }
  [[nodiscard]] const json& raw() const { return *value_; }
  [[nodiscard]] bool has(const char* key) const {
    return value_->is_object() && value_->contains(key);
  }
  [[nodiscard]] Node at(const char* key) const {
    if (!value_->is_object()) expected("an object");
    const auto it = value_->find(key);
    if (it == value_->end()) fail(fmt::format("missing key '{}'", key));
    return Node(file_, &*it, path_.empty() ? key : path_ + "." + key);
  }
  [[nodiscard]] std::vector<Node> items() const {
    if (!value_->is_array()) expected("an array");
    std::vector<Node> out;
    for (size_t i = 0; i < value_->size(); ++i) {
      out.emplace_back(file_, &(*value_)[i], fmt::format("{}[{}]", path_, i));
    }
    return out;
  }
  [[nodiscard]] double number() const {
    if (!value_->is_number()) expected("a number");
    return value_->get<double>();
  }
  // null is +infinity (JSON has none: a straight cable's bend radius).
  [[nodiscard]] double number_or_infinity() const {
    if (value_->is_null()) return kInf;
    return number();
  }
  [[nodiscard]] int integer() const {
    if (!value_->is_number_integer()) expected("an integer");
    const auto v = value_->get<long long>();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      fail(fmt::format("{} is out of range", v));
    }
    return static_cast<int>(v);
  }
  [[nodiscard]] std::string string() const {
    if (!value_->is_string()) expected("a string");
    return value_->get<std::string>();
  }
  [[nodiscard]] bool boolean() const {
    if (!value_->is_boolean()) expected("true or false");
    return value_->get<bool>();
  }

 private:
  [[noreturn]] void expected(const char* what) const {
    fail(fmt::format(
        "expected {}, got {}", what,
        value_->is_null() ? std::string("null") : std::string("a ") + value_->type_name()));
  }
  const std::filesystem::path* file_;
  const json* value_;
  std::string path_;
};

struct Check {
  std::string cable;
  std::string limit;
  CheckStatus status = CheckStatus::kNotEvaluated;
  std::string description;
};

struct Cable {
  std::string name;
  std::array<std::optional<WorstValue>, kQuantities.size()> worst;
  BaselineCable series;
};

// One guide, ring or retraction device of report.json "sliding".
struct Sliding {
  std::string cable;
  std::string attachment;
  std::array<std::optional<WorstValue>, kSlidingQuantities.size()> extremes;
};

// What compare reads of one run's report.json.
struct Report {
  std::vector<Check> checks;
  std::vector<Cable> cables;
  std::vector<Sliding> sliding;  // none in reports of jobs without, or from before them
};

CheckStatus status_from(const Node& check) {
  if (!check.has("status")) {  // reports from before verdicts had three states
    return check.at("passed").boolean() ? CheckStatus::kPassed : CheckStatus::kFailed;
  }
  const Node status = check.at("status");
  const std::string s = status.string();
  if (s == "passed") return CheckStatus::kPassed;
  if (s == "failed") return CheckStatus::kFailed;
  if (s == "not_evaluated") return CheckStatus::kNotEvaluated;
  status.fail("expected \"passed\", \"failed\" or \"not_evaluated\", got \"" + s + "\"");
}

std::string number_text(double x, const std::string& unit) {
  if (std::isinf(x) && x > 0) return "none (straight)";
  if (unit == "Pa") return fmt::format("{:.4g} MPa", x * 1e-6);
  return unit.empty() ? fmt::format("{:.4g}", x) : fmt::format("{:.4g} {}", x, unit);
}

// The line describe(LimitCheck) would print, from a report.json check.
std::string check_text(const Node& check, CheckStatus status) {
  const std::string unit = check.at("unit").string();
  const std::string limit = number_text(check.at("limit_value").number(), unit);
  std::string text = fmt::format("limit {}", limit);
  const int step = check.at("step").integer();
  if (step >= 0) {
    text += fmt::format("; worst {} at step {}, t = {:.3f} s, s = {:.3f} m",
                        number_text(check.at("worst_value").number_or_infinity(), unit), step,
                        check.at("time").number(), check.at("s").number());
  }
  if (status == CheckStatus::kNotEvaluated && check.has("reason")) {
    text += "; not evaluated: " + check.at("reason").string();
  }
  return text;
}

Report read_report(const std::filesystem::path& path) {
  const json doc = parse_file<json>(path);
  const Node root(&path, &doc, "");
  if (!doc.is_object() || doc.value("schema", "") != "wiresim.report/1") {
    root.fail("not a wiresim.report/1 file");
  }
  Report report;
  std::set<std::pair<std::string, std::string>> seen_checks;
  for (const Node& c : root.at("checks").items()) {
    Check check;
    check.cable = c.at("cable").string();
    check.limit = c.at("limit").string();
    check.status = status_from(c);
    check.description = check_text(c, check.status);
    if (!seen_checks.insert({check.cable, check.limit}).second) {
      c.fail(fmt::format("a second check of {} on cable '{}'", check.limit, check.cable));
    }
    report.checks.push_back(std::move(check));
  }
  std::set<std::string> names;
  for (const Node& c : root.at("cables").items()) {
    Cable cable;
    cable.name = c.at("name").string();
    if (!names.insert(cable.name).second) c.fail("a second cable named '" + cable.name + "'");
    cable.series.name = cable.name;
    for (const Node& step : c.at("steps").items()) {
      std::array<double, kQuantities.size()> values{};
      for (size_t q = 0; q < kQuantities.size(); ++q) {
        values[q] =
            step.has(kQuantities[q].key) ? step.at(kQuantities[q].key).number_or_infinity() : kNaN;
      }
      const double time = step.at("time").number();
      const int index = step.at("step").integer();
      cable.series.steps.emplace_back(time, values);
      if (step.has("end_to_end_twist")) {
        cable.series.end_to_end_twist_rad.emplace_back(time, step.at("end_to_end_twist").number());
      }
      // Reports from before `worst` existed: the envelope from the steps (no arc length).
      if (c.has("worst")) continue;
      for (size_t q = 0; q < kQuantities.size(); ++q) {
        const double v = values[q];
        if (std::isnan(v)) continue;
        std::optional<WorstValue>& w = cable.worst[q];
        if (!w || (kQuantities[q].minimum ? v < w->value : v > w->value)) {
          w = WorstValue{v, index, time, std::nullopt, ""};
        }
      }
    }
    if (c.has("worst")) {
      const Node worst = c.at("worst");
      if (!worst.raw().is_object()) worst.fail("expected an object");
      for (size_t q = 0; q < kQuantities.size(); ++q) {
        if (!worst.has(kQuantities[q].key)) continue;
        const Node w = worst.at(kQuantities[q].key);
        cable.worst[q] =
            WorstValue{w.at("value").number_or_infinity(), w.at("step").integer(),
                       w.at("time").number(), w.at("s").number(), w.at("where").string()};
      }
    }
    report.cables.push_back(std::move(cable));
  }
  if (root.has("sliding")) {
    for (const Node& x : root.at("sliding").items()) {
      Sliding sliding;
      sliding.cable = x.at("cable").string();
      sliding.attachment = x.at("attachment").string();
      for (size_t q = 0; q < kSlidingQuantities.size(); ++q) {
        // Absent (stroke and pull of a guide) or null (no motion step): not compared.
        if (!x.has(kSlidingQuantities[q].key) || x.at(kSlidingQuantities[q].key).raw().is_null()) {
          continue;
        }
        const Node e = x.at(kSlidingQuantities[q].key);
        sliding.extremes[q] = WorstValue{e.at("value").number(), e.at("step").integer(),
                                         e.at("time").number(), std::nullopt, sliding.attachment};
      }
      report.sliding.push_back(std::move(sliding));
    }
  }
  return report;
}

RunResult read_results_checked(const std::filesystem::path& path) {
  try {
    return read_results(path).run;
  } catch (const std::exception& e) {
    throw CompareError(e.what());  // names the file
  }
}

// The job.json of a run; nullopt for a run from before job.json existed.
std::optional<ordered_json> read_job(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  ordered_json doc = parse_file<ordered_json>(path);
  const auto fail = [&](const std::string& message) {
    throw CompareError(fmt::format("{}: {}", path.string(), message));
  };
  if (!doc.is_object() || !doc.contains("schema") || doc["schema"] != kJobSchema) {
    fail(fmt::format("not a {} file", kJobSchema));
  }
  // The units say what every length and angle means: without them nothing can be compared.
  const auto unit = [&](const char* key, std::initializer_list<const char*> allowed) {
    const ordered_json& units = doc["units"];
    const auto it = units.find(key);
    if (it != units.end() && it->is_string()) {
      for (const char* a : allowed) {
        if (*it == a) return;
      }
    }
    fail(fmt::format("units.{}: expected one of {}, got {}", key, fmt::join(allowed, ", "),
                     it == units.end() ? "nothing" : it->dump()));
  };
  if (!doc.contains("units") || !doc["units"].is_object()) fail("units: expected an object");
  unit("length", {"m", "mm"});
  unit("angle", {"deg", "rad"});
  if (!doc.contains("cables") || !doc["cables"].is_array()) fail("cables: expected an array");
  return doc;
}

std::string value_text(const ordered_json& v) {
  return v.dump();
}

void diff(const ordered_json& a, const ordered_json& b, const std::string& path,
          const ordered_json& old_doc, const ordered_json& new_doc,
          std::vector<InputDifference>& out) {
  const auto add = [&](const std::string& key_path, const ordered_json* x, const ordered_json* y) {
    out.push_back({key_path, x ? value_text(*x) : "(absent)", y ? value_text(*y) : "(absent)",
                   x ? job_value_unit(old_doc, key_path) : "",
                   y ? job_value_unit(new_doc, key_path) : ""});
  };
  // A limit added to the format later (min_cable_clearance) is absent from older job.json files:
  // there, absent and null both mean "not checked".
  const bool limits = path == "limits" || path.ends_with(".limits");
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, x] : a.items()) {
      if (path.empty() && key == "schema") continue;
      const std::string child = path.empty() ? key : path + "." + key;
      if (b.contains(key)) {
        diff(x, b[key], child, old_doc, new_doc, out);
      } else if (!(limits && x.is_null())) {
        add(child, &x, nullptr);
      }
    }
    for (const auto& [key, y] : b.items()) {
      if (!a.contains(key) && !(limits && y.is_null())) {
        add(path.empty() ? key : path + "." + key, nullptr, &y);
      }
    }
  } else if (a.is_array() && b.is_array()) {
    for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
      const std::string child = fmt::format("{}[{}]", path, i);
      if (i < a.size() && i < b.size()) {
        diff(a[i], b[i], child, old_doc, new_doc, out);
      } else {
        add(child, i < a.size() ? &a[i] : nullptr, i < b.size() ? &b[i] : nullptr);
      }
    }
  } else if (a != b) {
    add(path, &a, &b);
  }
}

double relative_change(double a, double b) {
  if (a == b) return 0.0;  // also equal infinities
  if (!std::isfinite(a) || !std::isfinite(b) || a == 0.0) return b > a ? kInf : -kInf;
  return (b - a) / std::abs(a);
}

int rank(const std::optional<CheckStatus>& s) {
  // A verdict, even a failing one, tells more than none.
  if (!s) return -1;
  switch (*s) {
    case CheckStatus::kPassed:
      return 2;
    case CheckStatus::kFailed:
      return 1;
    case CheckStatus::kNotEvaluated:
      return 0;
  }
  return 0;
}

// Checks of the cables both runs have, matched by cable and limit.
void compare_verdicts(const Report& a, const Report& b, RunComparison& out) {
  const auto shared = [&](const Check& c) {
    return std::find(out.only_in_old.begin(), out.only_in_old.end(), c.cable) ==
               out.only_in_old.end() &&
           std::find(out.only_in_new.begin(), out.only_in_new.end(), c.cable) ==
               out.only_in_new.end();
  };
  std::map<std::pair<std::string, std::string>, const Check*> old_checks;
  for (const Check& c : a.checks) old_checks[{c.cable, c.limit}] = &c;
  std::set<std::pair<std::string, std::string>> matched;
  for (const Check& c : b.checks) {
    if (!shared(c)) continue;
    const auto it = old_checks.find({c.cable, c.limit});
    const std::optional<CheckStatus> before =
        it == old_checks.end() ? std::nullopt : std::optional<CheckStatus>(it->second->status);
    matched.insert({c.cable, c.limit});
    if (before == c.status) continue;
    VerdictChange v{c.cable, c.limit, before, c.status, c.description, false, false};
    if (!before) {
      v.worse = c.status != CheckStatus::kPassed;  // a new limit that does not hold
    } else {
      v.worse = rank(c.status) < rank(before);
      v.better = rank(c.status) > rank(before);
    }
    out.verdicts.push_back(v);
  }
  for (const Check& c : a.checks) {
    if (shared(c) && matched.count({c.cable, c.limit}) == 0) {
      out.verdicts.push_back(
          {c.cable, c.limit, c.status, std::nullopt, c.description, false, false});
    }
  }
  std::stable_sort(
      out.verdicts.begin(), out.verdicts.end(),
      [](const VerdictChange& x, const VerdictChange& y) { return x.worse > y.worse; });
}

void compare_results(const Report& a, const Report& b, double tolerance, RunComparison& out) {
  for (const Cable& new_cable : b.cables) {
    const auto old_cable = std::find_if(a.cables.begin(), a.cables.end(),
                                        [&](const Cable& c) { return c.name == new_cable.name; });
    if (old_cable == a.cables.end()) continue;
    for (size_t q = 0; q < kQuantities.size(); ++q) {
      const std::optional<WorstValue>& x = old_cable->worst[q];
      const std::optional<WorstValue>& y = new_cable.worst[q];
      if (!x || !y) continue;  // no motion step on one side: the run status says why
      const double rel = relative_change(x->value, y->value);
      if (!(std::abs(rel) > tolerance)) continue;
      const bool worse = kQuantities[q].minimum ? y->value < x->value : y->value > x->value;
      out.results.push_back({new_cable.name, "", &kQuantities[q], *x, *y, rel, worse});
    }
  }
  // Guides, rings and retraction devices both runs have, matched by cable and attachment.
  for (const Sliding& y : b.sliding) {
    const auto x = std::find_if(a.sliding.begin(), a.sliding.end(), [&](const Sliding& s) {
      return s.cable == y.cable && s.attachment == y.attachment;
    });
    if (x == a.sliding.end()) continue;
    for (size_t q = 0; q < kSlidingQuantities.size(); ++q) {
      if (!x->extremes[q] || !y.extremes[q]) continue;
      const double old_value = x->extremes[q]->value;
      const double new_value = y.extremes[q]->value;
      const double rel = relative_change(old_value, new_value);
      if (!(std::abs(rel) > tolerance)) continue;
      const bool worse =
          kSlidingQuantities[q].minimum ? new_value < old_value : new_value > old_value;
      out.results.push_back({y.cable, y.attachment, &kSlidingQuantities[q], *x->extremes[q],
                             *y.extremes[q], rel, worse});
    }
  }
  std::stable_sort(out.results.begin(), out.results.end(),
                   [](const ResultChange& x, const ResultChange& y) { return x.worse > y.worse; });
}

void compare_solver(const RunSummary& a, const RunSummary& b, RunComparison& out) {
  const auto per_step = [](const RunSummary& s) {
    return s.motion_steps > 0 ? double(s.motion_newton_iterations) / s.motion_steps : 0.0;
  };
  const auto add = [&](const char* name, const char* unit, double x, double y) {
    if (x != y) out.solver.push_back({name, unit, x, y});
  };
  add("Newton iterations", "", a.newton_iterations, b.newton_iterations);
  add("Newton iterations per motion step", "", per_step(a), per_step(b));
  add("cutbacks", "", a.cutbacks, b.cutbacks);
  add("snap-throughs", "", a.snap_throughs, b.snap_throughs);
  add("snap-throughs in the motion", "", a.motion_snap_throughs, b.motion_snap_throughs);
  add("unstable steps", "", a.unstable_steps, b.unstable_steps);
  add("steps near a critical point", "", a.critical_steps, b.critical_steps);
  add("bifurcations", "", a.bifurcations, b.bifurcations);
  add("motion steps", "", a.motion_steps, b.motion_steps);
  // Wall time varies from run to run on the same machine: only a real change is worth a line.
  const double dt = std::abs(b.solve_seconds - a.solve_seconds);
  if (dt > std::max(0.25 * a.solve_seconds, 0.05)) {
    out.solver.push_back({"solve time", "s", a.solve_seconds, b.solve_seconds});
  }
}

// The old run's twist angle along cable c at its largest-|twist rate| step.
void add_twist_along_cable(const RunResult& old_results, size_t c, BaselineCable& cable) {
  const StepResult* worst = nullptr;
  double worst_rate = -kInf;
  for (const StepResult& step : old_results.steps) {
    if (step.phase != Phase::kMotion || c >= step.cables.size()) continue;
    for (const SectionSample& s : step.cables[c].sections) {
      if (std::abs(s.twist_rate_radpm) > worst_rate) {
        worst_rate = std::abs(s.twist_rate_radpm);
        worst = &step;
      }
    }
  }
  if (worst == nullptr) return;
  cable.worst_twist_step = worst->index;
  cable.worst_twist_time_s = worst->time_s;
  for (const SectionSample& s : worst->cables[c].sections) {
    cable.twist_angle_rad.emplace_back(s.s_m, s.twist_angle_rad);
  }
}

// The old run along each cable at its largest-stress step, for the overlay plots.
void add_along_cable(const RunResult& old_results, RunComparison& out) {
  for (size_t c = 0; c < out.old_cables.size(); ++c) {
    BaselineCable& cable = out.old_cables[c];
    const StepResult* worst = nullptr;
    double worst_stress = -kInf;
    for (const StepResult& step : old_results.steps) {
      if (step.phase != Phase::kMotion || c >= step.cables.size()) continue;
      for (const SectionSample& s : step.cables[c].sections) {
        if (s.stress_max_Pa > worst_stress) {
          worst_stress = s.stress_max_Pa;
          worst = &step;
        }
      }
    }
    if (worst == nullptr) continue;
    cable.worst_stress_step = worst->index;
    cable.worst_stress_time_s = worst->time_s;
    for (const SectionSample& s : worst->cables[c].sections) {
      cable.stress_Pa.emplace_back(s.s_m, s.stress_max_Pa);
      cable.curvature_1_m.emplace_back(s.s_m, s.curvature_1_m);
    }
    for (const ContactResult& k : worst->cables[c].contact) {
      cable.contact_N_m.emplace_back(k.s_m, k.line_force_N_m);
    }
    std::sort(cable.contact_N_m.begin(), cable.contact_N_m.end());
    add_twist_along_cable(old_results, c, cable);
  }
}

std::string where_text(const WorstValue& w) {
  if (w.step < 0) return "";
  std::string text = fmt::format("step {}, t = {:.3f} s", w.step, w.time_s);
  if (w.s_m) text += fmt::format(", s = {:.3f} m", *w.s_m);
  if (!w.where.empty()) text += fmt::format(" ({})", w.where);
  return text;
}

std::string relative_text(double rel) {
  if (std::isinf(rel)) return rel > 0 ? "up from 0 or none" : "down to 0 or none";
  return fmt::format("{:+.3g} %", 100.0 * rel);
}

std::string with_unit(const std::string& value, const std::string& unit) {
  return unit.empty() || value == "(absent)" ? value : value + " " + unit;
}

}  // namespace

bool RunComparison::worse() const {
  if (old_status == "ok" && new_status != "ok") return true;
  for (const VerdictChange& v : verdicts) {
    if (v.worse) return true;
  }
  for (const ResultChange& r : results) {
    if (r.worse) return true;
  }
  return false;
}

bool RunComparison::changed() const {
  return !inputs.empty() || !only_in_old.empty() || !only_in_new.empty() ||
         old_status != new_status || !verdicts.empty() || !results.empty();
}

const BaselineCable* RunComparison::old_cable(const std::string& name) const {
  for (const BaselineCable& c : old_cables) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

RunComparison compare_runs(const std::filesystem::path& old_dir,
                           const std::filesystem::path& new_dir, const CompareOptions& options) {
  if (!std::isfinite(options.tolerance) || options.tolerance < 0.0) {
    throw CompareError(
        fmt::format("the tolerance must be a finite number >= 0 (a relative change), got {}",
                    options.tolerance));
  }
  for (const std::filesystem::path& dir : {old_dir, new_dir}) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      throw CompareError(dir.string() + ": no such directory (the output directory of a run)");
    }
  }
  RunComparison out;
  out.old_dir = old_dir;
  out.new_dir = new_dir;
  out.tolerance = options.tolerance;
  try {
    const std::optional<ordered_json> old_job = read_job(old_dir / "job.json");
    const std::optional<ordered_json> new_job = read_job(new_dir / "job.json");
    const RunResult old_results = read_results_checked(old_dir / "results.json");
    const RunResult new_results = read_results_checked(new_dir / "results.json");
    const Report old_report = read_report(old_dir / "report.json");
    const Report new_report = read_report(new_dir / "report.json");

    if (old_job && new_job) {
      diff(*old_job, *new_job, "", *old_job, *new_job, out.inputs);
    } else {
      out.inputs_not_compared = fmt::format(
          "{} has no job.json (a run from before wiresim wrote it), so the inputs cannot be "
          "compared",
          (old_job ? new_dir : old_dir).string());
    }
    for (const Cable& c : old_report.cables) {
      if (std::none_of(new_report.cables.begin(), new_report.cables.end(),
                       [&](const Cable& n) { return n.name == c.name; })) {
        out.only_in_old.push_back(c.name);
      }
    }
    for (const Cable& c : new_report.cables) {
      if (std::none_of(old_report.cables.begin(), old_report.cables.end(),
                       [&](const Cable& o) { return o.name == c.name; })) {
        out.only_in_new.push_back(c.name);
      }
    }
    if (!options.allow_missing && (!out.only_in_old.empty() || !out.only_in_new.empty())) {
      std::string names;
      for (const std::string& n : out.only_in_old) {
        names += fmt::format("{}'{}' only in {}", names.empty() ? "" : ", ", n, old_dir.string());
      }
      for (const std::string& n : out.only_in_new) {
        names += fmt::format("{}'{}' only in {}", names.empty() ? "" : ", ", n, new_dir.string());
      }
      throw CompareError("the runs have different cables (matched by name): " + names +
                         "; --allow-missing compares the cables they share");
    }
    out.old_status = old_results.summary.ok ? "ok" : "failed";
    out.new_status = new_results.summary.ok ? "ok" : "failed";
    out.new_failure = new_results.summary.failure;
    compare_verdicts(old_report, new_report, out);
    compare_results(old_report, new_report, options.tolerance, out);
    compare_solver(old_results.summary, new_results.summary, out);
    for (const Cable& c : old_report.cables) out.old_cables.push_back(c.series);
    add_along_cable(old_results, out);
  } catch (const CompareError&) {
    throw;
  } catch (const std::exception& e) {
    // Anything else a strange file can provoke is still a file that cannot be compared.
    throw CompareError(fmt::format("{} and {} cannot be compared: {}", old_dir.string(),
                                   new_dir.string(), e.what()));
  }
  return out;
}

std::vector<std::string> describe(const RunComparison& c) {
  std::vector<std::string> lines;
  const auto label = [](bool worse, bool better) {
    return worse ? "WORSE " : better ? "BETTER" : "note  ";
  };
  for (const VerdictChange& v : c.verdicts) {
    const std::string from = v.old_status ? status_label(*v.old_status) : "(no such check)";
    const std::string to = v.new_status ? status_label(*v.new_status) : "(no longer checked)";
    lines.push_back(fmt::format("{} cable '{}' {}: {} -> {} ({})", label(v.worse, v.better),
                                v.cable, v.limit, from, to, v.new_description));
  }
  if (c.old_status != c.new_status) {
    const bool worse = c.old_status == "ok";
    lines.push_back(fmt::format("{} run: {} -> {}{}", label(worse, !worse), c.old_status,
                                c.new_status, worse ? " (" + c.new_failure + ")" : ""));
  }
  for (const ResultChange& r : c.results) {
    const std::string unit = r.quantity->unit;
    const std::string now = where_text(r.new_worst);
    const std::string was = where_text(r.old_worst);
    lines.push_back(fmt::format(
        "{} cable '{}' {}: {} -> {} ({}); worst at {}", label(r.worse, !r.worse), r.cable,
        r.attachment.empty() ? std::string(r.quantity->key)
                             : fmt::format("'{}' {}", r.attachment, r.quantity->key),
        number_text(r.old_worst.value, unit), number_text(r.new_worst.value, unit),
        relative_text(r.relative), now == was ? now + " in both runs" : now + ", was at " + was));
  }
  for (const std::string& n : c.only_in_old) {
    lines.push_back(fmt::format("note   cable '{}' is only in {}", n, c.old_dir.string()));
  }
  for (const std::string& n : c.only_in_new) {
    lines.push_back(fmt::format("note   cable '{}' is only in {}", n, c.new_dir.string()));
  }
  if (!c.inputs_not_compared.empty()) {
    lines.push_back("note   " + c.inputs_not_compared);
  }
  for (const InputDifference& d : c.inputs) {
    const bool same_unit = d.old_unit == d.new_unit;
    lines.push_back(fmt::format("input  {}: {} -> {}", d.key_path,
                                same_unit ? d.old_value : with_unit(d.old_value, d.old_unit),
                                with_unit(d.new_value, d.new_unit)));
  }
  for (const SolverChange& s : c.solver) {
    lines.push_back(fmt::format("info   {}: {:.4g}{} -> {:.4g}{} (solver statistics, not a result)",
                                s.quantity, s.old_value, s.unit.empty() ? "" : " " + s.unit,
                                s.new_value, s.unit.empty() ? "" : " " + s.unit));
  }
  if (!c.changed()) {
    lines.push_back(fmt::format("no change: {}no result moved by more than a relative {:.3g}",
                                c.inputs_not_compared.empty() ? "the inputs are the same and " : "",
                                c.tolerance));
  } else {
    int worse = 0;
    int better = 0;
    for (const VerdictChange& v : c.verdicts) {
      worse += v.worse ? 1 : 0;
      better += v.better ? 1 : 0;
    }
    for (const ResultChange& r : c.results) (r.worse ? worse : better) += 1;
    if (c.old_status != c.new_status) (c.old_status == "ok" ? worse : better) += 1;
    lines.push_back(fmt::format("{} worse, {} better, {} input{} differ{}", worse, better,
                                c.inputs.size(), c.inputs.size() == 1 ? "" : "s",
                                c.inputs.size() == 1 ? "s" : ""));
  }
  return lines;
}

}  // namespace wiresim::reports
