#include "solver/triad_moment.h"

#include <cmath>
#include <numbers>

#include "beam/autodiff_hessian.h"

namespace wiresim {

TriadMomentAngle triad_moment_angle(const Eigen::Vector3d& tangent_W, double twist_rad,
                                    const ReferenceTriad& reference, const Eigen::Matrix3d& triad_0,
                                    const Eigen::Vector3d& axis_unit, bool with_hessian) {
  const auto psi = [&](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    const Eigen::Matrix<S, 3, 3> triad =
        nodal_triad_of<S>(Vector3T<S>(x.template head<3>()), x[3], reference);
    const Eigen::Matrix<S, 3, 3> rotation = triad * triad_0.transpose().cast<S>();
    return twist_angle_about<S>(rotation, axis_unit);
  };
  Eigen::Vector4d x;
  x << tangent_W, twist_rad;
  TriadMomentAngle a;
  a.psi = value_gradient_hessian<4>(psi, x, a.gradient, with_hessian ? &a.hessian : nullptr);
  return a;
}

Eigen::Vector3d triad_moment_direction(const Eigen::Matrix3d& triad, const Eigen::Matrix3d& triad_0,
                                       const Eigen::Vector3d& axis_unit) {
  const Eigen::Matrix3d rotation = triad * triad_0.transpose();
  // psi(Rot(phi) R) to first order in phi: Rot(phi) = I + [phi]x + O(phi^2).
  const auto psi = [&](const auto& phi) {
    using S = typename std::decay_t<decltype(phi)>::Scalar;
    Eigen::Matrix<S, 3, 3> spin;
    spin << S(0.0), -phi[2], phi[1], phi[2], S(0.0), -phi[0], -phi[1], phi[0], S(0.0);
    const Eigen::Matrix<S, 3, 3> turned = rotation.cast<S>() + spin * rotation.cast<S>();
    return twist_angle_about<S>(turned, axis_unit);
  };
  Eigen::Vector3d gradient;
  value_gradient_hessian<3>(psi, Eigen::Vector3d::Zero().eval(), gradient, nullptr);
  return gradient;
}

double unwrapped_near(double psi, double previous) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  return psi + kTurn * std::round((previous - psi) / kTurn);
}

}  // namespace wiresim
