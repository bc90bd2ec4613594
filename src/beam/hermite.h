// C1 cubic Hermite interpolation of a beam element's centreline.
#pragma once

#include <array>

namespace wiresim {

// Element nodal vector q = [x1, t1, x2, t2] (each in R^3): node positions x and nodal tangents
// t = dr/ds. The centreline is r(xi) = sum_k shape[k] * q_k over the four 3-vectors q_k, with
//   N1 = (2+xi)(1-xi)^2/4, N2 = (2-xi)(1+xi)^2/4, M1 = (1+xi)(1-xi)^2/4, M2 = -(1-xi)(1+xi)^2/4,
//   shape = [N1, (l/2) M1, N2, (l/2) M2],
// xi in [-1, 1], l the reference element length, s = l (1 + xi) / 2 along the element.
// d_ds and d2_ds2 are derivatives with respect to the reference arc length s.
inline constexpr int kHermiteShapes = 4;  // x1, t1, x2, t2

struct HermiteBasis {
  std::array<double, kHermiteShapes> value{};
  std::array<double, kHermiteShapes> d_ds{};
  std::array<double, kHermiteShapes> d2_ds2{};
};

// The basis at xi for an element of reference length length_m > 0.
inline HermiteBasis hermite_basis(double xi, double length_m) {
  const double half = 0.5 * length_m;
  const double ds = 1.0 / half;  // dxi/ds
  HermiteBasis b;
  b.value = {
      0.25 * (2.0 - 3.0 * xi + xi * xi * xi), half * 0.25 * (1.0 - xi - xi * xi + xi * xi * xi),
      0.25 * (2.0 + 3.0 * xi - xi * xi * xi), half * -0.25 * (1.0 + xi - xi * xi - xi * xi * xi)};
  b.d_ds = {ds * 0.25 * (-3.0 + 3.0 * xi * xi), 0.25 * (-1.0 - 2.0 * xi + 3.0 * xi * xi),
            ds * 0.25 * (3.0 - 3.0 * xi * xi), -0.25 * (1.0 - 2.0 * xi - 3.0 * xi * xi)};
  b.d2_ds2 = {ds * ds * 1.5 * xi, ds * 0.25 * (-2.0 + 6.0 * xi), ds * ds * -1.5 * xi,
              ds * 0.25 * (2.0 + 6.0 * xi)};
  return b;
}

}  // namespace wiresim
