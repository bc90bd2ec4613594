// 2-D annotations on a finished frame: text lines and the colour bar with its ticks and units,
// set in a real TrueType font by cairo + FreeType (DejaVu Sans from fonts-dejavu-core).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/scene.h"

namespace wiresim::render {

inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// A frame in cairo's ARGB32 layout: per pixel the bytes B, G, R, A on little-endian machines,
// premultiplied (the renderer keeps A = 255), rows top-down, stride bytes apart.
struct BgraView {
  std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;
};

// Pixels [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  [[nodiscard]] bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

class TextOverlay {
 public:
  // Loads the font file; throws std::runtime_error if FreeType cannot open it.
  explicit TextOverlay(const std::string& font_path = kDefaultFontPath);
  ~TextOverlay();
  TextOverlay(const TextOverlay&) = delete;
  TextOverlay& operator=(const TextOverlay&) = delete;

  // Draws overlay.lines in a panel at the top left and, if overlay.show_colour_bar, the colour
  // bar at the right. Text size follows the frame height. Returns the rectangles it may have
  // changed (every changed pixel lies in one of them); nothing is drawn outside them.
  std::vector<PixelRect> draw(const BgraView& frame, const Overlay& overlay) const;

 private:
  struct Font;
  std::unique_ptr<Font> font_;
};

}  // namespace wiresim::render
