#include "robot/limit_violation.h"

#include <cmath>
#include <sstream>

namespace wiresim {

std::string describe(const LimitViolation& violation) {
  std::ostringstream out;
  out << "joint " << violation.joint << ": ";
  switch (violation.kind) {
    case LimitViolation::Kind::kBelowLower:
      out << "value " << violation.value << " below lower limit " << violation.limit;
      break;
    case LimitViolation::Kind::kAboveUpper:
      out << "value " << violation.value << " above upper limit " << violation.limit;
      break;
    case LimitViolation::Kind::kSpeed:
      out << "speed " << violation.value << " above limit " << violation.limit;
      break;
  }
  if (!std::isnan(violation.time)) out << " at t = " << violation.time << " s";
  return out.str();
}

}  // namespace wiresim
