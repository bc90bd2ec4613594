#include <gtest/gtest.h>

#include "verify/b2.h"

namespace wiresim {
namespace {

// Tip within 1e-4 L of the elastica for P L^2 / EI = 1, 2, 5, 10 with 16 elements (issue #2).
TEST(Cantilever, TipMatchesTheElastica) {
  for (double load : {1.0, 2.0, 5.0, 10.0}) {
    const CantileverRow row = run_cantilever(load, 16);
    ASSERT_TRUE(row.converged);
    EXPECT_LT((row.tip_m - row.reference_tip_m).norm(), 1e-4) << "load " << load;
    EXPECT_LT(row.reference_refinement_change_m, 1e-9);
  }
}

}  // namespace
}  // namespace wiresim
