#include "reports/sweep_documents.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "reports/html_parts.h"
#include "sweep/scalar_type.h"

namespace wiresim::reports {
namespace {

using sweep::CheckKey;
using sweep::CheckResult;
using sweep::SweepResult;
using sweep::VariantResult;
using sweep::Verdict;

nlohmann::json value_json(const sweep::Vary& vary, const std::string& value) {
  if (vary.type == sweep::ScalarType::kNumber) {
    if (const auto x = sweep::parse_number(value)) return *x;
  }
  return value;
}

nlohmann::json optional_json(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

std::string percent(const std::optional<double>& margin) {
  return margin ? fmt::format("{:.1f} %", 100.0 * *margin) : "–";
}

// "passed" -> "pass", "failed" -> "FAIL", else "n/e".
const char* check_label(const std::string& status) {
  if (status == "passed") return "pass";
  if (status == "failed") return "FAIL";
  return "not evaluated";
}

const char* check_css(const std::string& status) {
  if (status == "passed") return "pass";
  if (status == "failed") return "fail";
  return "na";
}

const char* verdict_label(Verdict v) {
  switch (v) {
    case Verdict::kPassed:
      return "pass";
    case Verdict::kLimitViolated:
      return "FAIL (limit)";
    case Verdict::kInvalid:
      return "invalid job";
    case Verdict::kSolverFailure:
      return "solver failure";
    case Verdict::kOutputError:
      return "output error";
    case Verdict::kCrashed:
      break;
  }
  return "crashed";
}

std::string exit_text(const VariantResult& v) {
  if (!v.process.started) return "not started";
  if (v.process.signal != 0) return fmt::format("signal {}", v.process.signal);
  return fmt::format("{}", v.process.exit_code);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_number(const std::optional<double>& x) {
  return x ? fmt::format("{}", *x) : "";
}

// "cables[0].length=3.8 cables[0].attachments[name=forearm_clamp].s=1200"
std::string values_label(const SweepResult& r, const VariantResult& v) {
  std::string out;
  for (std::size_t i = 0; i < r.varies.size() && i < v.values.size(); ++i) {
    out += fmt::format("{}{}={}", out.empty() ? "" : " ", r.varies[i].path, v.values[i]);
  }
  return out;
}

// The range the heat map's colours span: from the most negative margin (darkest red) through 0
// (white) to the largest (darkest green), each side at least 1 % wide.
struct MarginScale {
  double lowest = -0.01;
  double highest = 0.01;
};

MarginScale margin_scale(const SweepResult& r) {
  MarginScale scale;
  for (const VariantResult& v : r.variants) {
    if (!v.worst_margin) continue;
    scale.lowest = std::min(scale.lowest, *v.worst_margin);
    scale.highest = std::max(scale.highest, *v.worst_margin);
  }
  return scale;
}

// How strongly a margin is coloured, 0 (white, margin 0) to 1 (the end of its side).
double margin_strength(double margin, const MarginScale& scale) {
  return margin < 0.0 ? std::min(1.0, margin / scale.lowest)
                      : std::min(1.0, margin / scale.highest);
}

// A colour for a margin: red shades below 0 (violated), green above, grey for none.
std::string margin_colour(const std::optional<double>& margin, const MarginScale& scale) {
  if (!margin) return "#d0d0d0";
  const double m = *margin;
  const double strength = margin_strength(m, scale);
  const double t = m < 0.0 ? 0.3 + 0.7 * strength : 0.15 + 0.85 * strength;
  const double r = m < 0.0 ? 200.0 : 40.0, g = m < 0.0 ? 40.0 : 160.0, b = m < 0.0 ? 40.0 : 70.0;
  const auto mix = [t](double c) { return static_cast<int>(std::lround(255.0 + (c - 255.0) * t)); };
  return fmt::format("#{:02x}{:02x}{:02x}", mix(r), mix(g), mix(b));
}

// Dark cells get white text.
const char* text_colour(const std::optional<double>& margin, const MarginScale& scale) {
  return margin && margin_strength(*margin, scale) > 0.6 ? "#ffffff" : "#000000";
}

// Whether every value of the vary is a number (a numeric axis).
bool numeric(const sweep::Vary& vary) {
  return std::all_of(vary.values.begin(), vary.values.end(),
                     [](const std::string& v) { return sweep::parse_number(v).has_value(); });
}

std::string heat_map(const SweepResult& r) {
  const sweep::Vary& vx = r.varies[0];
  const sweep::Vary& vy = r.varies[1];
  const std::size_t nx = vx.values.size(), ny = vy.values.size();
  const double cell_w = std::clamp(720.0 / static_cast<double>(nx), 44.0, 90.0);
  const double cell_h = 34.0;
  const double left = 130.0, top = 58.0;
  const MarginScale scale = margin_scale(r);
  const double width = left + cell_w * static_cast<double>(nx) + 150.0;
  const double height = top + cell_h * static_cast<double>(ny) + 70.0;
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<text x=\"{:.0f}\" y=\"20\" font-size=\"14\" font-weight=\"bold\">worst margin of every "
      "limit check (red: violated)</text>\n",
      width, height, width, height, left);
  for (std::size_t ix = 0; ix < nx; ++ix) {
    for (std::size_t iy = 0; iy < ny; ++iy) {
      const VariantResult& v = r.variants[ix * ny + iy];
      // The first value of the second key at the bottom, as on a plot's y axis.
      const double x = left + cell_w * static_cast<double>(ix);
      const double y = top + cell_h * static_cast<double>(ny - 1 - iy);
      const std::string label = v.worst_margin ? fmt::format("{:.0f}%", 100.0 * *v.worst_margin)
                                               : std::string(verdict_label(v.verdict));
      svg += fmt::format(
          "<a href=\"#{0}\"><rect x=\"{1:.1f}\" y=\"{2:.1f}\" width=\"{3:.1f}\" "
          "height=\"{4:.1f}\" fill=\"{5}\" stroke=\"#ffffff\"><title>{0}: {6}; worst margin {7}"
          "{8}</title></rect>"
          "<text x=\"{9:.1f}\" y=\"{10:.1f}\" text-anchor=\"middle\" font-size=\"{11}\" "
          "fill=\"{13}\">{12}</text></a>\n",
          v.id, x, y, cell_w, cell_h, margin_colour(v.worst_margin, scale),
          xml_escape(values_label(r, v)), percent(v.worst_margin),
          v.worst_check.empty() ? "" : xml_escape(" (" + v.worst_check + ")"), x + cell_w / 2,
          y + cell_h / 2 + 4, v.worst_margin ? 12 : 9, xml_escape(label),
          text_colour(v.worst_margin, scale));
    }
  }
  for (std::size_t ix = 0; ix < nx; ++ix) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                       left + cell_w * (static_cast<double>(ix) + 0.5),
                       top + cell_h * static_cast<double>(ny) + 16, xml_escape(vx.values[ix]));
  }
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                     left + cell_w * static_cast<double>(nx) / 2,
                     top + cell_h * static_cast<double>(ny) + 38, xml_escape(vx.path));
  for (std::size_t iy = 0; iy < ny; ++iy) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", left - 6,
                       top + cell_h * (static_cast<double>(ny - 1 - iy) + 0.5) + 4,
                       xml_escape(vy.values[iy]));
  }
  // Above the grid rather than turned along the y axis: a key path is often longer than the
  // grid is high.
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">&#8593; {}</text>\n", left, top - 8,
                     xml_escape(vy.path));
  // The legend: the largest margin at the top, 0, the most negative at the bottom; a side only
  // when some variant has a margin on it.
  const double lx = left + cell_w * static_cast<double>(nx) + 30;
  bool any_positive = false, any_negative = false;
  for (const VariantResult& v : r.variants) {
    any_positive = any_positive || (v.worst_margin && *v.worst_margin > 0.0);
    any_negative = any_negative || (v.worst_margin && *v.worst_margin < 0.0);
  }
  std::vector<double> legend;
  for (int k = any_positive ? 0 : 5; k <= (any_negative ? 10 : 5); ++k) {
    legend.push_back(k <= 5 ? scale.highest * (5 - k) / 5.0 : scale.lowest * (k - 5) / 5.0);
  }
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const double y = top + 12.0 * static_cast<double>(k);
    svg += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"18\" height=\"12\" fill=\"{}\"/>"
        "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\">{}%</text>\n",
        lx, y, margin_colour(legend[k], scale), lx + 24, y + 10,
        legend[k] == 0.0                  ? std::string("0")
        : std::abs(100 * legend[k]) >= 10 ? fmt::format("{:+.0f}", 100 * legend[k])
                                          : fmt::format("{:+.2g}", 100 * legend[k]));
  }
  svg += "</svg>\n";
  return svg;
}

