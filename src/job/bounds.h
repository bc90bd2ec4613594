// The physical bounds every number of a job file is checked against (docs/job-format.md,
// "Bounds"). They are far wider than practice (a 10 km robot cell, a 1 µm cable) and exist so
// that nothing a file says can overflow, underflow or go subnormal in what is computed from it:
// EA = E π r², EI = E π r⁴ / 4, unit conversions, normalised directions, step sizes, the step
// plan. Values far from practice but inside these bounds get a warning (job/plausibility.h).
#pragma once

#include <numbers>
#include <string>

namespace wiresim::job_detail {

// One kind of value: its unit as the file writes it, the conversion to SI and the bounds in SI.
struct Quantity {
  std::string unit;          // for messages: "mm", "deg", "s", "Pa"; empty for a plain ratio
  double si_per_unit = 1.0;  // value in SI = value as written * si_per_unit
  double max_si = 0.0;       // |value| <= max_si
  double min_si = 0.0;       // a non-zero |value| >= min_si; 0: any normal double
};

namespace bounds {

inline constexpr double kMaxCoordinate_m = 1.0e4;  // positions, DH lengths, arc lengths: 10 km
inline constexpr double kMinSize_m = 1.0e-6;       // radii, lengths, half extents, spans: 1 µm
inline constexpr double kMaxAngle_rad = 2000.0 * std::numbers::pi;  // 1000 turns
inline constexpr double kMinAngleIncrement_rad = 1.0e-6;
inline constexpr double kMaxSpeed_per_s = 1.0e6;  // joint speed limits, rad/s or m/s
inline constexpr double kMaxTime_s = 1.0e6;       // waypoint and path times: 11.6 days
inline constexpr double kMinTimeStep_s = 1.0e-6;  // between waypoints, path keys, steps
inline constexpr double kMaxDirectionComponent = 1.0e6;
inline constexpr int kMaxJoints = 64;

inline const Quantity kTime{"s", 1.0, kMaxTime_s, 0.0};
inline const Quantity kTimeStep{"s", 1.0, kMaxTime_s, kMinTimeStep_s};
inline const Quantity kYoungsModulus{"Pa", 1.0, 1.0e13, 1.0};
inline const Quantity kAxialStiffness{"N", 1.0, 1.0e16, 1.0e-9};
inline const Quantity kBendingStiffness{"N m^2", 1.0, 1.0e16, 1.0e-18};
// GJ and G: the bounds of EI and E, for the same reasons (GJ enters the same stiffness matrix).
inline const Quantity kTorsionalStiffness{"N m^2", 1.0, 1.0e16, 1.0e-18};
inline const Quantity kShearModulus{"Pa", 1.0, 1.0e13, 1.0};
inline const Quantity kWeightPerLength{"N/m", 1.0, 1.0e6, 0.0};
inline constexpr double kStandardGravity = 9.81;  // m/s^2, for mass_per_length
inline const Quantity kMassPerLength{"kg/m", kStandardGravity, 1.0e6, 0.0};  // bound on the weight
inline const Quantity kPenalty{"N/m^2", 1.0, 1.0e15, 1.0e-3};
inline const Quantity kLineLoad{"N/m", 1.0, 1.0e6, 0.0};
inline const Quantity kForce{"N", 1.0, 1.0e9, 0.0};
inline const Quantity kSpringRate{"N/m", 1.0, 1.0e9, 0.0};
// Point moments: a 10^9 N force on a 1 m lever.
inline const Quantity kMoment{"N m", 1.0, 1.0e9, 0.0};
inline const Quantity kStress{"Pa", 1.0, 1.0e15, 0.0};
inline const Quantity kStrain{"", 1.0, 10.0, 0.0};
inline const Quantity kLineForce{"N/m", 1.0, 1.0e12, 0.0};
inline const Quantity kClampForce{"N", 1.0, 1.0e12, 0.0};
inline const Quantity kTorque{"N m", 1.0, 1.0e12, 0.0};
// |d(twist)/ds| limits, rad/m: 1000 turns over a micrometre is 6e9 rad/m.
inline constexpr double kMaxTwistRate_radpm = 1.0e10;
inline const Quantity kTautness{"", 1.0, 1.0, 0.0};
inline const Quantity kDiameters{"d", 1.0, 1.0e6, 0.0};
inline const Quantity kTolerance{"", 1.0, 1.0, 1.0e-16};
inline const Quantity kMeshScale{"", 1.0, 1.0e9, 1.0e-9};
inline const Quantity kDirectionComponent{"", 1.0, kMaxDirectionComponent, 0.0};

}  // namespace bounds
}  // namespace wiresim::job_detail
