#include "verify/verify_case.h"

namespace wiresim {

const std::vector<VerifyCase>& verify_cases() {
  static const std::vector<VerifyCase> cases = {
      {"b1", "pure bending to a quarter circle, L2 error vs mesh and slenderness", &verify_b1},
      {"b2", "3D line load, Newton iterations and mesh convergence", &verify_b2},
      {"cantilever", "large-deflection cantilever under a tip force vs the elastica", &verify_cantilever},
  };
  return cases;
}

}  // namespace wiresim
