#include "reports/plot.h"

#include <algorithm>
#include <cmath>

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

namespace wiresim::reports {
namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// A "nice" tick step (1, 2 or 5 times a power of ten) for about `ticks` intervals over span.
double tick_step(double span, int ticks) {
  const double raw = span / ticks;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

void text(cairo_t* cr, double x, double y, const std::string& s,
          double anchor /*0 left..1 right*/) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - anchor * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

}  // namespace

std::string line_plot_svg(const PlotSpec& plot, int width, int height) {
  std::string svg;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append, &svg, width, height);
  cairo_t* cr = cairo_create(surface);
  const double left = 72.0;
  const double right = width - 16.0;
  const double top = 30.0;
  const double bottom = height - 40.0;

  double x0 = 0.0;
  double x1 = 1.0;
  double y0 = 0.0;  // below 0 only for series that go negative (a slip)
  double y1 = 0.0;
  bool any = false;
  for (const auto* series : {&plot.points, &plot.baseline_points}) {
    for (const auto& [x, y] : *series) {
      if (!std::isfinite(y)) continue;
      if (!any) x0 = x1 = x;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
      any = true;
    }
  }
  if (plot.limit) y1 = std::max(y1, *plot.limit);
  if (plot.lower_limit) y0 = std::min(y0, *plot.lower_limit);
  if (!(x1 > x0)) x1 = x0 + 1.0;
  if (!(y1 > 0.0) && !(y0 < 0.0)) y1 = 1.0;
  // With y0 = 0 (every series >= 0) this is the axis of before.
  const double y_step = tick_step((y1 - y0) * 1.05, 5);
  y1 = std::ceil(y1 * 1.05 / y_step) * y_step;
  y0 = std::floor(y0 * 1.05 / y_step) * y_step;
  const auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * (right - left); };
  const auto Y = [&](double y) { return bottom - (y - y0) / (y1 - y0) * (bottom - top); };

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0.13, 0.13, 0.13);
  cairo_set_font_size(cr, 13.0);
  text(cr, left, 18.0, plot.title, 0.0);
  cairo_set_font_size(cr, 11.0);
  // Grid, ticks and tick labels.
  cairo_set_line_width(cr, 1.0);
  const double y_slack = y0 < 0.0 ? 1e-9 * y_step : 0.0;  // the sum of steps may miss 0
  for (double y = y0; y <= y1 * (1.0 + 1e-9) + y_slack; y += y_step) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, Y(y));
    cairo_line_to(cr, right, Y(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.13, 0.13, 0.13);
    text(cr, left - 6.0, Y(y) + 4.0, fmt::format("{:.3g}", y), 1.0);
  }
  const double x_step = tick_step(x1 - x0, 6);
  for (double x = std::ceil(x0 / x_step) * x_step; x <= x1 * (1.0 + 1e-12) + 1e-12; x += x_step) {
    cairo_set_source_rgb(cr, 0.13, 0.13, 0.13);
    cairo_move_to(cr, X(x), bottom);
    cairo_line_to(cr, X(x), bottom + 4.0);
    cairo_stroke(cr);
    text(cr, X(x), bottom + 16.0, fmt::format("{:.4g}", x), 0.5);
  }
  cairo_move_to(cr, left, top);
  cairo_line_to(cr, left, bottom);
  cairo_line_to(cr, right, bottom);
  cairo_stroke(cr);
  text(cr, 0.5 * (left + right), height - 6.0, plot.x_label, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 16.0, 0.5 * (top + bottom));
  cairo_rotate(cr, -M_PI / 2.0);
  text(cr, 0.0, 0.0, plot.y_label, 0.5);
  cairo_restore(cr);
  // The baseline (dashed, lighter), the series over it, then the limit.
  const auto polyline = [&](const std::vector<std::pair<double, double>>& points) {
    bool pen_down = false;
    for (const auto& [x, y] : points) {
      if (!std::isfinite(y)) {
        pen_down = false;
        continue;
      }
      if (pen_down) {
        cairo_line_to(cr, X(x), Y(std::min(y, y1)));
      } else {
        cairo_move_to(cr, X(x), Y(std::min(y, y1)));
        pen_down = true;
      }
    }
    cairo_stroke(cr);
  };
  const double baseline_dash[] = {3.0, 3.0};
  if (!plot.baseline_points.empty()) {
    cairo_set_source_rgb(cr, 0.45, 0.55, 0.75);
    cairo_set_line_width(cr, 1.6);
    cairo_set_dash(cr, baseline_dash, 2, 0.0);
    polyline(plot.baseline_points);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  cairo_set_source_rgb(cr, 0.12, 0.37, 0.75);
  cairo_set_line_width(cr, 1.6);
  polyline(plot.points);
  for (const std::optional<double>& limit : {plot.limit, plot.lower_limit}) {
    if (!limit) continue;
    const double dash[] = {6.0, 4.0};
    cairo_set_source_rgb(cr, 0.84, 0.15, 0.16);
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_move_to(cr, left, Y(*limit));
    cairo_line_to(cr, right, Y(*limit));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  // Legend, top right: this run, the baseline, the limit.
  const bool with_baseline = !plot.baseline_points.empty();
  double lx = right - 170.0 - (with_baseline ? 100.0 : 0.0);
  const double ly = 14.0;
  const auto entry = [&](double r, double g, double b, const double* dash, const std::string& name,
                         double advance) {
    cairo_set_line_width(cr, 2.0);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_set_dash(cr, dash, dash != nullptr ? 2 : 0, 0.0);
    cairo_move_to(cr, lx, ly);
    cairo_line_to(cr, lx + 18.0, ly);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    cairo_set_source_rgb(cr, 0.13, 0.13, 0.13);
    text(cr, lx + 22.0, ly + 4.0, name, 0.0);
    lx += advance;
  };
  entry(0.12, 0.37, 0.75, nullptr, plot.series_name, 110.0);
  if (with_baseline) entry(0.45, 0.55, 0.75, baseline_dash, plot.baseline_name, 100.0);
  const double limit_dash[] = {6.0, 4.0};
  if (plot.limit || plot.lower_limit) entry(0.84, 0.15, 0.16, limit_dash, "limit", 0.0);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  cairo_surface_destroy(surface);
  // Drop the XML declaration so the SVG can sit inline in HTML.
  if (const size_t start = svg.find("<svg"); start != std::string::npos) svg.erase(0, start);
  return svg;
}

}  // namespace wiresim::reports
