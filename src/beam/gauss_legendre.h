// Gauss-Legendre quadrature on [-1, 1].
#pragma once

#include <array>

namespace wiresim {

// n points integrate polynomials of degree 2n-1 exactly. Fixed capacity so element loops
// never allocate.
struct GaussRule {
  static constexpr int kMaxPoints = 12;
  int count = 0;
  std::array<double, kMaxPoints> points{};
  std::array<double, kMaxPoints> weights{};
};

// The n-point rule, 1 <= n <= GaussRule::kMaxPoints; points in increasing order. Computed by
// Newton iteration on the Legendre polynomial, accurate to round-off. Throws
// std::invalid_argument outside that range.
GaussRule gauss_legendre(int n);

}  // namespace wiresim
