// Value, gradient and Hessian of a small scalar function by Eigen's forward-mode AutoDiff with
// fixed-size derivative vectors (nested once for second derivatives), so no evaluation touches the
// heap. For the kinematic kernels of the torsion element, whose closed-form Hessians would be long
// and error-prone while they have at most a handful of inputs.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace wiresim {

template <int N>
using FirstOrder = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
template <int N>
using SecondOrder = Eigen::AutoDiffScalar<Eigen::Matrix<FirstOrder<N>, N, 1>>;

// f(x), with df/dx into gradient and d2f/dx2 (symmetrised) into *hessian when it is not null. f is
// a generic callable taking a fixed-size Eigen vector of N scalars (double, FirstOrder<N> or
// SecondOrder<N>) and returning that scalar; it must be smooth at x.
template <int N, class F>
double value_gradient_hessian(const F& f, const Eigen::Matrix<double, N, 1>& x,
                              Eigen::Matrix<double, N, 1>& gradient,
                              Eigen::Matrix<double, N, N>* hessian) {
  if (hessian == nullptr) {
    Eigen::Matrix<FirstOrder<N>, N, 1> active;
    for (int i = 0; i < N; ++i) active[i] = FirstOrder<N>(x[i], N, i);
    const FirstOrder<N> result = f(active);
    gradient = result.derivatives();
    return result.value();
  }
  Eigen::Matrix<SecondOrder<N>, N, 1> active;
  for (int i = 0; i < N; ++i) {
    active[i].value() = FirstOrder<N>(x[i], N, i);
    for (int j = 0; j < N; ++j) active[i].derivatives()[j] = FirstOrder<N>(i == j ? 1.0 : 0.0);
  }
  const SecondOrder<N> result = f(active);
  for (int i = 0; i < N; ++i) {
    gradient[i] = result.value().derivatives()[i];
    for (int j = 0; j < N; ++j) (*hessian)(i, j) = result.derivatives()[i].derivatives()[j];
  }
  // Both orders of differentiation agree up to round-off; the mean is exactly symmetric.
  *hessian = 0.5 * (*hessian + hessian->transpose()).eval();
  return result.value().value();
}

}  // namespace wiresim
