#include "reports/sliding_summary.h"

#include <optional>

#include <fmt/format.h>

#include "reports/html_parts.h"
#include "sim/results_json.h"

namespace wiresim::reports {
namespace {

using nlohmann::json;

// "ring 'r' on 'c'": what and where, for the summary and the tables.
std::string label(const SlidingMetrics& m) {
  return fmt::format("{} '{}' on '{}'", attachment_kind_name(m.kind), m.attachment, m.cable);
}

json extreme_json(const SlidingExtreme& e) {
  if (e.step < 0) return nullptr;
  return {{"value", e.value}, {"step", e.step}, {"time", e.time_s}};
}

// The motion time spent at stops: the stretches from their first to their last step.
double time_at_stops_s(const SlidingMetrics& m) {
  double t = 0.0;
  for (const StopInterval& stop : m.stops) t += stop.to_s - stop.from_s;
  return t;
}

bool has_steps(const SlidingMetrics& m) {
  return m.max_abs_slip.step >= 0;
}

// The stroke limits as a range in mm without the unit ("50 ... 350"), "" when the results do
// not record them.
std::string stroke_limits_mm(const SlidingMetrics& m) {
  if (!(m.stroke_max_m > m.stroke_min_m)) return "";
  return fmt::format("{:.4g} ... {:.4g}", 1e3 * m.stroke_min_m, 1e3 * m.stroke_max_m);
}

}  // namespace

std::string sliding_summary(const Report& report) {
  if (report.sliding.empty()) return "";
  std::string out = "  sliding attachments over the motion:\n";
  std::string events;
  for (const SlidingMetrics& m : report.sliding) {
    if (!has_steps(m)) {
      out += fmt::format("    {}: no converged motion step\n", label(m));
      continue;
    }
    out += fmt::format(
        "    {}: slip {:.4g} ... {:.4g} mm, max normal force {:.4g} N (step {}, t = "
        "{:.3f} s)",
        label(m), 1e3 * m.min_slip.value, 1e3 * m.max_slip.value, m.max_normal_force.value,
        m.max_normal_force.step, m.max_normal_force.time_s);
    if (m.retraction()) {
      const std::string limits = stroke_limits_mm(m);
      out += fmt::format(", stroke {:.4g} ... {:.4g} mm{}, pull {:.4g} ... {:.4g} N",
                         1e3 * m.min_stroke.value, 1e3 * m.max_stroke.value,
                         limits.empty() ? "" : " (limits " + limits + " mm)", m.min_pull.value,
                         m.max_pull.value);
    }
    out += "\n";
    for (const StopInterval& stop : m.stops) {
      events += fmt::format("  event              {}\n", describe_stop(m, stop));
    }
  }
  return out + events;
}

json sliding_json(const Report& report) {
  json out = json::array();
  for (const SlidingMetrics& m : report.sliding) {
    json stops = json::array();
    for (const StopInterval& stop : m.stops) {
      stops.push_back({{"side", side_name(stop.side)},
                       {"step", stop.first_step},
                       {"from", stop.from_s},
                       {"to", stop.to_s},
                       {"text", describe_stop(m, stop)}});
    }
    json entry{{"cable", m.cable},
               {"attachment", m.attachment},
               {"type", attachment_kind_name(m.kind)},
               {"max_abs_slip", extreme_json(m.max_abs_slip)},
               {"min_slip", extreme_json(m.min_slip)},
               {"max_slip", extreme_json(m.max_slip)},
               {"max_normal_force", extreme_json(m.max_normal_force)},
               {"time_at_stops", time_at_stops_s(m)},
               {"stops", stops}};
    if (m.retraction()) {
      entry["min_stroke"] = extreme_json(m.min_stroke);
      entry["max_stroke"] = extreme_json(m.max_stroke);
      entry["min_pull"] = extreme_json(m.min_pull);
      entry["max_pull"] = extreme_json(m.max_pull);
      entry["stroke_limits"] =
          m.stroke_max_m > m.stroke_min_m ? json{m.stroke_min_m, m.stroke_max_m} : json(nullptr);
    }
    out.push_back(std::move(entry));
  }
  return out;
}

std::string sliding_markdown(const Report& report) {
  if (report.sliding.empty()) return "";
  std::string md = "\nSliding attachments over the motion:\n\n";
  md +=
      "| attachment | max abs slip [mm] | slip range [mm] | max normal force [N] | stroke range "
      "[mm] | stroke limits [mm] | pull range [N] | time at stops [s] |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  std::string events;
  for (const SlidingMetrics& m : report.sliding) {
    if (!has_steps(m)) {
      md += fmt::format("| {} | — | — | — | — | — | — | — |\n", label(m));
      continue;
    }
    const std::string limits = stroke_limits_mm(m);
    md += fmt::format(
        "| {} | {:.4g} | {:.4g} ... {:.4g} | {:.4g} | {} | {} | {} | {:.3f} |\n", label(m),
        1e3 * m.max_abs_slip.value, 1e3 * m.min_slip.value, 1e3 * m.max_slip.value,
        m.max_normal_force.value,
        m.retraction()
            ? fmt::format("{:.4g} ... {:.4g}", 1e3 * m.min_stroke.value, 1e3 * m.max_stroke.value)
            : "—",
        m.retraction() && !limits.empty() ? limits : "—",
        m.retraction() ? fmt::format("{:.4g} ... {:.4g}", m.min_pull.value, m.max_pull.value) : "—",
        time_at_stops_s(m));
    for (const StopInterval& stop : m.stops) events += "- " + describe_stop(m, stop) + "\n";
  }
  if (!events.empty()) md += "\nEvents:\n\n" + events;
  return md;
}

std::string sliding_html(const Report& report) {
  if (report.sliding.empty()) return "";
  std::string html = "<h2>Sliding attachments over the motion</h2>\n";
  html +=
      "<table><tr><th>attachment</th><th>max |slip| [mm]</th><th>slip range [mm]</th><th>max "
      "normal force [N]</th><th>stroke range [mm]</th><th>stroke limits [mm]</th><th>pull range "
      "[N]</th><th>time at stops [s]</th></tr>\n";
  std::string plots;
  std::string events;
  for (const SlidingMetrics& m : report.sliding) {
    if (!has_steps(m)) continue;
    const std::string limits = stroke_limits_mm(m);
    html += fmt::format(
        "<tr><td>{}</td><td>{:.4g}</td><td>{:.4g} ... {:.4g}</td><td>{:.4g}</td><td>{}</td><td>{}"
        "</td><td>{}</td><td>{:.3f}</td></tr>\n",
        xml_escape(label(m)), 1e3 * m.max_abs_slip.value, 1e3 * m.min_slip.value,
        1e3 * m.max_slip.value, m.max_normal_force.value,
        m.retraction()
            ? fmt::format("{:.4g} ... {:.4g}", 1e3 * m.min_stroke.value, 1e3 * m.max_stroke.value)
            : "—",
        m.retraction() && !limits.empty() ? limits : "—",
        m.retraction() ? fmt::format("{:.4g} ... {:.4g}", m.min_pull.value, m.max_pull.value) : "—",
        time_at_stops_s(m));
    for (const StopInterval& stop : m.stops) {
      events += "<li>" + xml_escape(describe_stop(m, stop)) + "</li>\n";
    }
    const auto over_time = [&](const std::vector<double>& values, double factor) {
      Points points;
      for (size_t i = 0; i < values.size() && i < m.time_s.size(); ++i) {
        points.emplace_back(m.time_s[i], factor * values[i]);
      }
      return points;
    };
    // The job's max_slip as horizontal lines at +- the limit, for the guides and rings it judges.
    std::optional<double> slip_limit;
    for (const CableSpec& c : report.job.cables) {
      if (c.name == m.cable && c.limits.max_slip_m && !m.retraction()) {
        slip_limit = 1e3 * *c.limits.max_slip_m;
      }
    }
    plots += fmt::format("<h3>{}</h3>\n", xml_escape(label(m)));
    plots += svg_plot("slip", "mm", over_time(m.slip_m, 1e3), slip_limit, "time [s]", {},
                      slip_limit ? std::optional<double>(-*slip_limit) : std::nullopt);
    plots += svg_plot("normal force", "N", over_time(m.normal_force_N, 1.0), std::nullopt);
    if (m.retraction()) {
      const bool known = m.stroke_max_m > m.stroke_min_m;
      plots +=
          svg_plot("stroke", "mm", over_time(m.stroke_m, 1e3),
                   known ? std::optional<double>(1e3 * m.stroke_max_m) : std::nullopt, "time [s]",
                   {}, known ? std::optional<double>(1e3 * m.stroke_min_m) : std::nullopt);
      plots += svg_plot("pull", "N", over_time(m.pull_N, 1.0), std::nullopt);
    }
  }
  html += "</table>\n";
  if (!events.empty()) html += "<p>Events:</p><ul>\n" + events + "</ul>\n";
  return html + plots;
}

}  // namespace wiresim::reports
