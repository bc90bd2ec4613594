// Linear systems whose matrix is a band block bordered by a few dense rows and columns:
//   [ A    B ] [x]   [f]
//   [ B^T  C ] [y] = [h],
// A symmetric band (factorised by BandSolver), B n x m with m small, C m x m. Sliding
// attachments (solver/sliding.h) give such a border: their arc lengths and multipliers.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "solver/band_solver.h"

namespace wiresim {

inline constexpr int kMaxBorder = 48;  // 8 sliding attachments of 6 unknowns each
using BorderMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBorder, kMaxBorder>;
using BorderVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBorder, 1>;

// Block elimination through the Schur complement S = C - B^T A^-1 B (m band solves and one dense
// m x m LU with full pivoting: C may be indefinite, a saddle point's zero block). A alone must be
// regular; S may be indefinite. Work arrays are sized by resize(): solve() never allocates.
class BorderedSolver {
 public:
  // n rows of A, m border columns (m <= kMaxBorder; throws std::invalid_argument otherwise).
  void resize(int n, int m);
  [[nodiscard]] int border_size() const { return m_; }

  // B (n x m) and C (m x m, symmetric), filled by the caller before solve().
  Eigen::MatrixXd& border() { return border_; }
  BorderMatrix& corner() { return corner_; }
  // Floors of S's diagonal (0: none): an unknown whose S(j, j) comes out below floor(j) gets
  // floor(j) instead. For an unknown that may have no stiffness at all (an arc length a cable
  // slides along freely), so that its update is a long step downhill rather than one whose sign
  // round-off decides.
  BorderVector& floor() { return floor_; }

  // On entry x = A^-1 f from a solve with `a` and y = h - B^T A^-1 f; on exit the solution
  // (x, y). False when S is singular.
  bool solve(const BandSolver& a, Eigen::VectorXd& x, BorderVector& y);
  // Negative eigenvalues of S of the last solve() (with A's, by Haynsworth, the bordered
  // matrix's).
  [[nodiscard]] int schur_negative_eigenvalues() const;

 private:
  int m_ = 0;
  Eigen::MatrixXd border_;
  Eigen::MatrixXd solved_;  // A^-1 B
  Eigen::VectorXd column_;
  BorderMatrix corner_;
  BorderMatrix schur_;
  BorderVector solution_;
  BorderVector floor_;
  Eigen::FullPivLU<BorderMatrix> lu_;
  mutable Eigen::SelfAdjointEigenSolver<BorderMatrix> eigen_;
};

}  // namespace wiresim
