// A colour + depth render target of fixed size inside the current GL context. Drawing into it
// instead of OSMesa's own buffer is several times faster under llvmpipe.
#pragma once

#include <cstdint>
#include <vector>

namespace wiresim::render {

class Framebuffer {
 public:
  // Needs a current GL context; throws std::runtime_error if the target is incomplete (e.g.
  // larger than GL_MAX_RENDERBUFFER_SIZE).
  Framebuffer(int width, int height);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Directs drawing here and sets the viewport to the whole target.
  void bind() const;
  // Copies the pixels into rgba (resized to width*height*4), rows bottom-up as GL stores them.
  // RGBA is the renderbuffer's native order: reading BGRA costs llvmpipe three times as much.
  void read_rgba(std::vector<std::uint8_t>& rgba) const;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

 private:
  int width_;
  int height_;
  unsigned framebuffer_ = 0;
  unsigned colour_ = 0;
  unsigned depth_ = 0;
};

}  // namespace wiresim::render
