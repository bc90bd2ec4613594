#include "render/text_overlay.h"

#include <cairo-ft.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "render/colormap.h"

namespace wiresim::render {
namespace {

// One FreeType library for the process: cairo may keep a font face (and so its FT_Face) alive
// in its cache after we drop it, so the library must outlive every face; it is never freed.
FT_Library freetype_library() {
  static FT_Library library = [] {
    FT_Library lib = nullptr;
    if (FT_Init_FreeType(&lib) != 0) throw std::runtime_error("render: FT_Init_FreeType failed");
    return lib;
  }();
  return library;
}

const cairo_user_data_key_t kFaceKey{};

void done_face(void* face) {
  FT_Done_Face(static_cast<FT_Face>(face));
}

std::string format_tick(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

double text_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

PixelRect to_rect(double x0, double y0, double x1, double y1, int width, int height) {
  // Cairo antialiasing can touch the pixel beyond a fractional edge; round outwards.
  return {std::clamp(static_cast<int>(std::floor(x0)), 0, width),
          std::clamp(static_cast<int>(std::floor(y0)), 0, height),
          std::clamp(static_cast<int>(std::ceil(x1)), 0, width),
          std::clamp(static_cast<int>(std::ceil(y1)), 0, height)};
}

// Backs a panel with translucent white and clips all further drawing to it, so the returned
// rectangles are a promise, not an estimate.
void panel(cairo_t* cr, const PixelRect& r) {
  cairo_reset_clip(cr);
  cairo_rectangle(cr, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
  cairo_clip_preserve(cr);
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.72);
  cairo_fill(cr);
}

bool overlaps(const PixelRect& a, const PixelRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// Each callout: a ring around its point (a white halo under it keeps it visible on any colour)
// and a text box beside it, joined by a leader line. A box goes to the first free corner
// around its ring (up right, down right, up left, down left: free of the boxes and panels drawn
// before it), else up right moved down past what it overlaps. Returns the rectangles changed.
std::vector<PixelRect> draw_callouts(cairo_t* cr, const std::vector<PixelCallout>& callouts,
                                     double size, const cairo_font_extents_t& fe,
                                     const BgraView& frame, const std::vector<PixelRect>& taken) {
  std::vector<PixelRect> out;
  std::vector<PixelRect> occupied = taken;
  const double ring = std::max(5.0, std::round(0.7 * size));
  const double pad = std::round(0.4 * size);
  const double line = std::ceil(fe.ascent + fe.descent);
  for (const PixelCallout& c : callouts) {
    double widest = 0.0;
    for (const std::string& s : c.lines) widest = std::max(widest, text_width(cr, s));
    const double box_w = widest + 2.0 * pad;
    const double box_h = static_cast<double>(c.lines.size()) * line + pad;
    // The four corners around the ring first, nearest the point; then down the first side.
    const double max_x = std::max(0.0, frame.width - box_w);
    const double max_y = std::max(0.0, frame.height - box_h);
    const auto free = [&](const PixelRect& b) {
      return std::none_of(occupied.begin(), occupied.end(),
                          [&](const PixelRect& r) { return overlaps(r, b); });
    };
    double bx = 0.0;
    double by = 0.0;
    PixelRect box;
    bool placed = false;
    for (const double sx : {1.0, -1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        if (placed) continue;
        bx = std::clamp(sx > 0 ? c.x + 2.0 * ring : c.x - 2.0 * ring - box_w, 0.0, max_x);
        by = std::clamp(sy < 0 ? c.y - 2.0 * ring - box_h : c.y + 2.0 * ring, 0.0, max_y);
        box = to_rect(bx, by, bx + box_w, by + box_h, frame.width, frame.height);
        placed = free(box);
      }
    }
    if (!placed) {
      bx = std::clamp(c.x + 2.0 * ring, 0.0, max_x);
      by = std::clamp(c.y - 2.0 * ring - box_h, 0.0, max_y);
      box = to_rect(bx, by, bx + box_w, by + box_h, frame.width, frame.height);
      for (int tries = 0; tries < 16 && !free(box); ++tries) {
        const auto hit = std::find_if(occupied.begin(), occupied.end(),
                                      [&](const PixelRect& r) { return overlaps(r, box); });
        by = std::min(static_cast<double>(hit->y1) + 1.0, max_y);
        box = to_rect(bx, by, bx + box_w, by + box_h, frame.width, frame.height);
      }
    }
    // The ring, its leader and its box are all the callout changes.
    const double lx = std::clamp(c.x, bx, bx + box_w);
    const double ly = std::clamp(c.y, by, by + box_h);
    const PixelRect ring_rect = to_rect(
        std::min(c.x - ring, lx) - 3.0, std::min(c.y - ring, ly) - 3.0,
        std::max(c.x + ring, lx) + 3.0, std::max(c.y + ring, ly) + 3.0, frame.width, frame.height);
    cairo_reset_clip(cr);
    cairo_rectangle(cr, ring_rect.x0, ring_rect.y0, ring_rect.x1 - ring_rect.x0,
                    ring_rect.y1 - ring_rect.y0);
    cairo_rectangle(cr, box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
    cairo_clip(cr);
    const double dx = lx - c.x;
    const double dy = ly - c.y;
    const double d = std::hypot(dx, dy);
    for (const bool halo : {true, false}) {
      if (halo) {
        cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
        cairo_set_line_width(cr, 5.0);
      } else if (c.violated) {
        cairo_set_source_rgb(cr, kOverLimitColour.r, kOverLimitColour.g, kOverLimitColour.b);
        cairo_set_line_width(cr, 2.5);
      } else {
        cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
        cairo_set_line_width(cr, 2.5);
      }
      cairo_new_path(cr);
      cairo_arc(cr, c.x, c.y, ring, 0.0, 2.0 * std::numbers::pi);
      cairo_stroke(cr);
      if (d > ring) {
        cairo_move_to(cr, c.x + dx / d * ring, c.y + dy / d * ring);
        cairo_line_to(cr, lx, ly);
        cairo_stroke(cr);
      }
    }
    cairo_rectangle(cr, box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
    cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.88);
    cairo_fill_preserve(cr);
    if (c.violated) {
      cairo_set_source_rgb(cr, kOverLimitColour.r, kOverLimitColour.g, kOverLimitColour.b);
    } else {
      cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    }
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.08, 0.08, 0.10);
    double y = box.y0 + 0.5 * pad + fe.ascent;
    for (const std::string& s : c.lines) {
      cairo_move_to(cr, box.x0 + pad, y);
      cairo_show_text(cr, s.c_str());
      y += line;
    }
    occupied.push_back(box);
    out.push_back(ring_rect);
    out.push_back(box);
  }
  cairo_reset_clip(cr);
  return out;
}

}  // namespace

struct TextOverlay::Font {
  cairo_font_face_t* face = nullptr;
  ~Font() {
    if (face != nullptr) cairo_font_face_destroy(face);
  }
};

TextOverlay::TextOverlay(const std::string& font_path) : font_(std::make_unique<Font>()) {
  static std::mutex freetype_mutex;  // FT_New_Face on one library is not thread-safe
  FT_Face ft_face = nullptr;
  {
    const std::lock_guard<std::mutex> lock(freetype_mutex);
    if (FT_New_Face(freetype_library(), font_path.c_str(), 0, &ft_face) != 0) {
      throw std::runtime_error("render: cannot load font '" + font_path +
                               "' (install fonts-dejavu-core or pass another TrueType file)");
    }
  }
  font_->face = cairo_ft_font_face_create_for_ft_face(ft_face, 0);
  // The FT_Face must live as long as cairo's face, which cairo may cache beyond our destroy.
  if (cairo_font_face_set_user_data(font_->face, &kFaceKey, ft_face, done_face) !=
      CAIRO_STATUS_SUCCESS) {
    cairo_font_face_destroy(font_->face);
    font_->face = nullptr;
    FT_Done_Face(ft_face);
    throw std::runtime_error("render: cairo could not take the font face");
  }
}

TextOverlay::~TextOverlay() = default;

std::vector<PixelRect> TextOverlay::draw(const BgraView& frame, const Overlay& overlay) const {
  std::vector<PixelRect> touched;
  if (overlay.lines.empty() && !overlay.show_colour_bar && overlay.callouts.empty()) {
    return touched;
  }
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      frame.data, CAIRO_FORMAT_ARGB32, frame.width, frame.height, frame.stride);
  cairo_t* cr = cairo_create(surface);
  cairo_set_font_face(cr, font_->face);
  const double size = std::clamp(frame.height / 45.0, 9.0, 28.0);
  cairo_set_font_size(cr, size);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  const double pad = std::round(0.6 * size);
  const double line = std::ceil(fe.ascent + fe.descent);

  if (!overlay.lines.empty()) {
    double widest = 0.0;
    for (const auto& s : overlay.lines) widest = std::max(widest, text_width(cr, s));
    const PixelRect r = to_rect(pad, pad, pad + widest + 2.0 * pad,
                                pad + static_cast<double>(overlay.lines.size()) * line + pad,
                                frame.width, frame.height);
    panel(cr, r);
    cairo_set_source_rgb(cr, 0.08, 0.08, 0.10);
    double y = r.y0 + 0.5 * pad + fe.ascent;
    for (const auto& s : overlay.lines) {
      cairo_move_to(cr, r.x0 + pad, y);
      cairo_show_text(cr, s.c_str());
      y += line;
    }
    touched.push_back(r);
  }

  if (overlay.show_colour_bar) {
    const std::vector<double> ticks = nice_ticks(overlay.field_min, overlay.field_max, 6);
    std::vector<std::string> labels;
    double widest = 0.0;
    for (const double t : ticks) {
      labels.push_back(format_tick(t));
      widest = std::max(widest, text_width(cr, labels.back()));
    }
    const double bar_w = std::round(1.1 * size);
    const double bar_h = std::round(0.45 * frame.height);
    const double tick_len = std::round(0.4 * size);
    const double right = frame.width - pad;
    const double bar_x1 = right - pad - widest - tick_len;
    const double bar_x0 = bar_x1 - bar_w;
    const double bar_y0 = std::round(0.5 * (frame.height - bar_h) + line);
    const double bar_y1 = bar_y0 + bar_h;
    const double label_w = text_width(cr, overlay.colour_bar_label);
    const double limit_w =
        std::isfinite(overlay.field_limit) && overlay.field_limit < overlay.field_max
            ? text_width(cr, "limit") + std::round(0.4 * size) + 0.3 * pad
            : 0.0;
    const double left = std::min(bar_x0 - limit_w, right - pad - label_w) - pad;
    const double top = bar_y0 - line - pad - 0.5 * line;
    const PixelRect r =
        to_rect(left, top, right, bar_y1 + 0.5 * line + pad, frame.width, frame.height);
    panel(cr, r);

    // Top of the bar is the maximum, as on any plot axis. With a limit the ramp ends at it and
    // the part above is one flat over-limit colour, with a sharp edge at the limit.
    const double lo = overlay.field_min;
    const double hi = overlay.field_max;
    const double limit = overlay.field_limit;
    const double span_bar = hi - lo;
    const bool limit_on_bar = std::isfinite(limit) && span_bar > 0.0 && limit < hi;
    const double t_limit = limit_on_bar ? std::max(0.0, (limit - lo) / span_bar) : 1.0;
    cairo_pattern_t* ramp = cairo_pattern_create_linear(0.0, bar_y1, 0.0, bar_y0);
    constexpr int kStops = 64;
    for (int k = 0; k <= kStops; ++k) {
      const double t = t_limit * k / kStops;
      const Colour c = viridis(static_cast<double>(k) / kStops);
      cairo_pattern_add_color_stop_rgb(ramp, t, c.r, c.g, c.b);
    }
    if (limit_on_bar) {
      const Colour& m = kOverLimitColour;
      cairo_pattern_add_color_stop_rgb(ramp, t_limit, m.r, m.g, m.b);
      cairo_pattern_add_color_stop_rgb(ramp, 1.0, m.r, m.g, m.b);
    }
    cairo_rectangle(cr, bar_x0, bar_y0, bar_w, bar_h);
    cairo_set_source(cr, ramp);
    cairo_fill_preserve(cr);
    cairo_pattern_destroy(ramp);
    cairo_set_source_rgb(cr, 0.08, 0.08, 0.10);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    if (limit_on_bar) {
      // The limit: a heavy line across the bar and out to the left, labelled.
      const double y = std::round(bar_y1 - t_limit * bar_h) + 0.5;
      cairo_set_line_width(cr, 2.0);
      cairo_move_to(cr, bar_x0 - tick_len, y);
      cairo_line_to(cr, bar_x1, y);
      cairo_stroke(cr);
      cairo_set_line_width(cr, 1.0);
      const std::string word = "limit";
      cairo_move_to(cr, bar_x0 - tick_len - 0.3 * pad - text_width(cr, word),
                    y + 0.5 * (fe.ascent - fe.descent));
      cairo_show_text(cr, word.c_str());
    }

    const double span = overlay.field_max - overlay.field_min;
    for (std::size_t k = 0; k < ticks.size(); ++k) {
      // A degenerate range still shows its value at both ends of the bar.
      const double u = span > 0.0 ? (ticks[k] - overlay.field_min) / span : (k == 0 ? 0.0 : 1.0);
      const double y = std::round(bar_y1 - u * bar_h) + 0.5;
      cairo_move_to(cr, bar_x1, y);
      cairo_line_to(cr, bar_x1 + tick_len, y);
      cairo_stroke(cr);
      cairo_move_to(cr, bar_x1 + tick_len + 0.3 * pad, y + 0.5 * (fe.ascent - fe.descent));
      cairo_show_text(cr, labels[k].c_str());
    }
    cairo_move_to(cr, right - pad - label_w, bar_y0 - 0.5 * line - fe.descent);
    cairo_show_text(cr, overlay.colour_bar_label.c_str());
    touched.push_back(r);
  }

  for (const PixelRect& r : draw_callouts(cr, overlay.callouts, size, fe, frame, touched)) {
    touched.push_back(r);
  }

  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_destroy(surface);
  return touched;
}

}  // namespace wiresim::render
