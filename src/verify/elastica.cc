#include "verify/elastica.h"

#include <cmath>
#include <stdexcept>

namespace wiresim {
namespace {

struct State {
  double x, y, theta, kappa;
};

struct Parameters {
  double ei, ea, p;
};

State derivative(const State& s, const Parameters& m) {
  const double stretch = 1.0 - m.p * std::sin(s.theta) / m.ea;
  return {stretch * std::cos(s.theta), stretch * std::sin(s.theta), s.kappa,
          stretch * m.p * std::cos(s.theta) / m.ei};
}

State axpy(const State& s, double h, const State& d) {
  return {s.x + h * d.x, s.y + h * d.y, s.theta + h * d.theta, s.kappa + h * d.kappa};
}

State integrate(double root_curvature, double length, const Parameters& m, int steps) {
  State s{0.0, 0.0, 0.0, root_curvature};
  const double h = length / steps;
  for (int i = 0; i < steps; ++i) {
    const State k1 = derivative(s, m);
    const State k2 = derivative(axpy(s, 0.5 * h, k1), m);
    const State k3 = derivative(axpy(s, 0.5 * h, k2), m);
    const State k4 = derivative(axpy(s, h, k3), m);
    s = {s.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
         s.y + h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
         s.theta + h / 6 * (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta),
         s.kappa + h / 6 * (k1.kappa + 2 * k2.kappa + 2 * k3.kappa + k4.kappa)};
  }
  return s;
}

}  // namespace

ElasticaSolution solve_cantilever_elastica(double length_m, double bending_stiffness_Nm2,
                                           double axial_stiffness_N, double tip_force_N,
                                           int steps) {
  if (!(length_m > 0) || !(bending_stiffness_Nm2 > 0) || !(axial_stiffness_N > 0) || steps < 10) {
    throw std::invalid_argument("elastica: lengths, stiffnesses and step count must be positive");
  }
  const Parameters m{bending_stiffness_Nm2, axial_stiffness_N, tip_force_N};
  // The free-end curvature is increasing in the root curvature; the root curvature lies in
  // [-P L lambda_max / EI, 0] because |theta'(0)| = P x_tip / EI.
  auto end_curvature = [&](double k0) { return integrate(k0, length_m, m, steps).kappa; };
  double lo =
      -tip_force_N * length_m * (1.0 + tip_force_N / axial_stiffness_N) / bending_stiffness_Nm2;
  double hi = 0.0;
  double f_lo = end_curvature(lo);
  double f_hi = end_curvature(hi);
  if (f_lo > 0.0 || f_hi < 0.0) throw std::runtime_error("elastica: root curvature not bracketed");
  for (int i = 0; i < 200 && hi - lo > 1e-15 * (1.0 + std::abs(lo)); ++i) {
    // Regula falsi with bisection safeguard (Illinois would be faster; this is a reference).
    double mid = 0.5 * (lo + hi);
    if (i % 2 == 1 && f_hi != f_lo) {
      const double secant = hi - f_hi * (hi - lo) / (f_hi - f_lo);
      if (secant > lo && secant < hi) mid = secant;
    }
    const double f_mid = end_curvature(mid);
    if (f_mid == 0.0) {
      lo = hi = mid;
      break;
    }
    if (f_mid < 0.0) {
      lo = mid;
      f_lo = f_mid;
    } else {
      hi = mid;
      f_hi = f_mid;
    }
  }
  const double root = 0.5 * (lo + hi);
  const State end = integrate(root, length_m, m, steps);
  ElasticaSolution solution;
  solution.tip_m = {end.x, end.y};
  solution.root_curvature_1_m = root;
  solution.tip_angle_rad = end.theta;
  solution.integration_steps = steps;
  return solution;
}

}  // namespace wiresim
