// The renderer's output: an 8-bit RGB frame, rows top-down, the layout PNG wants.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wiresim::render {

struct Rgb8 {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row 0 is the top of the picture.

  // Pixel (x, y) with x to the right and y down from the top-left; no bounds check beyond assert.
  [[nodiscard]] Rgb8 at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                           static_cast<std::size_t>(x)) *
                          3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

}  // namespace wiresim::render
