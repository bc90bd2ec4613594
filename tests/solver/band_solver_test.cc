#include "solver/band_solver.h"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace wiresim {
namespace {

// A random symmetric band matrix; `shift` moves its spectrum (large: positive definite).
SymmetricBandMatrix random_band(int n, int kd, double shift, std::mt19937& rng,
                                Eigen::MatrixXd& dense) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SymmetricBandMatrix band(n, kd);
  dense = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = j; i <= std::min(n - 1, j + kd); ++i) {
      const double v = (i == j) ? shift + u(rng) : u(rng);
      band.add(i, j, v);
      dense(i, j) = dense(j, i) = v;
    }
  }
  return band;
}

TEST(BandSolver, MatchesDenseSolveAndCountsNegativeEigenvalues) {
  std::mt19937 rng(3);
  for (double shift : {30.0, 0.5, -30.0}) {
    Eigen::MatrixXd dense;
    const SymmetricBandMatrix band = random_band(60, 11, shift, rng, dense);
    Eigen::VectorXd b = Eigen::VectorXd::Random(60);
    const Eigen::VectorXd expected = dense.fullPivLu().solve(b);
    BandSolver solver(60, 11);
    ASSERT_TRUE(solver.factorize(band));
    solver.solve(b);
    EXPECT_LT((b - expected).norm() / expected.norm(), 1e-10) << "shift " << shift;
    if (solver.negative_eigenvalues() >= 0) {
      const Eigen::VectorXd eig =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense).eigenvalues();
      EXPECT_EQ(solver.negative_eigenvalues(), (eig.array() < 0.0).count()) << "shift " << shift;
    }
  }
}

TEST(BandSolver, FallsBackToPivotingLuOnAZeroPivot) {
  // [[0, 1], [1, 0]] has no LDL^T without pivoting; LU with row exchanges solves it.
  SymmetricBandMatrix band(2, 1);
  band.add(1, 0, 1.0);
  BandSolver solver(2, 1);
  ASSERT_TRUE(solver.factorize(band));
  EXPECT_TRUE(solver.used_lu_fallback());
  EXPECT_EQ(solver.negative_eigenvalues(), -1);
  Eigen::VectorXd b(2);
  b << 3.0, 5.0;
  solver.solve(b);
  EXPECT_NEAR(b[0], 5.0, 1e-15);
  EXPECT_NEAR(b[1], 3.0, 1e-15);
}

TEST(BandSolver, ReportsSingularMatrix) {
  SymmetricBandMatrix band(3, 1);  // all zero
  BandSolver solver(3, 1);
  EXPECT_FALSE(solver.factorize(band));
}

TEST(BandMatrix, MultiplyAndIdentityRow) {
  std::mt19937 rng(5);
  Eigen::MatrixXd dense;
  SymmetricBandMatrix band = random_band(20, 4, 2.0, rng, dense);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(20);
  Eigen::VectorXd y(20);
  band.multiply(x, y);
  EXPECT_LT((y - dense * x).norm(), 1e-13);
  band.set_identity_row(7);
  dense.row(7).setZero();
  dense.col(7).setZero();
  dense(7, 7) = 1.0;
  band.multiply(x, y);
  EXPECT_LT((y - dense * x).norm(), 1e-13);
}

}  // namespace
}  // namespace wiresim
