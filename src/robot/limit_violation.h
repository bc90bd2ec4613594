// A joint leaving its allowed range or exceeding its speed limit. Checks report these instead of
// throwing because the thesis workflow only warns: the cable simulation still runs.
#pragma once

#include <limits>
#include <string>

namespace wiresim {

struct LimitViolation {
  enum class Kind { kBelowLower, kAboveUpper, kSpeed };

  Kind kind = Kind::kAboveUpper;
  int joint = 0;  // 0-based joint index.
  // The offending joint value (rad or m) or, for kSpeed, the peak |qdot| (rad/s or m/s).
  double value = 0.0;
  double limit = 0.0;  // The bound it violates, same units as value.
  // When it happens, s; NaN for a check of a single joint vector with no time attached.
  double time = std::numeric_limits<double>::quiet_NaN();
};

// One line for logs and reports, e.g. "joint 2: speed 2.1 above limit 1.9 at t = 0.75 s".
// Values are printed in SI units as stored.
[[nodiscard]] std::string describe(const LimitViolation& violation);

}  // namespace wiresim
