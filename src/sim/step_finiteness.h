// Every number a converged step leaves behind must be finite before it is kept: results.json
// has no NaN or infinity (one documented exception), and the renderer and the reports would
// compute garbage from them. A non-finite value after a converged Newton solve comes from the
// post-processing or the motion (a step time that overflowed, a pose at an infinite time), not
// from the solver's own check of its iterates.
#pragma once

#include <optional>
#include <string>

#include "sim/step_result.h"

namespace wiresim {

struct NonFiniteValue {
  int cable = -1;        // index into StepResult::cables; -1: a quantity of the step itself
  std::string location;  // its key path in a results.json step, e.g. "sections[12].stress_max"
                         // (within the cable when cable >= 0), "time", "joints[2]"
  double value = 0.0;    // NaN, +inf or -inf
};

// The first number of `step` (in results.json order) that is not finite, or nullopt when all
// are. A bend radius of +infinity is finite enough: it is the documented value of a straight
// section (written as null). Integers cannot be non-finite and are not looked at.
[[nodiscard]] std::optional<NonFiniteValue> first_non_finite(const StepResult& step);

}  // namespace wiresim
