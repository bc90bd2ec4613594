// An off-screen OpenGL context with no display and no GPU: Mesa's software rasteriser
// (llvmpipe) behind OSMesa. The context's own buffer is a 1x1 dummy; frames are drawn into a
// Framebuffer object, which Mesa renders and reads back much faster than the OSMesa buffer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wiresim::render {

class OsMesaContext {
 public:
  // Creates the context (RGBA, 24-bit depth) and makes it current on the calling thread.
  // Throws std::runtime_error if OSMesa cannot create or bind it.
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Binds the context to the calling thread (a GL context is current on one thread at a time).
  void make_current();
  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  [[nodiscard]] std::string renderer_name() const;

 private:
  void* context_ = nullptr;  // OSMesaContext, kept opaque so callers need no GL headers
  std::vector<std::uint8_t> dummy_buffer_;
};

}  // namespace wiresim::render
