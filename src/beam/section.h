// Cross-section of a cable: the elastic constants the beam element needs, in SI units.
#pragma once

namespace wiresim {

// Invariants: youngs_modulus_Pa, area_m2, second_moment_m4, outer_radius_m > 0.
// The section is isotropic (quasi-circular): one bending stiffness for both bending axes.
struct Section {
  double youngs_modulus_Pa = 0.0;
  double area_m2 = 0.0;
  double second_moment_m4 = 0.0;
  // Distance from the centreline to the outermost fibre: the contact radius and the lever arm of
  // the bending stress. For a circle of radius R it is R; for a square of side b it is b/2.
  double outer_radius_m = 0.0;

  [[nodiscard]] double axial_stiffness_N() const { return youngs_modulus_Pa * area_m2; }
  [[nodiscard]] double bending_stiffness_Nm2() const { return youngs_modulus_Pa * second_moment_m4; }

  // A solid circular section: A = pi R^2, I = pi R^4 / 4.
  static Section circular(double youngs_modulus_Pa, double radius_m);
  // A solid square section of side b (the thesis benchmarks B1, B2): A = b^2, I = b^4 / 12.
  static Section square(double youngs_modulus_Pa, double side_m);
  // A section given by its stiffnesses directly (bundled dress packs: EA and EI are measured, E is
  // not meaningful). E is set to 1 Pa so that EA = area and EI = second moment.
  static Section from_stiffness(double axial_stiffness_N, double bending_stiffness_Nm2,
                                double outer_radius_m);
};

}  // namespace wiresim
