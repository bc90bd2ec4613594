// Scene + Camera -> RGB frame, headless: OSMesa rasterises the 3-D scene into an off-screen
// target (optionally supersampled), the frame is box-filtered down, cairo sets the overlay.
#pragma once

#include <memory>
#include <string>

#include "render/camera.h"
#include "render/image.h"
#include "render/lighting.h"
#include "render/scene.h"
#include "render/text_overlay.h"

namespace wiresim::render {

struct RenderOptions {
  // Anti-aliasing: the scene is drawn at supersample x the size and box-filtered down.
  // 1 turns it off; 2 (four samples per pixel) removes the staircase on cable edges.
  int supersample = 2;
  Colour background{0.93f, 0.94f, 0.96f};
  Colour ground_colour{0.85f, 0.86f, 0.88f};
  Colour grid_colour{0.68f, 0.70f, 0.74f};
  Colour contact_colour{0.92f, 0.12f, 0.10f};  // red: absent from viridis, so it stands out
  Colour clamp_colour{0.22f, 0.24f, 0.28f};
  Colour ring_colour{0.95f, 0.60f, 0.10f};      // MarkerShape::kRing
  Colour guide_colour{0.10f, 0.65f, 0.60f};     // MarkerShape::kGuide
  Colour entrance_colour{0.55f, 0.25f, 0.75f};  // MarkerShape::kEntrance and its axis
  Lighting lighting;
  int body_slices = 32;  // segments around spheres, cylinders and capsules
  int tube_sides = 16;   // segments around the cable
  std::string font_path = kDefaultFontPath;
};

class Renderer {
 public:
  // Creates the GL context and off-screen target for width x height frames on the calling
  // thread. Throws std::invalid_argument for a non-positive size or supersample, and
  // std::runtime_error if OSMesa or the font are unavailable.
  Renderer(int width, int height, RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws scene as seen by camera. Deterministic: the same scene, camera and options give the
  // same pixels. Use a Renderer from one thread at a time (it owns a GL context). Throws
  // std::invalid_argument for inconsistent cable data (see tessellate_tube).
  [[nodiscard]] Image render(const Scene& scene, const Camera& camera);

  [[nodiscard]] int width() const;
  [[nodiscard]] int height() const;
  [[nodiscard]] const RenderOptions& options() const;
  // The GL renderer in use, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  [[nodiscard]] std::string gl_renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wiresim::render
