#include "reports/documents.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "reports/cable_clearance_summary.h"
#include "reports/critical_points.h"
#include "reports/html_parts.h"
#include "reports/sliding_summary.h"
#include "reports/twist_plots.h"
#include "reports/twist_summary.h"
#include "sim/results_json.h"

namespace wiresim::reports {
namespace {

using nlohmann::json;

json finite_or_null(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

std::string fmt_value(double x, const std::string& unit) {
  if (!std::isfinite(x)) return "none";
  return unit.empty() ? fmt::format("{:.4g}", x) : fmt::format("{:.4g} {}", x, unit);
}

// "" without snap-throughs in the motion, else " (motion: t = 1.250 s, 4.100 s)": the times a
// loop jumped on the robot, worth a look at the frames.
std::string motion_snap_through_times(const RunResult& result) {
  std::string times;
  for (const StepResult& step : result.steps) {
    if (step.phase != Phase::kMotion || step.snap_throughs == 0) continue;
    times += fmt::format("{}{:.3f} s", times.empty() ? "" : ", ", step.time_s);
  }
  return times.empty() ? "" : " (motion: t = " + times + ")";
}

// The columns of one check in the report tables: "—" where a value does not exist.
struct Cells {
  std::string margin;
  std::string step;
  std::string time;
  std::string s;
  std::string note;
};

Cells table_cells(const LimitCheck& c) {
  Cells cells{"—", "—", "—", "—", ""};
  if (c.step >= 0) {
    cells.step = std::to_string(c.step);
    cells.time = fmt::format("{:.3f}", c.time_s);
    cells.s = fmt::format("{:.3f}", c.s_m);
  }
  if (c.status == CheckStatus::kNotEvaluated) {
    cells.note = c.reason;
    if (c.step >= 0) cells.note += " (worst, step, time and s are over the converged steps)";
  } else if (std::isfinite(c.margin)) {  // a clearance limit of 0 has no relative margin
    cells.margin = fmt::format("{:.1f} %", 100.0 * c.margin);
  }
  if (c.status != CheckStatus::kNotEvaluated) cells.note = c.note;
  return cells;
}

// "worst", and for the stress what it measures: since the rod with torsion it combines normal
// and shear stress, which a reader of "max_stress" would not guess. After the limit's key, so
// that lines keep the form "<cable> <limit>: worst ..." that scripts look for.
// A check's value as sentences and tables show it: in the unit the job writes the limit in.
std::string shown(const LimitCheck& c, double si_value) {
  return fmt_value(si_value * c.display_scale, c.display_unit.empty() ? c.unit : c.display_unit);
}

// The summary's twist lines (largest twist rate and torque with step, time and place) of every
// cable with torsion, as a list: they are reported whether or not a twist limit is set.
std::string twist_markdown(const Report& report) {
  std::string md;
  for (size_t i = 0; i < report.job.cables.size(); ++i) {
    const std::string lines = twist_summary(report, i);
    if (lines.empty()) continue;
    md += fmt::format("\nTwist of cable '{}':\n\n", report.job.cables[i].name);
    size_t start = 0;
    while (start < lines.size()) {
      const size_t end = lines.find('\n', start);
      const std::string line = lines.substr(start, end - start);
      start = end == std::string::npos ? lines.size() : end + 1;
      // "    max twist rate      229.2 deg/m (...)" -> "- max twist rate 229.2 deg/m (...)"
      std::string item;
      for (const char ch : line) {
        if (ch == ' ' && (item.empty() || item.back() == ' ')) continue;
        item += ch;
      }
      md += "- " + item + "\n";
    }
  }
  return md;
}

// Per cable with contact bodies, per body over the motion: the smallest clearance, the deepest
// penetration, the largest total contact force and the largest line force, each with its step.
// None of them depends on a solver setting once the contact tolerance holds (contact.tolerance).
std::string contact_markdown(const Report& report) {
  std::string md;
  for (size_t i = 0; i < report.job.cables.size() && i < report.metrics.size(); ++i) {
    const CableMetrics& m = report.metrics[i];
    if (m.steps.empty() || m.steps.front().clearance_per_body_m.empty()) continue;
    const ContactSpec& contact = report.job.cables[i].contact;
    md += fmt::format("\nContact of cable '{}' over the motion ({}):\n\n", m.cable,
                      contact.tolerance_m > 0.0
                          ? fmt::format("augmented Lagrangian, penetration held within {:.3g} mm",
                                        1e3 * contact.tolerance_m)
                          : std::string("pure penalty: penetration and forces depend on the "
                                        "penalty"));
    md +=
        "| body | min clearance [mm] | step | deepest penetration [mm] | max total force [N] "
        "| step | max line force [N/m] |\n";
    md += "|---|---|---|---|---|---|---|\n";
    for (size_t b = 0; b < m.steps.front().clearance_per_body_m.size(); ++b) {
      const std::string& body = m.steps.front().clearance_per_body_m[b].first;
      double clearance = std::numeric_limits<double>::infinity();
      int clearance_step = -1;
      double force = 0.0;
      int force_step = -1;
      double line = 0.0;
      for (const CableStepMetrics& s : m.steps) {
        for (const auto& [name, value] : s.clearance_per_body_m) {
          if (name == body && value < clearance) {
            clearance = value;
            clearance_step = s.step;
          }
        }
        for (const auto& [name, value] : s.contact_force_per_body_N) {
          if (name == body && value > force) {
            force = value;
            force_step = s.step;
          }
        }
        for (const auto& [name, value] : s.max_line_force_per_body_N_m) {
          if (name == body) line = std::max(line, value);
        }
      }
      const double penetration = std::isfinite(clearance) ? std::max(0.0, -clearance) : 0.0;
      md +=
          fmt::format("| {} | {} | {} | {:.3g} | {:.4g} | {} | {:.4g} |\n", body,
                      std::isfinite(clearance) ? fmt::format("{:.3g}", 1e3 * clearance) : "—",
                      clearance_step >= 0 ? std::to_string(clearance_step) : "—", 1e3 * penetration,
                      force, force_step >= 0 ? std::to_string(force_step) : "—", line);
    }
    md +=
        "\nClearance: the smallest distance of the cable's surface to the body, sampled at the "
        "contact Gauss points of the elements that take part in contact (negative: inside). "
        "Deepest penetration: the largest negative clearance. Total force: the body's contact "
        "force on the cable, the integral of the line force along the cable (N). Line force: "
        "the contact force per metre of cable (N/m), the quantity of `max_contact_force`.\n";
  }
  return md;
}

std::string worst_label(const LimitCheck& c) {
  return c.limit == "max_stress" ? "worst combined (von Mises) stress" : "worst";
}

}  // namespace

Report make_report(const Job& job, const RunResult& result) {
  Report report{
      job, result, compute_metrics(job, result), {}, compute_sliding_metrics(job, result)};
  report.checks = check_limits(job, report.metrics, result);
  return report;
}

std::string describe(const LimitCheck& c) {
  if (c.status == CheckStatus::kNotEvaluated) {
    std::string text = fmt::format("not evaluated cable '{}' {} (limit {}): {}", c.cable, c.limit,
                                   shown(c, c.limit_value), c.reason);
    if (c.step >= 0) {
      text += fmt::format(
          "; over the converged steps the {} is {} at step {}, t = {:.3f} s, "
          "s = {:.3f} m",
          worst_label(c), shown(c, c.worst_value), c.step, c.time_s, c.s_m);
      if (!c.where.empty()) text += fmt::format(" ({})", c.where);
    }
    return text;
  }
  const bool passed = c.passed();
  // An event check (stroke) says what happened rather than a value against a limit.
  std::string text =
      !c.note.empty()
          ? fmt::format("{} cable '{}' {}: {}", status_label(c.status), c.cable, c.limit, c.note)
          : fmt::format("{} cable '{}' {}: {} {} {} limit {}", status_label(c.status), c.cable,
                        c.limit, worst_label(c), shown(c, c.worst_value),
                        c.is_minimum() ? (passed ? ">=" : "<") : (passed ? "<=" : ">"),
                        shown(c, c.limit_value));
  if (c.step >= 0) {
    text += fmt::format(" at step {}, t = {:.3f} s, s = {:.3f} m", c.step, c.time_s, c.s_m);
  }
  if (!c.where.empty()) text += fmt::format(" ({})", c.where);
  // A clearance limit of 0 has no relative margin.
  if (!std::isfinite(c.margin)) return text;
  return text + fmt::format(", margin {:.1f} %", 100.0 * c.margin);
}

json report_json(const Report& report) {
  json checks = json::array();
  for (const LimitCheck& c : report.checks) {
    checks.push_back({{"cable", c.cable},
                      {"limit", c.limit},
                      {"unit", c.unit},
                      {"limit_value", c.limit_value},
                      {"worst_value", finite_or_null(c.worst_value)},
                      {"margin", finite_or_null(c.margin)},
                      {"passed", c.passed()},
                      {"status", status_key(c.status)},
                      {"reason", c.reason},
                      {"step", c.step},
                      {"time", c.time_s},
                      {"s", c.s_m},
                      {"where", c.where}});
    if (!c.note.empty()) checks.back()["note"] = c.note;  // event checks only (stroke)
  }
  json cables = json::array();
  for (const CableMetrics& m : report.metrics) {
    json envelope = json::array();
    for (const CableStepMetrics& s : m.steps) {
      json per_body = json::object();
      for (const auto& [body, force] : s.contact_force_per_body_N) per_body[body] = force;
      json line_per_body = json::object();
      for (const auto& [body, force] : s.max_line_force_per_body_N_m) line_per_body[body] = force;
      json clearance_per_body = json::object();
      for (const auto& [body, gap] : s.clearance_per_body_m) {
        clearance_per_body[body] = finite_or_null(gap);
      }
      envelope.push_back({{"step", s.step},
                          {"time", s.time_s},
                          {"max_stress", s.max_stress_Pa.value},
                          {"max_axial_stress", s.max_axial_stress_Pa.value},
                          {"max_bending_stress", s.max_bending_stress_Pa.value},
                          {"max_strain", s.max_strain.value},
                          {"min_bend_radius", finite_or_null(s.min_bend_radius_m.value)},
                          {"max_contact_force", s.max_contact_force_N_m.value},
                          {"contact_force_per_body", per_body},
                          {"max_clamp_force", s.max_clamp_force_N.value},
                          {"max_clamp_moment", s.max_clamp_moment_Nm.value},
                          {"max_tautness", s.max_tautness.value},
                          {"max_shear_stress", s.max_shear_stress_Pa.value},
                          {"max_twist_rate", s.max_twist_rate_radpm.value},
                          {"max_torque", s.max_torque_Nm.value},
                          {"end_to_end_twist", s.end_to_end_twist_rad},
                          {"iterations", s.iterations},
                          {"cutbacks", s.cutbacks},
                          {"unstable", s.unstable},
                          {"max_penetration", s.max_penetration.value},
                          {"min_clearance", finite_or_null(s.min_clearance_m.value)},
                          {"max_body_force", s.max_body_force_N.value},
                          {"min_cable_clearance", finite_or_null(s.min_cable_clearance_m.value)},
                          {"max_line_force_per_body", line_per_body},
                          {"clearance_per_body", clearance_per_body}});
    }
    // Where each quantity is worst over the motion: what `wiresim compare` compares.
    json worst = json::object();
    for (const QuantityInfo& q : kQuantities) {
      const CableStepMetrics* step = worst_step(m, q.member, q.minimum);
      if (step == nullptr) continue;
      const WorstPoint& w = (*step).*q.member;
      worst[q.key] = {{"value", finite_or_null(w.value)},
                      {"step", step->step},
                      {"time", step->time_s},
                      {"s", w.s_m},
                      {"where", w.where}};
    }
    cables.push_back({{"name", m.cable}, {"steps", envelope}, {"worst", worst}});
  }
  json warnings = json::array();
  for (const EmbeddedAttachment& e : report.result.embedded_attachments) {
    warnings.push_back(describe(e));
  }
  for (const std::string& overlap : cable_overlap_warnings(report)) warnings.push_back(overlap);
  const RunSummary& s = report.result.summary;
  const CheckCounts counts = count_checks(report.checks);
  json out{{"schema", "wiresim.report/1"},
           {"job", report.job.name},
           {"status", s.ok ? "ok" : "failed"},
           {"failure", s.failure},
           {"passed", all_passed(report.checks) && s.ok},
           {"counts",
            {{"passed", counts.passed},
             {"failed", counts.failed},
             {"not_evaluated", counts.not_evaluated}}},
           {"checks", checks},
           {"warnings", warnings},
           {"cables", cables},
           {"summary",
            {{"steps", s.steps},
             {"motion_steps", s.motion_steps},
             {"newton_iterations", s.newton_iterations},
             {"motion_newton_iterations", s.motion_newton_iterations},
             {"cutbacks", s.cutbacks},
             {"augmentations", s.augmentations},
             {"motion_augmentations", s.motion_augmentations},
             {"unstable_steps", s.unstable_steps},
             {"snap_throughs", s.snap_throughs},
             {"motion_snap_throughs", s.motion_snap_throughs},
             {"critical_steps", s.critical_steps},
             {"bifurcations", s.bifurcations},
             {"solve_seconds", s.solve_seconds}}}};
  // Only for jobs with guides, rings or retraction devices: other reports stay as they were.
  if (!report.sliding.empty()) out["sliding"] = sliding_json(report);
  return out;
}

std::string report_markdown(const Report& report) {
  const RunSummary& s = report.result.summary;
  std::string md = fmt::format("# wiresim report: {}\n\n", report.job.name);
  md += fmt::format("**{}** — run {}, {}.\n\n", all_passed(report.checks) && s.ok ? "PASS" : "FAIL",
                    s.ok ? "finished" : "FAILED: " + s.failure,
                    describe(count_checks(report.checks)));
  md +=
      "| result | cable | limit | worst | limit value | margin | step | time [s] | s [m] | where "
      "| note |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const LimitCheck& c : report.checks) {
    const Cells cells = table_cells(c);
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                      c.status == CheckStatus::kFailed ? "**FAIL**" : status_label(c.status),
                      c.cable, c.limit, shown(c, c.worst_value), shown(c, c.limit_value),
                      cells.margin, cells.step, cells.time, cells.s, c.where, cells.note);
  }
  md += fmt::format(
      "\nSolver: {} steps ({} motion), {:.2f} Newton iterations per motion step ({} contact "
      "multiplier updates among them), {} cutbacks, {} unstable steps, {} snap-throughs{}, "
      "{:.3f} s solve time.\n",
      s.steps, s.motion_steps,
      s.motion_steps > 0 ? double(s.motion_newton_iterations) / s.motion_steps : 0.0,
      s.motion_augmentations, s.cutbacks, s.unstable_steps, s.snap_throughs,
      motion_snap_through_times(report.result), s.solve_seconds);
  const std::string critical = describe_critical_points(report.result, report.job);
  if (!critical.empty()) md += "\nCritical points: " + critical + ".\n";
  md += twist_markdown(report);
  md += contact_markdown(report);
  md += cable_clearance_markdown(report);
  md += sliding_markdown(report);
  const std::vector<std::string> overlaps = cable_overlap_warnings(report);
  if (!report.result.embedded_attachments.empty() || !overlaps.empty()) {
    md += "\n## Warnings\n\n";
    for (const EmbeddedAttachment& e : report.result.embedded_attachments) {
      md += "- " + describe(e) + "\n";
    }
    for (const std::string& overlap : overlaps) md += "- " + overlap + "\n";
  }
  return md;
}

