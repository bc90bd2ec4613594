#include "verify/elastica.h"

#include <gtest/gtest.h>

namespace wiresim {
namespace {

// Small loads: linear beam theory, tip deflection P L^3 / (3 EI).
TEST(Elastica, SmallLoadMatchesLinearTheory) {
  const ElasticaSolution s = solve_cantilever_elastica(2.0, 3.0, 1e9, 1e-4);
  EXPECT_NEAR(s.tip_m.y() / (-1e-4 * 8.0 / 9.0), 1.0, 1e-6);
}

// Published inextensible elastica (Bisshopp & Drucker 1945, Quart. Appl. Math. 3): vertical tip
// deflection / L = 0.30172 at P L^2/EI = 1, 0.49346 at 2, 0.71379 at 5, 0.81061 at 10. A very
// large EA makes the reference inextensible.
TEST(Elastica, MatchesBisshoppDrucker) {
  const double loads[] = {1.0, 2.0, 5.0, 10.0};
  const double deflections[] = {0.30172, 0.49346, 0.71379, 0.81061};
  for (int i = 0; i < 4; ++i) {
    const ElasticaSolution s = solve_cantilever_elastica(1.0, 1.0, 1e12, loads[i]);
    EXPECT_NEAR(-s.tip_m.y(), deflections[i], 1e-5) << "load " << loads[i];
  }
}

// The reference is converged in its own discretisation.
TEST(Elastica, ConvergedUnderRefinement) {
  const ElasticaSolution coarse = solve_cantilever_elastica(1.0, 1.0, 1e6, 10.0, 4000);
  const ElasticaSolution fine = solve_cantilever_elastica(1.0, 1.0, 1e6, 10.0, 8000);
  EXPECT_LT((coarse.tip_m - fine.tip_m).norm(), 1e-12);
}

}  // namespace
}  // namespace wiresim
