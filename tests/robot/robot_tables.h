// Built-in robots for the tests only (production robots live in YAML configs). Tables from
// docs/robots.md, converted once here: mm -> m, deg -> rad.
#pragma once

#include <numbers>
#include <vector>

#include "robot/dh_chain.h"

namespace wiresim::test {

constexpr double deg(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}
constexpr double mm(double millimetres) {
  return millimetres * 1e-3;
}

inline DhJoint revolute(const char* name, double a_prev_mm, double alpha_prev_deg, double d_mm,
                        double sign, double offset_deg, double lower_deg, double upper_deg,
                        double speed_deg_s) {
  DhJoint j;
  j.name = name;
  j.type = JointType::kRevolute;
  j.a_prev = mm(a_prev_mm);
  j.alpha_prev = deg(alpha_prev_deg);
  j.d = mm(d_mm);
  j.sign = sign;
  j.offset = deg(offset_deg);
  j.lower = deg(lower_deg);
  j.upper = deg(upper_deg);
  j.max_speed = deg(speed_deg_s);
  return j;
}

// KUKA KR 120 R2700: docs/robots.md 1.3 (table) and 1.2 (KR 210 R2700 extra limits).
inline DhChain kr120_r2700() {
  return DhChain({
      revolute("A1", 0, 0, 675, -1, 0, -185, 185, 123),
      revolute("A2", 350, 90, 0, -1, 0, -140, -5, 115),
      revolute("A3", 1150, 0, 0, -1, 90, -120, 155, 112),
      revolute("A4", -41, 90, 1200, -1, 0, -350, 350, 179),
      revolute("A5", 0, -90, 0, -1, 0, -125, 125, 172),
      revolute("A6", 0, -90, -215, +1, 0, -350, 350, 219),
  });
}

// Universal Robots UR10e: docs/robots.md 3.1, modified-DH table, UR data-sheet limits.
inline DhChain ur10e() {
  return DhChain({
      revolute("base", 0, 0, 180.7, 1, 0, -360, 360, 120),
      revolute("shoulder", 0, 90, 0, 1, 0, -360, 360, 120),
      revolute("elbow", -612.7, 0, 0, 1, 0, -360, 360, 180),
      revolute("wrist1", -571.55, 0, 174.15, 1, 0, -360, 360, 180),
      revolute("wrist2", 0, 90, 119.85, 1, 0, -360, 360, 180),
      revolute("wrist3", 0, -90, 116.55, 1, 0, -360, 360, 180),
  });
}

}  // namespace wiresim::test
