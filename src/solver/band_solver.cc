#include "solver/band_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

extern "C" {
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab,
             int* ipiv, int* info);
void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs,
             const double* ab, const int* ldab, const int* ipiv, double* b, const int* ldb,
             int* info, std::size_t trans_len);
}

namespace wiresim {
namespace {

// A pivot that lost all but this fraction of its own diagonal entry to cancellation makes LDL^T
// without pivoting unreliable (an indefinite matrix, element growth); then the pivoting LU takes
// over. Measured against the pivot's own diagonal, not the largest one, because a cable's
// diagonal legitimately spans many decades (EA/h against EI/h^3).
constexpr double kRelativePivotFloor = 1e-13;

}  // namespace

BandSolver::BandSolver(int size, int half_bandwidth)
    : n_(size),
      kd_(half_bandwidth),
      ldlt_(static_cast<size_t>(size) * (half_bandwidth + 1)),
      lu_(static_cast<size_t>(size) * (3 * half_bandwidth + 1)),
      pivots_(static_cast<size_t>(size)) {
  if (size < 1 || half_bandwidth < 0) throw std::invalid_argument("band solver: bad dimensions");
}

bool BandSolver::factorize(const SymmetricBandMatrix& matrix) {
  if (matrix.size() != n_ || matrix.half_bandwidth() != kd_) {
    throw std::invalid_argument("band solver: matrix dimensions differ from the solver's");
  }
  used_lu_ = false;
  if (factorize_ldlt(matrix)) return true;
  used_lu_ = true;
  return factorize_lu(matrix);
}

bool BandSolver::factorize_ldlt(const SymmetricBandMatrix& matrix) {
  const int w = kd_ + 1;
  std::copy(matrix.data().begin(), matrix.data().end(), ldlt_.begin());
  negative_pivots_ = 0;
  // Column j holds L(j+1..j+kd, j) below D(j). Right-looking update of the trailing band.
  for (int j = 0; j < n_; ++j) {
    double* col = &ldlt_[static_cast<size_t>(j) * w];
    const double d = col[0];
    const double original = matrix(j, j);
    if (!(std::abs(d) > kRelativePivotFloor * std::abs(original)) || !std::isfinite(d))
      return false;
    if (d < 0.0) ++negative_pivots_;
    const int last = std::min(kd_, n_ - 1 - j);
    for (int i = 1; i <= last; ++i) {
      const double a_ij = col[i];
      if (a_ij == 0.0) continue;
      // Update column j + i with the outer product of column j: A(j+k, j+i) -= a_kj a_ij / d.
      double* target = &ldlt_[static_cast<size_t>(j + i) * w];
      const double f = a_ij / d;
      for (int k = i; k <= last; ++k) target[k - i] -= col[k] * f;
    }
    for (int i = 1; i <= last; ++i) col[i] /= d;
  }
  return true;
}

bool BandSolver::factorize_lu(const SymmetricBandMatrix& matrix) {
  // General band layout (LAPACK): AB(kl + ku + i - j, j) = A(i, j), leading dimension
  // 2 kl + ku + 1, with kl = ku = kd.
  const int ld = 3 * kd_ + 1;
  std::fill(lu_.begin(), lu_.end(), 0.0);
  for (int j = 0; j < n_; ++j) {
    for (int i = std::max(0, j - kd_); i <= std::min(n_ - 1, j + kd_); ++i) {
      lu_[static_cast<size_t>(j) * ld + (2 * kd_ + i - j)] = matrix(i, j);
    }
  }
  int info = 0;
  dgbtrf_(&n_, &n_, &kd_, &kd_, lu_.data(), &ld, pivots_.data(), &info);
  return info == 0;
}

void BandSolver::solve(Eigen::VectorXd& rhs) const {
  if (used_lu_) {
    const int ld = 3 * kd_ + 1;
    const int one = 1;
    int info = 0;
    dgbtrs_("N", &n_, &kd_, &kd_, &one, lu_.data(), &ld, pivots_.data(), rhs.data(), &n_, &info, 1);
    return;
  }
  const int w = kd_ + 1;
  // L y = b
  for (int j = 0; j < n_; ++j) {
    const double* col = &ldlt_[static_cast<size_t>(j) * w];
    const double yj = rhs[j];
    const int last = std::min(kd_, n_ - 1 - j);
    for (int i = 1; i <= last; ++i) rhs[j + i] -= col[i] * yj;
  }
  // D z = y
  for (int j = 0; j < n_; ++j) rhs[j] /= ldlt_[static_cast<size_t>(j) * w];
  // L^T x = z
  for (int j = n_ - 1; j >= 0; --j) {
    const double* col = &ldlt_[static_cast<size_t>(j) * w];
    const int last = std::min(kd_, n_ - 1 - j);
    double sum = rhs[j];
    for (int i = 1; i <= last; ++i) sum -= col[i] * rhs[j + i];
    rhs[j] = sum;
  }
}

}  // namespace wiresim
