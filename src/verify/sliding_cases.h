// The sliding-attachment cases s2 and s3 of `wiresim verify` (docs/verification.md), exposed for
// the tests.
#pragma once

namespace wiresim {

// s2, a cable through a ring: weightless, EA = 1e4, EI = 0.05, L = 1.2, clamped along e1 at the
// origin and at (1, 0, 0) (the far clamp comes in from (L, 0, 0)), a ring at s = 0.6 pulled from
// (0.6, 0, 0) to (0.35, 0, -0.32) in 10 steps: the cable slides through it towards the short leg.
struct RingRow {
  int elements = 0;
  int newton_iterations = 0;
  bool converged = false;
  double s_m = 0.0;           // arc length at the ring
  double ring_force_N = 0.0;  // |support force|
  double normal_error = 0.0;  // |F . t_hat| / |F|: the force is normal to the cable
  double tension_left = 0.0;  // the first integral H at the middle of each leg, N
  double tension_right = 0.0;
  double tension_jump = 0.0;    // |H_left - H_right| / H_left: no friction at the ring
  double tension_spread = 0.0;  // largest relative change of H along either leg
};
RingRow run_s2(int elements);
inline constexpr double kS2NormalTolerance = 1e-8;
// The jump of H across the ring converges with the mesh, not monotonically (it depends on where
// in its element the ring sits); bound for >= 48 elements, about twice the largest seen.
inline constexpr double kS2JumpTolerance = 3e-3;
inline constexpr double kS2SpreadTolerance = 1e-4;

// s3, a guide stop: a cable (L = 1, weight w = 2 N/m, EI = 0.2, EA = 1e5, tip load P = 0.5 N
// down) hangs through a guide at the origin with its axis down; mounted at s = 0.2 with travel
// [-0.1, 0.1]. Nothing holds it but the guide, so it slides down until the travel is used up;
// there the stop holds it and takes the whole load w L + P along the cable.
struct StopRow {
  int elements = 0;
  int newton_iterations = 0;
  bool converged = false;
  int stop = 0;         // -1 at the travel's minimum
  double slip_m = 0.0;  // s - 0.2
  double stop_force_N = 0.0;
  double load_N = 0.0;          // w L + P
  double force_error = 0.0;     // |stop force - load| / load
  double normal_force_N = 0.0;  // the guide's normal force (0: the cable hangs along its axis)
};
StopRow run_s3(int elements);
inline constexpr double kS3Tolerance = 1e-8;

}  // namespace wiresim
