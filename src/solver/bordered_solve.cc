#include "solver/bordered_solve.h"

#include <stdexcept>

namespace wiresim {

void BorderedSolver::resize(int n, int m) {
  if (m < 0 || m > kMaxBorder) {
    throw std::invalid_argument(
        "bordered solve: at most 48 border unknowns (8 sliding attachments)");
  }
  m_ = m;
  border_.setZero(n, m);
  solved_.setZero(n, m);
  column_.setZero(n);
  corner_.setZero(m, m);
  schur_.setZero(m, m);
  solution_.setZero(m);
  floor_.setZero(m);
}

bool BorderedSolver::solve(const BandSolver& a, Eigen::VectorXd& x, BorderVector& y) {
  for (int j = 0; j < m_; ++j) {
    column_ = border_.col(j);
    a.solve(column_);
    solved_.col(j) = column_;
  }
  schur_.noalias() = corner_ - border_.transpose() * solved_;
  for (int j = 0; j < m_; ++j) {
    if (floor_[j] > 0.0 && !(schur_(j, j) >= floor_[j])) schur_(j, j) = floor_[j];
  }
  lu_.compute(schur_);
  if (!lu_.isInvertible()) return false;
  solution_ = lu_.solve(y);
  y = solution_;
  x.noalias() -= solved_ * y;
  return true;
}

int BorderedSolver::schur_negative_eigenvalues() const {
  eigen_.compute(schur_, Eigen::EigenvaluesOnly);
  int negative = 0;
  for (int i = 0; i < m_; ++i) negative += eigen_.eigenvalues()[i] < 0.0 ? 1 : 0;
  return negative;
}

}  // namespace wiresim
