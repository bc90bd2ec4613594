#include "beam/section.h"

#include <numbers>

#include <gtest/gtest.h>

namespace wiresim {
namespace {

TEST(Section, CircularMatchesThesisCable) {
  // Thesis cable (docs/robots.md 1.7): r = 20 mm, E = 1e7 Pa -> EI = 1.2566 N m^2, EA = 1.2566e4 N.
  const Section s = Section::circular(1e7, 0.02);
  EXPECT_NEAR(s.area_m2, std::numbers::pi * 4e-4, 1e-15);
  EXPECT_NEAR(s.bending_stiffness_Nm2, 1e7 * std::numbers::pi * 1.6e-7 / 4.0, 1e-12);
  EXPECT_NEAR(s.axial_stiffness_N, 1e7 * std::numbers::pi * 4e-4, 1e-9);
  EXPECT_DOUBLE_EQ(s.outer_radius_m, 0.02);
}

TEST(Section, SquareAndStiffness) {
  const Section sq = Section::square(1.0, 10.0);
  EXPECT_DOUBLE_EQ(sq.area_m2, 100.0);
  EXPECT_DOUBLE_EQ(sq.second_moment_m4, 10000.0 / 12.0);
  EXPECT_DOUBLE_EQ(sq.outer_radius_m, 5.0);
  const Section st = Section::from_stiffness(2e4, 1.5, 0.03);
  EXPECT_DOUBLE_EQ(st.axial_stiffness_N, 2e4);
  EXPECT_DOUBLE_EQ(st.bending_stiffness_Nm2, 1.5);
  // Its stresses are those of the solid circle: a measured EA, EI imply no area.
  EXPECT_DOUBLE_EQ(st.area_m2, std::numbers::pi * 9e-4);
  EXPECT_DOUBLE_EQ(st.second_moment_m4, std::numbers::pi * 8.1e-7 / 4.0);
}

TEST(Section, RejectsNonPositive) {
  EXPECT_THROW(Section::circular(1e7, -0.01), std::invalid_argument);
  EXPECT_THROW(Section::circular(0.0, 0.01), std::invalid_argument);
  EXPECT_THROW(Section::square(1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim
