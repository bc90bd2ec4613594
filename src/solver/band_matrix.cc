#include "solver/band_matrix.h"

#include <algorithm>
#include <stdexcept>

namespace wiresim {

SymmetricBandMatrix::SymmetricBandMatrix(int size, int half_bandwidth)
    : n_(size), kd_(half_bandwidth), band_(static_cast<size_t>(size) * (half_bandwidth + 1), 0.0) {
  if (size < 1 || half_bandwidth < 0) throw std::invalid_argument("band matrix: bad dimensions");
}

void SymmetricBandMatrix::set_zero() {
  std::fill(band_.begin(), band_.end(), 0.0);
}

double SymmetricBandMatrix::operator()(int i, int j) const {
  if (i < j) std::swap(i, j);
  return (i - j > kd_) ? 0.0 : lower(i, j);
}

void SymmetricBandMatrix::set_identity_row(int i) {
  for (int j = std::max(0, i - kd_); j < i; ++j) lower(i, j) = 0.0;
  for (int k = i + 1; k <= std::min(n_ - 1, i + kd_); ++k) lower(k, i) = 0.0;
  lower(i, i) = 1.0;
}

void SymmetricBandMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  y.setZero();
  for (int j = 0; j < n_; ++j) {
    y[j] += lower(j, j) * x[j];
    const int last = std::min(n_ - 1, j + kd_);
    for (int i = j + 1; i <= last; ++i) {
      const double a = lower(i, j);
      y[i] += a * x[j];
      y[j] += a * x[i];
    }
  }
}

}  // namespace wiresim
