#include "reports/cable_clearance_summary.h"

#include <fmt/format.h>

#include "reports/html_parts.h"

namespace wiresim::reports {
namespace {

std::string pair_name(const CableClearance& c) {
  if (c.cable_a == c.cable_b) return fmt::format("'{}' with itself", c.cable_a);
  return fmt::format("'{}' - '{}'", c.cable_a, c.cable_b);
}

std::string where(const PairClearance& p) {
  const CableClearance& c = p.worst;
  if (p.self()) {
    return fmt::format("s = {:.3f} m and s = {:.3f} m on '{}'", c.s_a_m, c.s_b_m, c.cable_a);
  }
  return fmt::format("s = {:.3f} m on '{}', s = {:.3f} m on '{}'", c.s_a_m, c.cable_a, c.s_b_m,
                     c.cable_b);
}

}  // namespace

std::vector<PairClearance> worst_cable_clearances(const RunResult& result) {
  std::vector<PairClearance> out;
  for (const StepResult& step : result.steps) {
    if (step.phase != Phase::kMotion) continue;
    for (const CableClearance& c : step.cable_clearances) {
      PairClearance* pair = nullptr;
      for (PairClearance& p : out) {
        if (p.worst.cable_a == c.cable_a && p.worst.cable_b == c.cable_b) pair = &p;
      }
      if (pair == nullptr) {
        out.push_back({c, step.index, step.time_s});
      } else if (c.clearance_m < pair->worst.clearance_m) {
        *pair = {c, step.index, step.time_s};
      }
    }
  }
  return out;
}

std::vector<std::string> cable_overlap_warnings(const Report& report) {
  std::vector<std::string> out;
  for (const PairClearance& p : worst_cable_clearances(report.result)) {
    if (!(p.worst.clearance_m < 0.0)) continue;
    const std::string who =
        p.self() ? fmt::format("cable '{}' overlaps itself", p.worst.cable_a)
                 : fmt::format("cables '{}' and '{}' overlap", p.worst.cable_a, p.worst.cable_b);
    out.push_back(fmt::format(
        "{} {:.4g} mm deep at step {}, t = {:.3f} s ({}): wiresim solves each cable alone, so "
        "they pass through each other there",
        who, -1e3 * p.worst.clearance_m, p.step, p.time_s, where(p)));
  }
  return out;
}

std::string cable_clearance_summary(const Report& report) {
  const std::vector<PairClearance> pairs = worst_cable_clearances(report.result);
  if (pairs.empty()) return "";
  std::string out = fmt::format("  cable-cable clearance over the {}:\n",
                                report.result.summary.ok ? "motion" : "converged motion");
  for (const PairClearance& p : pairs) {
    out += fmt::format("    {:<22} {:.4g} mm (step {}, t = {:.3f} s, {})\n", pair_name(p.worst),
                       1e3 * p.worst.clearance_m, p.step, p.time_s, where(p));
  }
  for (const std::string& warning : cable_overlap_warnings(report)) {
    out += fmt::format("  warning            {}\n", warning);
  }
  return out;
}

std::string cable_clearance_markdown(const Report& report) {
  const std::vector<PairClearance> pairs = worst_cable_clearances(report.result);
  if (pairs.empty()) return "";
  std::string md =
      "\n## Cable-cable clearance\n\n"
      "| cables | min clearance [mm] | step | t [s] | where |\n|---|---|---|---|---|\n";
  for (const PairClearance& p : pairs) {
    md += fmt::format("| {} | {}{:.3g} | {} | {:.3f} | {} |\n", pair_name(p.worst),
                      p.worst.clearance_m < 0.0 ? "**overlap** " : "", 1e3 * p.worst.clearance_m,
                      p.step, p.time_s, where(p));
  }
  md +=
      "\nThe gap between the cables' surfaces (negative: they overlap that deep). wiresim solves "
      "each cable alone, so cables that overlap pass through each other.\n\n";
  return md;
}

std::string cable_clearance_html(const Report& report) {
  const std::vector<PairClearance> pairs = worst_cable_clearances(report.result);
  if (pairs.empty()) return "";
  std::string html =
      "<h2>Cable-cable clearance</h2>\n<table><tr><th>cables</th><th>min clearance [mm]</th>"
      "<th>step</th><th>time [s]</th><th>where</th></tr>\n";
  for (const PairClearance& p : pairs) {
    const bool overlap = p.worst.clearance_m < 0.0;
    html += fmt::format(
        "<tr><td>{}</td><td class='{}'>{}{:.3g}</td><td>{}</td><td>{:.3f}</td>"
        "<td style='text-align:left'>{}</td></tr>\n",
        xml_escape(pair_name(p.worst)), overlap ? "fail" : "", overlap ? "overlap " : "",
        1e3 * p.worst.clearance_m, p.step, p.time_s, xml_escape(where(p)));
  }
  html +=
      "</table>\n<p>The gap between the cables' surfaces over the motion (negative: they overlap "
      "that deep). wiresim solves each cable alone, so cables that overlap pass through each "
      "other.</p>\n";
  return html;
}

}  // namespace wiresim::reports