std::string margin_curve(const SweepResult& r) {
  const sweep::Vary& vx = r.varies[0];
  const bool by_value = numeric(vx);
  std::vector<std::pair<double, double>> points;  // (x, margin)
  std::vector<const VariantResult*> shown;
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  for (std::size_t i = 0; i < r.variants.size(); ++i) {
    const VariantResult& v = r.variants[i];
    if (!v.worst_margin) continue;
    const double x = by_value ? *sweep::parse_number(v.values[0]) : static_cast<double>(i);
    const double y = 100.0 * *v.worst_margin;
    if (points.empty()) {
      xmin = xmax = x;
      ymin = ymax = y;
    }
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
    points.emplace_back(x, y);
    shown.push_back(&v);
  }
  if (points.empty()) return "";
  ymin = std::min(ymin, 0.0);
  ymax = std::max(ymax, 0.0);
  if (xmax == xmin) {
    xmin -= 1;
    xmax += 1;
  }
  if (ymax == ymin) ymax = ymin + 1;
  const double pad = 0.05 * (ymax - ymin);
  ymin -= pad;
  ymax += pad;
  const double left = 70, top = 40, w = 640, h = 300;
  const auto sx = [&](double x) { return left + w * (x - xmin) / (xmax - xmin); };
  const auto sy = [&](double y) { return top + h * (ymax - y) / (ymax - ymin); };
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<text x=\"{2:.0f}\" y=\"20\" font-size=\"14\" font-weight=\"bold\">worst margin of every "
      "limit check [%] (below 0: violated)</text>\n"
      "<rect x=\"{2:.0f}\" y=\"{3:.0f}\" width=\"{4:.0f}\" height=\"{5:.0f}\" fill=\"none\" "
      "stroke=\"#888888\"/>\n"
      "<line x1=\"{2:.0f}\" x2=\"{6:.0f}\" y1=\"{7:.1f}\" y2=\"{7:.1f}\" stroke=\"#c62828\" "
      "stroke-dasharray=\"4 3\"/>\n",
      left + w + 30, top + h + 60, left, top, w, h, left + w, sy(0.0));
  std::string line;
  for (const auto& [x, y] : points) line += fmt::format("{:.1f},{:.1f} ", sx(x), sy(y));
  svg += fmt::format(
      "<polyline fill=\"none\" stroke=\"#1f5fa8\" stroke-width=\"2\" "
      "points=\"{}\"/>\n",
      line);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const VariantResult& v = *shown[k];
    svg += fmt::format(
        "<a href=\"#{0}\"><circle cx=\"{1:.1f}\" cy=\"{2:.1f}\" r=\"4\" fill=\"{3}\">"
        "<title>{0}: {4}; worst margin {5}</title></circle></a>\n",
        v.id, sx(points[k].first), sy(points[k].second),
        points[k].second < 0 ? "#c62828" : "#1a7f37", xml_escape(values_label(r, v)),
        percent(v.worst_margin));
  }
  for (int k = 0; k <= 4; ++k) {
    const double y = ymin + (ymax - ymin) * k / 4.0;
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.1f}\" text-anchor=\"end\">{:.0f}</text>\n",
                       left - 6, sy(y) + 4, y);
  }
  if (by_value) {
    for (int k = 0; k <= 4; ++k) {
      const double x = xmin + (xmax - xmin) * k / 4.0;
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.0f}\" text-anchor=\"middle\">{:.6g}</text>\n",
                         sx(x), top + h + 16, x);
    }
  } else {
    for (std::size_t k = 0; k < points.size(); ++k) {
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.0f}\" text-anchor=\"middle\">{}</text>\n",
                         sx(points[k].first), top + h + 16, xml_escape(shown[k]->values[0]));
    }
  }
  svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" text-anchor=\"middle\">{}</text>\n",
                     left + w / 2, top + h + 40, xml_escape(vx.path));
  svg += "</svg>\n";
  return svg;
}

}  // namespace

