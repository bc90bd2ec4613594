#include "render/text_overlay.h"

#include <cairo-ft.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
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
  if (overlay.lines.empty() && !overlay.show_colour_bar) return touched;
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
    const double left = std::min(bar_x0, right - pad - label_w) - pad;
    const double top = bar_y0 - line - pad - 0.5 * line;
    const PixelRect r =
        to_rect(left, top, right, bar_y1 + 0.5 * line + pad, frame.width, frame.height);
    panel(cr, r);

    // Top of the bar is the maximum, as on any plot axis.
    cairo_pattern_t* ramp = cairo_pattern_create_linear(0.0, bar_y1, 0.0, bar_y0);
    constexpr int kStops = 64;
    for (int k = 0; k <= kStops; ++k) {
      const double t = static_cast<double>(k) / kStops;
      const Colour c = viridis(t);
      cairo_pattern_add_color_stop_rgb(ramp, t, c.r, c.g, c.b);
    }
    cairo_rectangle(cr, bar_x0, bar_y0, bar_w, bar_h);
    cairo_set_source(cr, ramp);
    cairo_fill_preserve(cr);
    cairo_pattern_destroy(ramp);
    cairo_set_source_rgb(cr, 0.08, 0.08, 0.10);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);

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

  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_destroy(surface);
  return touched;
}

}  // namespace wiresim::render
