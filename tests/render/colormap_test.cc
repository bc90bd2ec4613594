#include "render/colormap.h"

#include <cmath>

#include <gtest/gtest.h>

namespace wiresim::render {
namespace {

int byte(float c) {
  return static_cast<int>(std::lround(c * 255.0f));
}

// Endpoints and midpoint are matplotlib's published viridis hex codes #440154, #21918c, #fde725.
TEST(Viridis, MatchesPublishedEndpointsAndMidpoint) {
  const Colour lo = viridis(0.0);
  EXPECT_EQ(byte(lo.r), 0x44);
  EXPECT_EQ(byte(lo.g), 0x01);
  EXPECT_EQ(byte(lo.b), 0x54);
  const Colour mid = viridis(0.5);
  EXPECT_NEAR(byte(mid.r), 0x21, 1);
  EXPECT_NEAR(byte(mid.g), 0x91, 1);
  EXPECT_NEAR(byte(mid.b), 0x8c, 1);
  const Colour hi = viridis(1.0);
  EXPECT_EQ(byte(hi.r), 0xfd);
  EXPECT_EQ(byte(hi.g), 0xe7);
  EXPECT_EQ(byte(hi.b), 0x25);
}

// Perceptual maps are monotone in lightness; Rec. 709 luma is a close enough proxy to catch a
// scrambled table.
TEST(Viridis, LumaIncreasesMonotonically) {
  double previous = -1.0;
  for (int k = 0; k <= 50; ++k) {
    const Colour c = viridis(k / 50.0);
    const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    EXPECT_GT(luma, previous) << "at t = " << k / 50.0;
    previous = luma;
  }
}

TEST(Viridis, ClampsOutOfRangeAndNan) {
  EXPECT_EQ(byte(viridis(-3.0).r), 0x44);
  EXPECT_EQ(byte(viridis(7.0).g), 0xe7);
  EXPECT_EQ(byte(viridis(std::nan("")).b), 0x54);
}

TEST(FieldColour, MapsRangeAndHandlesDegenerateRange) {
  EXPECT_EQ(byte(field_colour(10.0, 10.0, 20.0).r), 0x44);
  EXPECT_EQ(byte(field_colour(20.0, 10.0, 20.0).r), 0xfd);
  EXPECT_EQ(byte(field_colour(5.0, 3.0, 3.0).g), byte(viridis(0.5).g));
}

TEST(NiceTicks, PicksRoundSteps) {
  const std::vector<double> unit = nice_ticks(0.0, 1.0, 6);
  ASSERT_EQ(unit.size(), 6u);
  for (std::size_t k = 0; k < unit.size(); ++k) {
    EXPECT_NEAR(unit[k], 0.2 * static_cast<double>(k), 1e-12);
  }
  const std::vector<double> mixed = nice_ticks(-3.0, 7.0, 6);
  EXPECT_EQ(mixed, (std::vector<double>{-2.0, 0.0, 2.0, 4.0, 6.0}));
  const std::vector<double> big = nice_ticks(0.0, 235e6, 6);
  EXPECT_EQ(big.front(), 0.0);
  EXPECT_NEAR(big[1], 50e6, 1e-3);
  EXPECT_EQ(nice_ticks(2.0, 2.0, 6), (std::vector<double>{2.0, 2.0}));
}

}  // namespace
}  // namespace wiresim::render
