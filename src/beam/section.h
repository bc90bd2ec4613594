// Cross-section of a cable: the elastic constants the beam element needs, in SI units.
#pragma once

namespace wiresim {

// Invariants: every member > 0. The section is isotropic (quasi-circular): one bending stiffness
// for both bending axes.
//
// The stiffnesses and the stress geometry are kept apart because a cable is a composite: its EA
// and EI are measured on the whole bundle and no single Young's modulus gives both. Stresses are
// those of the equivalent homogeneous section (area_m2, second_moment_m4): sigma = N / A and
// M * R / I, which is what a cable maker's fatigue data refer to.
struct Section {
  double axial_stiffness_N = 0.0;      // EA
  double bending_stiffness_Nm2 = 0.0;  // EI
  double area_m2 = 0.0;
  double second_moment_m4 = 0.0;
  // Distance from the centreline to the outermost fibre: the contact radius and the lever arm of
  // the bending stress. For a circle of radius R it is R; for a square of side b it is b/2.
  double outer_radius_m = 0.0;

  // A solid circular section: A = pi R^2, I = pi R^4 / 4, EA = E A, EI = E I.
  static Section circular(double youngs_modulus_Pa, double radius_m);
  // A solid square section of side b (the thesis benchmarks B1, B2): A = b^2, I = b^4 / 12.
  static Section square(double youngs_modulus_Pa, double side_m);
  // A cable given by its measured stiffnesses (bundles, dress packs), with the stresses of the
  // solid circle of radius R.
  static Section from_stiffness(double axial_stiffness_N, double bending_stiffness_Nm2,
                                double outer_radius_m);
};

}  // namespace wiresim
