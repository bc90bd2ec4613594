#include "render/renderer.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "render/colormap.h"
#include "render/png_writer.h"

namespace wiresim::render {
namespace {

constexpr int kW = 160;
constexpr int kH = 120;

// Front view of the origin from 2 m: world x is right, z is up in the picture, and a surface
// whose normal points to -y faces the camera, i.e. has eye-frame normal (0, 0, 1).
Camera front_camera() {
  return Camera::look_at({0.0, -2.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 40.0);
}

Scene empty_scene() {
  Scene s;
  s.ground.visible = false;
  s.overlay.show_colour_bar = false;
  return s;
}

int byte(float c) {
  return static_cast<int>(std::lround(c * 255.0f));
}

void expect_colour(const Rgb8& got, const Colour& want, int tolerance, const std::string& what) {
  EXPECT_NEAR(got.r, byte(want.r), tolerance) << what;
  EXPECT_NEAR(got.g, byte(want.g), tolerance) << what;
  EXPECT_NEAR(got.b, byte(want.b), tolerance) << what;
}

Rgb8 pixel_at(const Image& img, const Camera& cam, const Eigen::Vector3d& p_W) {
  const Projection p = cam.project(p_W, img.width, img.height);
  EXPECT_TRUE(p.in_front);
  return img.at(static_cast<int>(p.x), static_cast<int>(p.y));
}

// The shaded colour of a surface facing the camera, as the fixed-function pipeline computes it
// at a vertex. Between vertices Gouraud shading interpolates, which flattens the sharp specular
// peak, so a pixel lies between the matte colour (no specular) and the full one.
struct ColourRange {
  Colour lo, hi;
};
ColourRange facing(const Colour& c) {
  Lighting matte;
  for (auto& l : matte.lights) l.specular = 0.0f;
  return {shade(c, Eigen::Vector3d::UnitZ(), matte), shade(c, Eigen::Vector3d::UnitZ(), {})};
}

void expect_colour(const Rgb8& got, const ColourRange& want, int tolerance,
                   const std::string& what) {
  auto check = [&](int value, float lo, float hi, const char* channel) {
    EXPECT_GE(value, byte(lo) - tolerance) << what << " " << channel;
    EXPECT_LE(value, byte(hi) + tolerance) << what << " " << channel;
  };
  check(got.r, want.lo.r, want.hi.r, "r");
  check(got.g, want.lo.g, want.hi.g, "g");
  check(got.b, want.lo.b, want.hi.b, "b");
}

class RendererTest : public ::testing::Test {
 protected:
  Renderer renderer_{kW, kH};
};

TEST_F(RendererTest, EmptySceneIsBackgroundEverywhere) {
  const Image img = renderer_.render(empty_scene(), front_camera());
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  const Colour bg = renderer_.options().background;
  for (int y = 0; y < kH; y += 7) {
    for (int x = 0; x < kW; x += 7) expect_colour(img.at(x, y), bg, 1, "background");
  }
}

TEST_F(RendererTest, SphereAppearsWhereItsCentreProjectsWithItsShadedColour) {
  Scene s = empty_scene();
  RenderBody sphere;
  sphere.kind = BodyKind::kSphere;
  sphere.radius_m = 0.2;
  sphere.colour = {0.2f, 0.4f, 0.8f};
  sphere.X_WB.translation() = Eigen::Vector3d(0.3, 0.0, 0.1);
  s.bodies.push_back(sphere);
  // Look straight at the sphere so its centre pixel sees the normal facing the camera.
  const Camera cam = Camera::look_at({0.3, -2.0, 0.1}, {0.3, 0.0, 0.1}, {0, 0, 1}, 40.0);
  const Image img = renderer_.render(s, cam);
  expect_colour(pixel_at(img, cam, {0.3, 0.0, 0.1}), facing(sphere.colour), 3, "sphere centre");
  // Apparent radius: tan(asin(0.2 / 2)) * focal length (60 px / tan 20 deg) = 16.6 px.
  const Colour bg = renderer_.options().background;
  expect_colour(img.at(80 + 19, 60), bg, 1, "right of the silhouette");
  expect_colour(img.at(80, 60 - 19), bg, 1, "above the silhouette");
  EXPECT_NE(img.at(80 + 14, 60).b, byte(bg.b));  // just inside: still sphere
  // Lit from the upper left: the upper-left limb is brighter than the lower-right one.
  const Rgb8 upper_left = img.at(80 - 9, 60 - 9);
  const Rgb8 lower_right = img.at(80 + 9, 60 + 9);
  EXPECT_GT(upper_left.b, lower_right.b + 40);
}

TEST_F(RendererTest, EveryBodyKindIsDrawnInItsColour) {
  auto tet = std::make_shared<RenderMesh>();
  // A square in the x-z plane facing -y (towards the camera) made of two triangles.
  tet->vertices_B = {{-0.2, 0, -0.2}, {0.2, 0, -0.2}, {0.2, 0, 0.2}, {-0.2, 0, 0.2}};
  tet->triangles = {{0, 1, 2}, {0, 2, 3}};
  const Colour colour{0.75f, 0.35f, 0.2f};
  for (const BodyKind kind : {BodyKind::kSphere, BodyKind::kCylinder, BodyKind::kCapsule,
                              BodyKind::kBox, BodyKind::kPlane, BodyKind::kMesh}) {
    Scene s = empty_scene();
    RenderBody b;
    b.kind = kind;
    b.radius_m = 0.15;
    b.length_m = 0.3;
    b.half_extents_m = {0.2, 0.1, 0.15};
    b.plane_half_size_m = 0.2;
    b.mesh = tet;
    b.colour = colour;
    if (kind == BodyKind::kPlane) {
      // z_B -> -y_W: the plane's front face looks at the camera.
      b.X_WB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    }
    s.bodies.push_back(b);
    const Image img = renderer_.render(s, front_camera());
    expect_colour(img.at(kW / 2, kH / 2), facing(colour), 3,
                  "body kind " + std::to_string(static_cast<int>(kind)));
    expect_colour(img.at(5, 5), renderer_.options().background, 1, "corner");
  }
}

TEST_F(RendererTest, CableNodesLandOnTubePixelsColouredByTheirField) {
  Scene s = empty_scene();
  RenderCable cable;
  cable.radius_m = 0.03;
  for (int i = 0; i <= 40; ++i) {
    cable.centreline_W.emplace_back(-0.5 + 0.025 * i, 0.0, -0.1);
    cable.tangents_W.emplace_back(1.0, 0.0, 0.0);
    cable.field.push_back(static_cast<double>(i));
  }
  s.cables.push_back(cable);
  s.overlay.field_min = 0.0;
  s.overlay.field_max = 40.0;
  const Camera cam = front_camera();
  const Image img = renderer_.render(s, cam);
  for (const int i : {4, 20, 36}) {
    const ColourRange want = facing(field_colour(i, 0.0, 40.0));
    // Perspective tilts the visible normal off the axis a little: a few levels of slack.
    expect_colour(pixel_at(img, cam, cable.centreline_W[static_cast<std::size_t>(i)]), want, 6,
                  "cable node " + std::to_string(i));
  }
  // Off the tube (2.5 radii above the centreline) is background.
  expect_colour(pixel_at(img, cam, {0.0, 0.0, -0.1 + 0.075}), renderer_.options().background, 1,
                "above the tube");
}

TEST_F(RendererTest, ContactsClampsAndFramesAreVisible) {
  Scene s = empty_scene();
  s.contacts.push_back({{0.3, 0.0, 0.2}, 5.0, 0.05});
  s.clamps.push_back({{-0.3, 0.0, 0.2}, {1.0, 0.0, 0.0}, 0.05});
  s.frames.push_back({Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -0.3)), 0.3});
  const Camera cam = front_camera();
  const Image img = renderer_.render(s, cam);
  // The marker sits off the optical axis on a coarse unit sphere: a looser tolerance.
  expect_colour(pixel_at(img, cam, {0.3, 0.0, 0.2}), facing(renderer_.options().contact_colour), 12,
                "contact marker");
  const Rgb8 clamp = pixel_at(img, cam, {-0.3, 0.0, 0.2});
  EXPECT_LT(clamp.r, 110);
  EXPECT_LT(std::abs(clamp.r - clamp.b), 40);
  const Rgb8 x_axis = pixel_at(img, cam, {0.2, 0.0, -0.3});
  EXPECT_GT(x_axis.r, x_axis.g + 80);
  const Rgb8 z_axis = pixel_at(img, cam, {0.0, 0.0, -0.1});
  EXPECT_GT(z_axis.b, z_axis.r + 80);
}

Scene busy_scene() {
  Scene s;
  s.ground.half_size_m = 1.0;
  s.ground.height_m = -0.4;
  for (int k = 0; k < 3; ++k) {
    RenderBody b;
    b.kind = BodyKind::kCapsule;
    b.radius_m = 0.06;
    b.length_m = 0.3;
    b.X_WB = Eigen::AngleAxisd(0.4 * k, Eigen::Vector3d::UnitY());
    b.X_WB.translation() = Eigen::Vector3d(-0.4 + 0.4 * k, 0.2, 0.0);
    s.bodies.push_back(b);
  }
  RenderCable cable;
  for (int i = 0; i <= 100; ++i) {
    const double u = i / 100.0;
    cable.centreline_W.emplace_back(-0.6 + 1.2 * u, -0.1, 0.2 - 0.5 * u * (1 - u));
    cable.field.push_back(u * u);
  }
  s.cables.push_back(cable);
  s.contacts.push_back({{0.0, -0.1, 0.075}, 3.0, 0.02});
  s.overlay.lines = {"job: busy", "step 3", "t = 0.300 s"};
  s.overlay.colour_bar_label = "strain [-]";
  return s;
}

TEST_F(RendererTest, TwoRendersGiveIdenticalPngBytes) {
  const Scene s = busy_scene();
  const Camera cam = Camera::fit({-0.7, -0.3, -0.4}, {0.7, 0.4, 0.4}, View::kIso, 4.0 / 3.0);
  const std::vector<std::uint8_t> first = encode_png(renderer_.render(s, cam));
  const std::vector<std::uint8_t> second = encode_png(renderer_.render(s, cam));
  Renderer other(kW, kH);
  const std::vector<std::uint8_t> third = encode_png(other.render(s, cam));
  EXPECT_EQ(first, second);
  EXPECT_EQ(first, third);
  Scene moved = s;
  moved.contacts[0].p_W.x() += 0.05;
  EXPECT_NE(first, encode_png(renderer_.render(moved, cam)));
}

TEST_F(RendererTest, OverlayChangesOnlyTheOverlayRegion) {
  Scene plain = busy_scene();
  plain.overlay.lines.clear();
  plain.overlay.show_colour_bar = false;
  Scene annotated = busy_scene();
  const Camera cam = Camera::fit({-0.7, -0.3, -0.4}, {0.7, 0.4, 0.4}, View::kFront, 4.0 / 3.0);
  Renderer big(480, 360);
  const Image a = big.render(plain, cam);
  const Image b = big.render(annotated, cam);
  // The overlay layout depends only on frame size and text, so a scratch frame yields the rects.
  std::vector<std::uint8_t> scratch(480 * 360 * 4, 255);
  const std::vector<PixelRect> rects =
      TextOverlay().draw({scratch.data(), 480, 360, 480 * 4}, annotated.overlay);
  int changed = 0;
  for (int y = 0; y < 360; ++y) {
    for (int x = 0; x < 480; ++x) {
      const Rgb8 p = a.at(x, y);
      const Rgb8 q = b.at(x, y);
      if (p.r == q.r && p.g == q.g && p.b == q.b) continue;
      ++changed;
      const bool inside = std::any_of(rects.begin(), rects.end(),
                                      [&](const PixelRect& r) { return r.contains(x, y); });
      ASSERT_TRUE(inside) << "(" << x << ", " << y << ")";
    }
  }
  EXPECT_GT(changed, 2000);
}

TEST(RendererOptions, SupersamplingSmoothsEdgesButKeepsColours) {
  Scene s = empty_scene();
  RenderBody sphere;
  sphere.radius_m = 0.3;
  sphere.colour = {0.1f, 0.1f, 0.1f};
  s.bodies.push_back(sphere);
  RenderOptions aliased;
  aliased.supersample = 1;
  const Image hard = Renderer(kW, kH, aliased).render(s, front_camera());
  const Image soft = Renderer(kW, kH).render(s, front_camera());
  expect_colour(soft.at(80, 60), facing(sphere.colour), 3, "soft centre");
  expect_colour(hard.at(80, 60), facing(sphere.colour), 3, "hard centre");
  // Along the row through the centre, only antialiasing produces in-between grey levels at the
  // silhouette (background ~240, sphere < 100).
  auto blended = [](const Image& img) {
    int n = 0;
    for (int y = 20; y < 100; ++y) {
      for (int x = 0; x < kW; ++x) {
        if (img.at(x, y).g > 120 && img.at(x, y).g < 220) ++n;
      }
    }
    return n;
  };
  EXPECT_GT(blended(soft), 2 * blended(hard) + 20);
}

TEST(RendererOptions, RejectsBadSizes) {
  EXPECT_THROW(Renderer(0, 10), std::invalid_argument);
  RenderOptions o;
  o.supersample = 0;
  EXPECT_THROW(Renderer(10, 10, o), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim::render
