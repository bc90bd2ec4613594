#include "verify/b1.h"

namespace wiresim {

// Fourth-order convergence, C h^4 with C = 0.02 (about twice the constant observed for every
// slenderness: the minimally constrained strains remove membrane locking, so one bound serves all).
double b1_error_bound(int, int elements) {
  const double n = elements;
  return 0.02 / (n * n * n * n);
}

}  // namespace wiresim
