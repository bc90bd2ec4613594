#include "verify/column_elastica.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wiresim {
namespace {

struct State {
  double x, y, theta, kappa;
};

struct Parameters {
  double ei, ea, p, h;
};

State derivative(const State& s, const Parameters& m) {
  const double stretch = 1.0 + (m.h * std::sin(s.theta) - m.p * std::cos(s.theta)) / m.ea;
  return {stretch * std::cos(s.theta), stretch * std::sin(s.theta), s.kappa,
          -stretch * (m.p * std::sin(s.theta) + m.h * std::cos(s.theta)) / m.ei};
}

State axpy(const State& s, double h, const State& d) {
  return {s.x + h * d.x, s.y + h * d.y, s.theta + h * d.theta, s.kappa + h * d.kappa};
}

// From the tip (theta = alpha, theta' = 0, position 0) back over the length: the end state's x, y
// are then r(0) - r(L), so the tip relative to the clamp is their negative.
State integrate_from_tip(double tip_angle, double length, const Parameters& m, int steps) {
  State s{0.0, 0.0, tip_angle, 0.0};
  const double h = -length / steps;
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

ColumnElastica solve_column_elastica(double length_m, double bending_stiffness_Nm2,
                                     double axial_stiffness_N, double compression_N,
                                     double lateral_force_N, int steps) {
  const double euler_N =
      std::numbers::pi * std::numbers::pi * bending_stiffness_Nm2 / (4.0 * length_m * length_m);
  if (!(length_m > 0) || !(bending_stiffness_Nm2 > 0) || !(axial_stiffness_N > 0) || steps < 10 ||
      !(compression_N > euler_N) || !(compression_N < 9.0 * euler_N)) {
    throw std::invalid_argument(
        "column elastica: positive sizes, and a load between 1 and 9 Euler loads");
  }
  const Parameters m{bending_stiffness_Nm2, axial_stiffness_N, compression_N, lateral_force_N};
  // theta(0) as a function of the tip angle: negative for a small one (the linear solution
  // alpha cos(L sqrt(P/EI)) with L sqrt(P/EI) in (pi/2, 3 pi/2)), positive near pi (the length
  // from alpha down to 0 grows without bound).
  const auto root_angle = [&](double alpha) {
    return integrate_from_tip(alpha, length_m, m, steps).theta;
  };
  double lo = 1e-9;
  double hi = std::numbers::pi - 1e-9;
  if (!(root_angle(lo) < 0.0) || !(root_angle(hi) > 0.0)) {
    throw std::runtime_error("column elastica: tip angle not bracketed");
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (root_angle(mid) < 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const double alpha = 0.5 * (lo + hi);
  const State clamp = integrate_from_tip(alpha, length_m, m, steps);
  ColumnElastica solution;
  solution.tip_m = {-clamp.x, -clamp.y};
  solution.tip_angle_rad = alpha;
  solution.root_curvature_1_m = clamp.kappa;
  return solution;
}

ColumnElastica column_elastica_closed_form(double length_m, double bending_stiffness_Nm2,
                                           double compression_N) {
  const double wave = length_m * std::sqrt(compression_N / bending_stiffness_Nm2);  // = K(k)
  if (!(wave > 0.5 * std::numbers::pi)) {
    throw std::invalid_argument("column elastica: the load is below the Euler load");
  }
  // K(k) grows from pi/2 at k = 0 without bound as k -> 1.
  double lo = 0.0;
  double hi = 1.0 - 1e-16;
  for (int i = 0; i < 200 && hi - lo > 1e-17; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (std::comp_ellint_1(mid) < wave) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const double k = 0.5 * (lo + hi);
  const double first = std::comp_ellint_1(k);
  ColumnElastica solution;
  solution.tip_m = {(2.0 * std::comp_ellint_2(k) / first - 1.0) * length_m,
                    2.0 * k * length_m / first};
  solution.tip_angle_rad = 2.0 * std::asin(k);
  solution.root_curvature_1_m = 2.0 * k * wave / length_m;
  return solution;
}

}  // namespace wiresim
