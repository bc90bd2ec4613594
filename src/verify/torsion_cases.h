// The torsion cases t1, t2, t3, t4 of `wiresim verify` (docs/verification.md), exposed for the
// tests.
#pragma once

#include <array>

namespace wiresim {

// t1, pure torsion: L = 1.3, EI = 1.5, GJ = 0.9, EA = 1e4, 8 elements, both ends clamped with the
// roll held, the far clamp turned about the axis by phi in steps of at most pi/4.
struct PureTorsionRow {
  double phi = 0.0;  // rad
  int steps = 0;
  int newton_iterations = 0;
  bool converged = false;
  double torque_far_Nm = 0.0;    // reaction torque at the turned clamp
  double torque_near_Nm = 0.0;   // at the fixed one
  double torque_exact_Nm = 0.0;  // GJ phi / L
  double torque_error = 0.0;     // max of both clamps' |T -/+ GJ phi / L| / (GJ phi / L)
  double twist = 0.0;            // twist_along, rad
  double twist_error = 0.0;      // |twist - phi| / phi
};
PureTorsionRow run_t1(double phi);
inline constexpr double kT1Tolerance = 1e-10;

// t2, roll-up with torsion: cantilever L = 1, EI = 1, GJ = 0.8, EA = 1e6, clamped at node 0 with
// the roll held, end moment 2 pi EI / L about e3 in 16 load steps: a full circle.
struct RollUpRow {
  int elements = 0;
  int steps = 0;
  int newton_iterations = 0;
  int cutbacks = 0;
  bool converged = false;
  double tip_error = 0.0;         // |tip - clamp| / L
  double max_twist = 0.0;         // max over the nodes of |twist accumulated from node 0|, rad
  double max_out_of_plane = 0.0;  // max |z| / L
  // |tip - tip of the torsion-free rod (same mesh and steps)| / L: torsion changes nothing here.
  double difference_torsion_free = 0.0;
};
RollUpRow run_t2(int elements);
inline constexpr double kT2MinimumOrder = 3.5;  // between 4 and 32 elements
// Bound on |tip - clamp| / L of n elements: kT2ErrorConstant / n^4, twice the C of C / n^4 seen
// (4.7 ... 6.5 for 4 ... 32 elements).
inline constexpr double kT2ErrorConstant = 13.0;
// rad, and times L: the rod stays planar, untwisted, and as the torsion-free rod.
inline constexpr double kT2TwistTolerance = 1e-9;

// t3, end moment with torsion: cantilever L = 1, EI = 1, GJ = 0.8, EA = 1e6, clamped at node 0
// along e1 with the roll held, end moment |M| L / EI = 1.5 at 40 degrees to the cable in 8 load
// steps (triad law), vs the closed-form helix for the moment the law applies at the exact tip.
struct EndMomentRow {
  int elements = 0;
  int steps = 0;
  int newton_iterations = 0;
  int cutbacks = 0;
  bool converged = false;
  std::array<double, 3> tip{};            // FE tip position, m
  std::array<double, 3> reference_tip{};  // closed form
  std::array<double, 3> moment{};         // the spatial moment of the reference, N m
  double tip_error = 0.0;                 // |tip - reference| / L
  double frame_error = 0.0;               // rotation angle from the reference tip triad, rad
  double moment_error = 0.0;              // |law moment at the FE tip - reference moment| / |M|
  double fixed_point_residual = 0.0;      // of the reference's three equations, / |M|
  double along_cable = 0.0;               // m . t_hat_tip / |m|: the twisting part
};
EndMomentRow run_t3(int elements);
inline constexpr double kT3Tolerance = 1e-6;  // tip error / L and frame error, rad, at 32 elements
inline constexpr double kT3FixedPointTolerance = 1e-12;
inline constexpr double kT3MinimumOrder = 3.5;  // between 8 and 32 elements

// t4, Greenhill: L = 1, EI = 1, GJ = 0.7, EA = 1e4, both ends clamped with the roll held, the far
// end turned by phi. Critical twist phi_cr = mu EI / GJ, tan(mu/2) = mu/2.
double greenhill_mu();  // 8.98681892...
struct TwistBucklingRow {
  int elements = 0;
  double phi_critical = 0.0;   // measured: first phi with a negative pivot, bisected
  double phi_reference = 0.0;  // mu EI / GJ
  double relative_error = 0.0;
  double bracket_relative = 0.0;      // final bracket width / phi_critical
  int probes = 0;                     // solved twist states
  int negative_eigenvalues_past = 0;  // at the unstable end of the bracket: 2, a double mode
  bool converged = false;
};
TwistBucklingRow run_t4_critical(int elements);
inline constexpr double kT4Tolerance = 1e-3;
// Bisected well below the 1e-5 asked for, so the 32-element error is not the bracket's.
inline constexpr double kT4Bracket = 1e-7;

// Past the critical twist: turned to factor * phi_cr with NewtonSettings::stabilise and a small
// lateral imperfection force at midspan, which is then removed.
struct BuckledRow {
  int elements = 0;
  double factor = 0.0;  // phi / phi_cr
  bool converged = false;
  int negative_eigenvalues = -1;           // of the final state, without the imperfection
  int negative_eigenvalues_straight = -1;  // the straight state at the same twist
  double max_deflection = 0.0;             // max distance of a node from the axis, / L
  double torque_Nm = 0.0;                  // reaction torque at the turned clamp
  double torque_straight_Nm = 0.0;         // GJ phi / L
  double end_force_N = 0.0;                // axial reaction force: the buckled rod is stretched
  int newton_iterations = 0;
  int cutbacks = 0;
};
BuckledRow run_t4_buckled(int elements, double factor);
inline constexpr double kT4MinimumDeflection = 0.005;  // times L; measured 0.0158

}  // namespace wiresim