nlohmann::json sweep_json(const SweepResult& r) {
  nlohmann::json j;
  j["schema"] = "wiresim.sweep/1";
  j["job"] = r.job_name;
  j["job_file"] = r.job_file;
  j["mode"] = r.zip ? "zip" : "grid";
  j["parallel"] = r.parallel;
  j["wall_seconds"] = r.seconds;
  nlohmann::json varied = nlohmann::json::array();
  for (const sweep::Vary& v : r.varies) {
    nlohmann::json values = nlohmann::json::array();
    for (const std::string& x : v.values) values.push_back(value_json(v, x));
    varied.push_back({{"path", v.path},
                      {"key", v.indexed_path},
                      {"job_value", v.job_value},
                      {"values", values}});
  }
  j["varied"] = varied;
  const sweep::VerdictCounts c = sweep::count_verdicts(r);
  j["counts"] = {{"variants", r.variants.size()},
                 {"passed", c.passed},
                 {"limit_violated", c.limit_violated},
                 {"invalid", c.invalid},
                 {"solver_failure", c.solver_failure},
                 {"output_error", c.output_error},
                 {"crashed", c.crashed}};
  j["passed"] = !r.variants.empty() && c.passed == static_cast<int>(r.variants.size());
  nlohmann::json variants = nlohmann::json::array();
  for (const VariantResult& v : r.variants) {
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t i = 0; i < r.varies.size() && i < v.values.size(); ++i) {
      values[r.varies[i].path] = value_json(r.varies[i], v.values[i]);
    }
    nlohmann::json checks = nlohmann::json::array();
    for (const CheckResult& k : v.checks) {
      checks.push_back({{"cable", k.cable},
                        {"limit", k.limit},
                        {"unit", k.unit},
                        {"limit_value", k.limit_value},
                        {"worst_value", optional_json(k.worst_value)},
                        {"margin", optional_json(k.margin)},
                        {"status", k.status},
                        {"passed", k.status == "passed"},
                        {"step", k.step},
                        {"time", k.time},
                        {"s", k.s},
                        {"where", k.where},
                        {"reason", k.reason}});
    }
    variants.push_back(
        {{"id", v.id},
         {"values", values},
         {"job_file", v.job_file},
         {"run_dir", v.run_dir},
         {"exit_code", v.process.started && v.process.signal == 0
                           ? nlohmann::json(v.process.exit_code)
                           : nlohmann::json(nullptr)},
         {"signal",
          v.process.signal != 0 ? nlohmann::json(v.process.signal) : nlohmann::json(nullptr)},
         {"verdict", sweep::verdict_name(v.verdict)},
         {"seconds", v.process.seconds},
         {"status", v.has_report ? nlohmann::json(v.report_status) : nlohmann::json(nullptr)},
         {"failure", v.failure},
         {"worst_margin", optional_json(v.worst_margin)},
         {"worst_check", v.worst_check},
         {"message", v.message},
         {"checks", checks}});
  }
  j["variants"] = variants;
  return j;
}

