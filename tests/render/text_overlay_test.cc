#include "render/text_overlay.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace wiresim::render {
namespace {

struct Frame {
  int width, height;
  std::vector<std::uint8_t> bgra;
  Frame(int w, int h) : width(w), height(h), bgra(static_cast<std::size_t>(w * h * 4), 0) {
    for (std::size_t i = 0; i < bgra.size(); i += 4) {
      bgra[i] = 120;      // B
      bgra[i + 1] = 90;   // G
      bgra[i + 2] = 60;   // R
      bgra[i + 3] = 255;  // A
    }
  }
  BgraView view() { return {bgra.data(), width, height, width * 4}; }
  int luma(int x, int y) const {
    const std::uint8_t* p = &bgra[static_cast<std::size_t>((y * width + x) * 4)];
    return (p[0] + p[1] + p[2]) / 3;
  }
};

Overlay sample_overlay() {
  Overlay o;
  o.lines = {"job: demo", "step 12 / 40   t = 1.200 s", "q = [0.10, -0.50, 1.20] rad",
             "max bending stress 123.4 MPa"};
  o.colour_bar_label = "bending stress [MPa]";
  o.field_min = 0.0;
  o.field_max = 150.0;
  return o;
}

TEST(TextOverlay, ChangesPixelsOnlyInsideReportedRects) {
  Frame before(640, 360);
  Frame after = before;
  const TextOverlay overlay;
  const std::vector<PixelRect> rects = overlay.draw(after.view(), sample_overlay());
  ASSERT_EQ(rects.size(), 2u);  // text panel, colour bar
  int changed = 0;
  int dark_text = 0;
  for (int y = 0; y < before.height; ++y) {
    for (int x = 0; x < before.width; ++x) {
      const bool inside = rects[0].contains(x, y) || rects[1].contains(x, y);
      const bool differs = before.luma(x, y) != after.luma(x, y);
      if (differs) {
        ++changed;
        ASSERT_TRUE(inside) << "pixel (" << x << ", " << y << ") changed outside the overlay";
      }
      if (rects[0].contains(x, y) && after.luma(x, y) < 40) ++dark_text;
    }
  }
  EXPECT_GT(changed, 1000);
  // Glyphs are drawn in near-black on a light panel: a real font leaves many dark pixels.
  EXPECT_GT(dark_text, 200);
  // Text panel at the top left, colour bar at the right.
  EXPECT_LT(rects[0].x0, 20);
  EXPECT_LT(rects[0].y0, 20);
  EXPECT_GT(rects[1].x1, 600);
}

TEST(TextOverlay, DifferentTextGivesDifferentPixels) {
  Frame a(320, 180);
  Frame b(320, 180);
  Overlay o = sample_overlay();
  o.show_colour_bar = false;
  const TextOverlay overlay;
  overlay.draw(a.view(), o);
  o.lines[1] = "step 13 / 40   t = 1.300 s";
  overlay.draw(b.view(), o);
  EXPECT_NE(a.bgra, b.bgra);
}

TEST(TextOverlay, EmptyOverlayDrawsNothing) {
  Frame before(100, 80);
  Frame after = before;
  Overlay o;
  o.show_colour_bar = false;
  EXPECT_TRUE(TextOverlay().draw(after.view(), o).empty());
  EXPECT_EQ(before.bgra, after.bgra);
}

TEST(TextOverlay, MissingFontIsAClearError) {
  EXPECT_THROW(TextOverlay("/no/such/font.ttf"), std::runtime_error);
}

}  // namespace
}  // namespace wiresim::render
