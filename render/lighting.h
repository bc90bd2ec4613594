// Two directional lights fixed to the camera (a key light from the upper left, a weak fill from
// the right) with Lambert diffuse and Blinn-Phong specular: shapes read clearly from any view and
// lighting never flickers as the camera is held still over a sequence.
#pragma once

#include <array>

#include <Eigen/Core>

#include "render/scene.h"

namespace wiresim::render {

struct DirectionalLight {
  Eigen::Vector3d towards_light_E;  // eye frame (x right, y up, z towards the viewer); any length
  float diffuse = 0.0f;
  float specular = 0.0f;
};

struct Lighting {
  float ambient = 0.30f;
  std::array<DirectionalLight, 2> lights = {{
      {Eigen::Vector3d(-0.35, 0.55, 1.0), 0.62f, 0.30f},
      {Eigen::Vector3d(0.7, -0.2, 0.45), 0.22f, 0.0f},
  }};
  float shininess = 40.0f;  // GL caps it at 128
};

// Loads lighting into the fixed-function pipeline, with the body's vertex colour as ambient and
// diffuse material and white specular. Call with the identity modelview so the lights stay in
// the eye frame.
void apply_lighting(const Lighting& lighting);

// The colour the fixed-function pipeline computes for a surface of colour c whose unit normal,
// in the eye frame, is normal_E (non-local viewer, components clamped to [0, 1]). A reference
// for tests and for anyone changing the lights.
[[nodiscard]] Colour shade(const Colour& c, const Eigen::Vector3d& normal_E,
                           const Lighting& lighting);

}  // namespace wiresim::render
