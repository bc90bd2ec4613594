// Factorisation and solution of symmetric band systems.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/band_matrix.h"

namespace wiresim {

// Solves A x = b for a symmetric band matrix A in O(n kd^2).
//
// First choice: band LDL^T without pivoting, which keeps the band and counts negative pivots,
// i.e. (Sylvester) the number of negative eigenvalues: zero at a stable equilibrium. When a pivot
// is too small for LDL^T to be trusted (an indefinite tangent far from equilibrium), it falls
// back to LAPACK's band LU with partial pivoting (dgbtrf), which costs about 3x more and gives no
// inertia. All work arrays are sized at construction: factorize() and solve() never allocate.
class BandSolver {
 public:
  BandSolver() = default;
  BandSolver(int size, int half_bandwidth);

  // Factorises A; returns false when A is numerically singular.
  bool factorize(const SymmetricBandMatrix& matrix);
  // Overwrites rhs with A^-1 rhs; requires a successful factorize().
  void solve(Eigen::VectorXd& rhs) const;

  // Number of negative eigenvalues of the last factorised matrix, or -1 when the LU fallback was
  // used (inertia unknown).
  [[nodiscard]] int negative_eigenvalues() const { return used_lu_ ? -1 : negative_pivots_; }
  [[nodiscard]] bool used_lu_fallback() const { return used_lu_; }

 private:
  bool factorize_ldlt(const SymmetricBandMatrix& matrix);
  bool factorize_lu(const SymmetricBandMatrix& matrix);

  int n_ = 0;
  int kd_ = 0;
  std::vector<double> ldlt_;  // L (unit lower, below diagonal) and D (diagonal), band layout
  std::vector<double> lu_;    // LAPACK general band layout, leading dimension 3 kd + 1
  std::vector<int> pivots_;
  int negative_pivots_ = 0;
  bool used_lu_ = false;
};

}  // namespace wiresim
