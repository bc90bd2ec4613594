// Symmetric band matrix: the global tangent of a cable.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace wiresim {

// Stores the lower band of a symmetric n x n matrix with half-bandwidth kd: A(i, j) for
// 0 <= i - j <= kd. A cable's tangent has kd = kHalfBandwidth of beam/dof_layout.h whatever its
// length. Storage is sized once; nothing here allocates after construction.
class SymmetricBandMatrix {
 public:
  SymmetricBandMatrix() = default;
  SymmetricBandMatrix(int size, int half_bandwidth);

  [[nodiscard]] int size() const { return n_; }
  [[nodiscard]] int half_bandwidth() const { return kd_; }

  void set_zero();
  // A(i, j) for |i - j| <= kd (either triangle).
  [[nodiscard]] double operator()(int i, int j) const;
  // Adds a dense symmetric block whose first row/column is DOF `first`; requires block size
  // <= kd + 1. Only the lower triangle of the block is read.
  template <typename Derived>
  void add_block(int first, const Eigen::MatrixBase<Derived>& block) {
    const int m = static_cast<int>(block.rows());
    for (int j = 0; j < m; ++j) {
      for (int i = j; i < m; ++i) lower(first + i, first + j) += block(i, j);
    }
  }
  void add(int i, int j, double value) { lower(i, j) += value; }  // requires i >= j
  void set(int i, int j, double value) { lower(i, j) = value; }   // requires 0 <= i - j <= kd
  // Replaces row and column i by the identity's (a prescribed DOF).
  void set_identity_row(int i);
  // y = A x.
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;

  // Raw lower-band storage: column j holds A(j..j+kd, j) at [j * (kd + 1) + (i - j)].
  [[nodiscard]] const std::vector<double>& data() const { return band_; }

 private:
  double& lower(int i, int j) { return band_[static_cast<size_t>(j) * (kd_ + 1) + (i - j)]; }
  [[nodiscard]] double lower(int i, int j) const {
    return band_[static_cast<size_t>(j) * (kd_ + 1) + (i - j)];
  }

  int n_ = 0;
  int kd_ = 0;
  std::vector<double> band_;
};

}  // namespace wiresim
