#include "verify/b1.h"

#include <gtest/gtest.h>

#include "verify/verify_case.h"

namespace wiresim {
namespace {

// Every reported row meets its bound (about twice the C h^4 observed) and the order for
// L/R = 10 between 2 and 16 elements is at least 3.8 (issue #2).
TEST(B1, ErrorBoundsAndOrder) {
  const CaseResult result = verify_b1();
  ASSERT_EQ(result.json["rows"].size(), 28u);
  for (const auto& row : result.json["rows"]) {
    EXPECT_TRUE(row["converged"].get<bool>());
    EXPECT_LE(row["l2_error"].get<double>(), row["bound"].get<double>())
        << "L/R " << row["slenderness"] << " elements " << row["elements"];
  }
  EXPECT_GE(result.json["order_slenderness_10"].get<double>(), 3.8);
  EXPECT_TRUE(result.passed);
}

// The thesis element locks: for L/R = 10000 with 2 elements it is far worse than the default.
TEST(B1, ThesisElementShowsMembraneLocking) {
  const B1Row row = run_b1(10000, 2);
  EXPECT_GT(row.l2_error_standard_strain, 100.0 * row.l2_error);
  const B1Row fine = run_b1(10000, 64);
  EXPECT_LT(fine.l2_error_standard_strain, 2e-9);  // at 64 elements all L/R agree (thesis Fig. 4.4)
}

}  // namespace
}  // namespace wiresim
