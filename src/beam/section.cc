#include "beam/section.h"

#include <numbers>
#include <stdexcept>

namespace wiresim {
namespace {

void require_positive(double value, const char* what) {
  if (!(value > 0.0)) {
    throw std::invalid_argument(std::string("section: ") + what + " must be positive");
  }
}

}  // namespace

Section Section::circular(double youngs_modulus_Pa, double radius_m) {
  require_positive(youngs_modulus_Pa, "Young's modulus");
  require_positive(radius_m, "radius");
  const Section solid = from_stiffness(1.0, 1.0, radius_m);
  return {youngs_modulus_Pa * solid.area_m2, youngs_modulus_Pa * solid.second_moment_m4,
          solid.area_m2, solid.second_moment_m4, radius_m};
}

Section Section::square(double youngs_modulus_Pa, double side_m) {
  require_positive(youngs_modulus_Pa, "Young's modulus");
  require_positive(side_m, "side");
  const double b2 = side_m * side_m;
  return {youngs_modulus_Pa * b2, youngs_modulus_Pa * b2 * b2 / 12.0, b2, b2 * b2 / 12.0,
          side_m / 2.0};
}

Section Section::from_stiffness(double axial_stiffness_N, double bending_stiffness_Nm2,
                                double outer_radius_m) {
  require_positive(axial_stiffness_N, "axial stiffness EA");
  require_positive(bending_stiffness_Nm2, "bending stiffness EI");
  require_positive(outer_radius_m, "outer radius");
  const double r2 = outer_radius_m * outer_radius_m;
  return {axial_stiffness_N, bending_stiffness_Nm2, std::numbers::pi * r2,
          std::numbers::pi * r2 * r2 / 4.0, outer_radius_m};
}

}  // namespace wiresim