std::string sweep_csv(const SweepResult& r) {
  const std::vector<CheckKey> keys = sweep::check_keys(r);
  std::string csv = "id";
  for (const sweep::Vary& v : r.varies) csv += fmt::format(",{}", csv_field(v.path));
  csv += ",exit_code,verdict,worst_margin,worst_check";
  for (const CheckKey& k : keys) {
    const std::string name = k.cable + "." + k.limit;
    csv += fmt::format(",{},{},{}", csv_field(name + ".status"), csv_field(name + ".worst"),
                       csv_field(name + ".margin"));
  }
  csv += "\n";
  for (const VariantResult& v : r.variants) {
    csv += v.id;
    for (const std::string& x : v.values) csv += fmt::format(",{}", csv_field(x));
    csv += fmt::format(",{},{},{},{}", exit_text(v), sweep::verdict_name(v.verdict),
                       csv_number(v.worst_margin), csv_field(v.worst_check));
    for (const CheckKey& k : keys) {
      const CheckResult* c = sweep::find_check(v, k);
      if (c == nullptr) {
        csv += ",,,";
      } else {
        csv +=
            fmt::format(",{},{},{}", c->status, csv_number(c->worst_value), csv_number(c->margin));
      }
    }
    csv += "\n";
  }
  return csv;
}

std::string sweep_junit_xml(const SweepResult& r) {
  int tests = 0, failures = 0, errors = 0;
  std::string cases;
  for (const VariantResult& v : r.variants) {
    const std::string classname = xml_escape(v.id + " " + values_label(r, v));
    ++tests;
    cases += fmt::format("    <testcase classname=\"{}\" name=\"run\">", classname);
    const std::string why =
        xml_escape(fmt::format("{} (exit {}): {}", verdict_label(v.verdict), exit_text(v),
                               v.message.empty() ? v.failure : v.message));
    if (v.verdict == Verdict::kSolverFailure) {
      ++failures;
      cases += fmt::format("<failure message=\"{}\"/>", why);
    } else if (v.verdict == Verdict::kInvalid || v.verdict == Verdict::kOutputError ||
               v.verdict == Verdict::kCrashed) {
      ++errors;
      cases += fmt::format("<error message=\"{}\"/>", why);
    }
    cases += "</testcase>\n";
    for (const CheckResult& c : v.checks) {
      ++tests;
      cases += fmt::format("    <testcase classname=\"{}\" name=\"{}\">", classname,
                           xml_escape(c.cable + " " + c.limit));
      const std::string what = xml_escape(
          c.status == "not_evaluated"
              ? "not evaluated: " + c.reason
              : fmt::format("worst {} {} against the limit {} {}, margin {}, at step {}, t = "
                            "{:.3f} s, s = {:.3f} m ({})",
                            c.worst_value ? fmt::format("{:.4g}", *c.worst_value) : "none", c.unit,
                            fmt::format("{:.4g}", c.limit_value), c.unit, percent(c.margin), c.step,
                            c.time, c.s, c.where));
      if (c.status == "failed") {
        ++failures;
        cases += fmt::format("<failure message=\"{}\"/>", what);
      } else if (c.status != "passed") {
        ++errors;
        cases += fmt::format("<error message=\"{}\"/>", what);
      }
      cases += "</testcase>\n";
    }
  }
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += fmt::format(
      "<testsuites name=\"wiresim sweep\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\">\n"
      "  <testsuite name=\"{3}\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\">\n",
      tests, failures, errors, xml_escape(r.job_name + " sweep"));
  xml += cases;
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

std::string sweep_margin_svg(const SweepResult& r) {
  const bool any = std::any_of(r.variants.begin(), r.variants.end(),
                               [](const VariantResult& v) { return v.worst_margin.has_value(); });
  if (!any || r.varies.empty()) return "";
  if (r.varies.size() == 2 && !r.zip) return heat_map(r);
  if (r.varies.size() == 1 || (r.zip && r.varies.size() == 2)) return margin_curve(r);
  return "";
}

std::string sweep_index_html(const SweepResult& r) {
  const sweep::VerdictCounts counts = sweep::count_verdicts(r);
  const bool passed = !r.variants.empty() && counts.passed == static_cast<int>(r.variants.size());
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"/>"
      "<title>wiresim sweep: {0}</title>\n"
      "<style>body{{font-family:sans-serif;margin:24px;color:#222}}"
      "table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:3px 6px;"
      "text-align:right;white-space:nowrap}}th{{background:#f2f2f2}}"
      ".pass{{color:#1a7f37;font-weight:bold}}.fail{{color:#c62828;font-weight:bold}}"
      ".na{{color:#9a5b00;font-weight:bold}}td.l{{text-align:left}}"
      "tr:target{{background:#fff6c8}}</style></head><body>\n"
      "<h1>wiresim sweep: {0}</h1>\n<p>Job <code>{1}</code>, {2} of {3}; {4} at a time, "
      "{5:.1f} s.</p>\n<p class=\"{6}\">{7}</p>\n",
      xml_escape(r.job_name), xml_escape(r.job_file),
      r.zip ? "the values taken pairwise" : "the grid",
      r.varies.size() == 1 ? "one key" : fmt::format("{} keys", r.varies.size()), r.parallel,
      r.seconds, passed ? "pass" : "fail",
      xml_escape((passed ? "PASS: " : "FAIL: ") + sweep::describe(counts)));
  html += "<table><tr><th>varied key</th><th>in the job</th><th>values</th></tr>\n";
  for (const sweep::Vary& v : r.varies) {
    std::string values;
    for (const std::string& x : v.values) values += (values.empty() ? "" : ", ") + x;
    html += fmt::format(
        "<tr><td class=\"l\"><code>{}</code>{}</td><td>{}</td><td class=\"l\">{}"
        "</td></tr>\n",
        xml_escape(v.path),
        v.path == v.indexed_path ? "" : " (<code>" + xml_escape(v.indexed_path) + "</code>)",
        xml_escape(v.job_value), xml_escape(values));
  }
  html += "</table>\n";
  const std::string svg = sweep_margin_svg(r);
  if (!svg.empty()) {
    html +=
        "<h2>Worst margin</h2>\n<p>The smallest margin (limit − worst)/limit of all limit "
        "checks of each variant; negative: a limit is violated. Click a cell or point for "
        "its row.</p>\n" +
        svg;
  }
  const std::vector<CheckKey> keys = sweep::check_keys(r);
  html += "<h2>Variants</h2>\n<table><tr><th>variant</th>";
  for (const sweep::Vary& v : r.varies) html += "<th>" + xml_escape(v.path) + "</th>";
  html += "<th>result</th><th>exit</th><th>worst margin</th><th>worst check</th>";
  for (const CheckKey& k : keys) {
    html += fmt::format("<th>{}<br/>{}</th>", xml_escape(k.cable), xml_escape(k.limit));
  }
  html += "<th>files</th><th>note</th></tr>\n";
  for (const VariantResult& v : r.variants) {
    const bool has_html =
        v.has_report &&
        v.verdict != Verdict::kInvalid;  // a report.html is written with report.json
    html += fmt::format(
        "<tr id=\"{0}\"><td class=\"l\">{1}</td>", v.id,
        has_html ? fmt::format("<a href=\"{}/report.html\">{}</a>", xml_escape(v.run_dir), v.id)
                 : v.id);
    for (const std::string& x : v.values) html += "<td>" + xml_escape(x) + "</td>";
    const char* css = v.verdict == Verdict::kPassed ? "pass" : "fail";
    html += fmt::format(
        "<td class=\"{}\">{}</td><td>{}</td><td class=\"{}\">{}</td>"
        "<td class=\"l\">{}</td>",
        css, verdict_label(v.verdict), exit_text(v),
        v.worst_margin && *v.worst_margin < 0 ? "fail" : "", percent(v.worst_margin),
        xml_escape(v.worst_check));
    for (const CheckKey& k : keys) {
      const CheckResult* c = sweep::find_check(v, k);
      if (c == nullptr) {
        html += "<td></td>";
        continue;
      }
      const std::string title =
          c->status == "not_evaluated"
              ? "not evaluated: " + c->reason
              : fmt::format("worst {} {}, limit {} {}, step {}, t = {:.3f} s, s = {:.3f} m ({})",
                            c->worst_value ? fmt::format("{:.4g}", *c->worst_value) : "none",
                            c->unit, fmt::format("{:.4g}", c->limit_value), c->unit, c->step,
                            c->time, c->s, c->where);
      html += fmt::format("<td class=\"{}\" title=\"{}\">{} {}</td>", check_css(c->status),
                          xml_escape(title), check_label(c->status), percent(c->margin));
    }
    html += fmt::format(
        "<td class=\"l\"><a href=\"{}\">job</a> <a href=\"{}/log.txt\">log</a>"
        "</td><td class=\"l\">{}</td></tr>\n",
        xml_escape(v.job_file), xml_escape(v.run_dir),
        xml_escape(v.verdict == Verdict::kPassed ? "" : v.message));
  }
  html +=
      "</table>\n<p>Each cell: the check's result and its margin; hover for the worst value "
      "and where it occurs. The same data: <a href=\"sweep.json\">sweep.json</a>, "
      "<a href=\"sweep.csv\">sweep.csv</a>, <a href=\"junit.xml\">junit.xml</a>.</p>\n"
      "</body></html>\n";
  return html;
}

}  // namespace wiresim::reports