std::string junit_xml(const Report& report) {
  const CheckCounts counts = count_checks(report.checks);
  const bool run_failed = !report.result.summary.ok;
  const int tests = counts.total() + 1;
  const int failures = counts.failed + (run_failed ? 1 : 0);
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += fmt::format("<testsuites name=\"wiresim\" tests=\"{}\" failures=\"{}\" errors=\"{}\">\n",
                     tests, failures, counts.not_evaluated);
  xml += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\">\n",
                     xml_escape(report.job.name), tests, failures, counts.not_evaluated);
  xml += "    <testcase classname=\"run\" name=\"solver\">";
  if (run_failed) {
    xml += fmt::format("<failure message=\"{}\"/>", xml_escape(report.result.summary.failure));
  }
  xml += "</testcase>\n";
  for (const LimitCheck& c : report.checks) {
    xml += fmt::format("    <testcase classname=\"{}\" name=\"{}\">", xml_escape(c.cable),
                       xml_escape(c.limit));
    // A check that could not be judged is an error of the test, never a pass.
    if (c.status == CheckStatus::kFailed) {
      xml += fmt::format("<failure message=\"{}\"/>", xml_escape(describe(c)));
    } else if (c.status == CheckStatus::kNotEvaluated) {
      xml += fmt::format("<error message=\"{}\"/>", xml_escape(describe(c)));
    }
    xml += "</testcase>\n";
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

Baseline make_baseline(const std::filesystem::path& baseline_dir,
                       const std::filesystem::path& run_dir) {
  Baseline baseline;
  baseline.dir = baseline_dir.string();
  try {
    // A baseline is a reference to look at: cables of one run only are listed, not an error.
    baseline.comparison = compare_runs(baseline_dir, run_dir, CompareOptions{1e-6, true});
  } catch (const CompareError& e) {
    baseline.error = e.what();
  }
  return baseline;
}

std::string report_html(const Report& report, const std::string& key_frame_png,
                        const Baseline* baseline, const std::vector<KeyFrame>& key_frames,
                        bool viewer) {
  const bool passed = all_passed(report.checks) && report.result.summary.ok;
  const std::string counts = describe(count_checks(report.checks));
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>wiresim: {0}</title>"
      "<style>body{{font-family:sans-serif;margin:24px;color:#222}}table{{border-collapse:collapse}"
      "}"
      "td,th{{border:1px solid #ccc;padding:4px 8px;text-align:right}}th{{background:#f2f2f2}}"
      ".pass{{color:#1a7f37;font-weight:bold}}.fail{{color:#c62828;font-weight:bold}}"
      ".warn{{color:#9a5b00}}.na{{color:#9a5b00;font-weight:bold}}"
      "img{{max-width:100%}}img.key-frame{{width:100%}}</style></head><body>\n<h1>wiresim report: "
      "{0}</h1>\n"
      "<p class='{1}'>{2}</p>\n",
      xml_escape(report.job.name), passed ? "pass" : "fail",
      passed ? "PASS: " + counts
             : (report.result.summary.ok ? "FAIL: " : "FAIL: the run stopped; ") + counts);
  if (!report.result.summary.ok) {
    html += fmt::format("<p class='fail'>The run stopped: {}</p>\n",
                        xml_escape(report.result.summary.failure));
  }
  for (const EmbeddedAttachment& e : report.result.embedded_attachments) {
    html += fmt::format("<p class='warn'>Warning: {}</p>\n", xml_escape(describe(e)));
  }
  for (const std::string& overlap : cable_overlap_warnings(report)) {
    html += fmt::format("<p class='warn'>Warning: {}</p>\n", xml_escape(overlap));
  }
  if (viewer) {
    html +=
        "<p><a href='viewer.html'>The run in 3-D</a> (viewer.html: orbit, time slider, "
        "fields, the worst point of each violated limit; click the cable for its values)</p>\n";
  }
  html +=
      "<h2>Limits</h2>\n<table><tr><th>result</th><th>cable</th><th>limit</th><th>worst</th>"
      "<th>limit value</th><th>margin</th><th>step</th><th>time [s]</th><th>s [m]</th>"
      "<th>where</th><th>note</th></tr>\n";
  for (const LimitCheck& c : report.checks) {
    const Cells cells = table_cells(c);
    const char* css = c.status == CheckStatus::kPassed   ? "pass"
                      : c.status == CheckStatus::kFailed ? "fail"
                                                         : "na";
    html += fmt::format(
        "<tr><td class='{}'>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td style='text-align:left'>{}</td></tr>\n",
        css, status_label(c.status), xml_escape(c.cable), c.limit, shown(c, c.worst_value),
        shown(c, c.limit_value), cells.margin, cells.step, cells.time, cells.s, xml_escape(c.where),
        xml_escape(cells.note));
  }
  html += "</table>\n";
  html += cable_clearance_html(report);
  const RunComparison* comparison =
      baseline != nullptr && baseline->comparison ? &*baseline->comparison : nullptr;
  if (baseline != nullptr) {
    html += fmt::format("<h2>Changes against {}</h2>\n", xml_escape(baseline->dir));
    if (comparison == nullptr) {
      html += fmt::format("<p class='warn'>No comparison: {}</p>\n", xml_escape(baseline->error));
    } else {
      for (const std::string& line : describe(*comparison)) {
        const char* css = line.rfind("WORSE", 0) == 0    ? "fail"
                          : line.rfind("BETTER", 0) == 0 ? "pass"
                                                         : "";
        html += fmt::format("<p class='{}'>{}</p>\n", css, xml_escape(line));
      }
      html += "<p>In the plots the baseline is dashed, this run solid.</p>\n";
    }
  }
  for (size_t i = 0; i < report.metrics.size(); ++i) {
    const CableMetrics& m = report.metrics[i];
    const LimitsSpec& l = report.job.cables[i].limits;
    const BaselineCable* old = comparison != nullptr ? comparison->old_cable(m.cable) : nullptr;
    html += fmt::format("<h2>Cable '{}' over the motion</h2>\n", xml_escape(m.cable));
    // This run's curve of one quantity and the baseline's, through `scale` (MPa, 1/radius).
    const auto curves = [&](size_t q, auto scale) {
      std::pair<Points, Points> out;
      for (const CableStepMetrics& s : m.steps) {
        out.first.emplace_back(s.time_s, scale((s.*kQuantities[q].member).value));
      }
      if (old != nullptr) {
        for (const auto& [time, values] : old->steps) {
          out.second.emplace_back(time, scale(values[q]));
        }
      }
      return out;
    };
    const auto same = [](double x) { return x; };
    const auto mega = [](double x) { return x * 1e-6; };
    const auto inverse = [](double x) { return 1.0 / x; };
    const std::optional<double> radius = min_bend_radius_limit_m(report.job.cables[i]);
    const auto plot = [&](const char* title, const char* unit, std::pair<Points, Points> c,
                          const std::optional<double>& limit) {
      html += svg_plot(title, unit, c.first, limit, "time [s]", c.second);
    };
    plot("max combined (von Mises) stress", "MPa", curves(0, mega),
         l.max_stress_Pa ? std::optional<double>(*l.max_stress_Pa * 1e-6) : std::nullopt);
    plot("1 / min bend radius (curvature)", "1/m", curves(4, inverse),
         radius ? std::optional<double>(1.0 / *radius) : std::nullopt);
    plot("max contact line force", "N/m", curves(5, same), l.max_contact_force_N_m);
    plot("max clamp force", "N", curves(6, same), l.max_clamp_force_N);
    // A cable with one attachment has no span to pull taut.
    if (report.job.cables[i].attachments.size() >= 2) {
      plot("tautness (chord / length)", "-", curves(8, same), l.max_tautness);
    }
    // Against the other cables and itself, when the motion has such a value (two cables or more).
    bool any_cable_clearance = false;
    for (const CableStepMetrics& s : m.steps) {
      any_cable_clearance |= std::isfinite(s.min_cable_clearance_m.value);
    }
    if (any_cable_clearance) {
      const auto milli = [](double x) { return 1e3 * x; };
      plot("min cable-cable clearance", "mm", curves(15, milli),
           l.min_cable_clearance_m ? std::optional<double>(1e3 * *l.min_cable_clearance_m)
                                   : std::nullopt);
    }
    html += twist_over_motion_html(report.job, i, m, old);
  }
  html += sliding_html(report);  // guides, rings, retraction devices: their own plots
  // Along the cable at the step of its largest stress: where it is worst.
  for (size_t i = 0; i < report.metrics.size(); ++i) {
    const CableMetrics& m = report.metrics[i];
    const CableStepMetrics* worst = worst_step(m, &CableStepMetrics::max_stress_Pa, false);
    if (worst == nullptr) continue;
    const StepResult* step = nullptr;
    for (const StepResult& r : report.result.steps) {
      if (r.index == worst->step) step = &r;
    }
    if (step == nullptr || i >= step->cables.size()) continue;
    const CableStepResult& c = step->cables[i];
    Points stress;
    Points curvature;
    for (const SectionSample& s : c.sections) {
      stress.emplace_back(s.s_m, s.stress_max_Pa * 1e-6);
      curvature.emplace_back(s.s_m, s.curvature_1_m);
    }
    Points contact;
    for (const ContactResult& k : c.contact) contact.emplace_back(k.s_m, k.line_force_N_m);
    std::sort(contact.begin(), contact.end());
    // The baseline at its own largest-stress step.
    const BaselineCable* old = comparison != nullptr ? comparison->old_cable(m.cable) : nullptr;
    Points old_stress;
    Points old_curvature;
    Points old_contact;
    std::string old_step;
    if (old != nullptr && old->worst_stress_step >= 0) {
      for (const auto& [s_m, x] : old->stress_Pa) old_stress.emplace_back(s_m, x * 1e-6);
      old_curvature = old->curvature_1_m;
      old_contact = old->contact_N_m;
      old_step = fmt::format("; the baseline's dashed at its step {}, t = {:.3f} s",
                             old->worst_stress_step, old->worst_stress_time_s);
    }
    html += fmt::format(
        "<h2>Cable '{}' along its length at step {} (t = {:.3f} s, its largest "
        "stress{})</h2>\n",
        xml_escape(m.cable), worst->step, worst->time_s, old_step);
    const LimitsSpec& l = report.job.cables[i].limits;
    const std::optional<double> radius = min_bend_radius_limit_m(report.job.cables[i]);
    html +=
        svg_plot("combined (von Mises) stress", "MPa", stress,
                 l.max_stress_Pa ? std::optional<double>(*l.max_stress_Pa * 1e-6) : std::nullopt,
                 "arc length s [m]", old_stress);
    html += svg_plot("curvature 1/rho", "1/m", curvature,
                     radius ? std::optional<double>(1.0 / *radius) : std::nullopt,
                     "arc length s [m]", old_curvature);
    if (!contact.empty() || !old_contact.empty()) {
      html += svg_plot("contact line force", "N/m", contact, l.max_contact_force_N_m,
                       "arc length s [m]", old_contact);
    }
  }
  for (size_t i = 0; i < report.metrics.size(); ++i) {
    const BaselineCable* old =
        comparison != nullptr ? comparison->old_cable(report.metrics[i].cable) : nullptr;
    html += twist_along_cable_html(report.job, i, report.metrics[i], report.result, old);
  }
  // The job's parameters, so the document stands on its own.
  html +=
      "<h2>Job</h2>\n<table><tr><th>cable</th><th>length [m]</th><th>radius [m]</th>"
      "<th>elements</th><th>EA [N]</th><th>EI [N m2]</th><th>weight [N/m]</th>"
      "<th>penalty [N/m2]</th><th>attachments</th></tr>\n";
  for (const CableSpec& c : report.job.cables) {
    const Section section = cable_section(c);
    const double ea = section.axial_stiffness_N;
    const double ei = section.bending_stiffness_Nm2;
    std::string attachments;
    for (const AttachmentSpec& a : c.attachments) {
      attachments +=
          fmt::format("{}{} (s = {:.3f} m, {}{})", attachments.empty() ? "" : ", ",
                      xml_escape(a.name), a.s_m, attachment_kind_name(a.kind),
                      a.link == kWorldLink ? ", world" : fmt::format(", link {}", a.link));
    }
    html += fmt::format(
        "<tr><td>{}</td><td>{:.4g}</td><td>{:.4g}</td><td>{}</td><td>{:.4g}</td>"
        "<td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}</td><td style='text-align:left'>"
        "{}</td></tr>\n",
        xml_escape(c.name), c.length_m, c.radius_m, c.elements, ea, ei, c.weight_per_length_N_m,
        c.contact.penalty_N_m2, attachments);
  }
  html += fmt::format(
      "</table>\n<p>{} contact bodies; {}; {} motion steps planned ({}).</p>\n",
      report.job.bodies.size(),
      report.job.robot ? fmt::format("{}-joint robot", report.job.robot->kinematics->num_joints())
                       : std::string("no robot"),
      report.result.summary.motion_steps,
      report.job.trajectory.step_count > 0
          ? fmt::format("grid of {} steps", report.job.trajectory.step_count)
          : fmt::format("step size {:.4g} s", report.job.trajectory.step_size_s));
  if (!key_frame_png.empty() || !key_frames.empty()) html += "<h2>Key frames</h2>\n";
  if (!key_frame_png.empty()) {
    html += "<img alt='contact sheet' src='data:image/png;base64," + base64(key_frame_png) + "'>\n";
  }
  html += key_frames_html(key_frames, viewer);
  const RunSummary& s = report.result.summary;
  html += fmt::format(
      "<h2>Run</h2>\n<p>{} steps ({} motion), {:.2f} Newton iterations per motion "
      "step, {} cutbacks, {} unstable steps, {} snap-throughs{}, solve time {:.3f} s. "
      "Job file: {}</p>\n",
      s.steps, s.motion_steps,
      s.motion_steps > 0 ? double(s.motion_newton_iterations) / s.motion_steps : 0.0, s.cutbacks,
      s.unstable_steps, s.snap_throughs, motion_snap_through_times(report.result), s.solve_seconds,
      xml_escape(report.job.path.string()));
  const std::string critical = describe_critical_points(report.result, report.job);
  if (!critical.empty()) html += "<p>Critical points: " + xml_escape(critical) + ".</p>\n";
  return html + "</body></html>\n";
}

}  // namespace wiresim::reports
