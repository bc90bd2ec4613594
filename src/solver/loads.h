// External loads on a cable: dead line loads, point forces, point moments.
#pragma once

#include <functional>
#include <vector>

#include "beam/beam_element.h"

namespace wiresim {

// A distributed dead load, N per metre of reference length, as a function of the reference arc
// length s (m). Weight is the constant function (0, 0, -w).
struct LineLoad {
  std::function<Vec3(double s_m)> force_per_length_N_m;
};

struct PointForce {
  int node = 0;
  Vec3 force_N = Vec3::Zero();
};

// A conservative moment of fixed axis at a node. Its potential is -|M| phi, phi the angle of the
// nodal tangent projected on the plane normal to the axis, so its tangent stiffness is symmetric;
// for a tangent in that plane it is the usual end moment M x t / |t|^2.
struct PointMoment {
  int node = 0;
  Vec3 moment_Nm = Vec3::Zero();
};

// The pull of a retraction device on the cable end it holds on its rail (sim/cable_run.h): the
// force F(x) = pull_N + rate_N_m (x_mid_m - x) along axis_W (unit, into the device), x =
// (r - origin_W) . axis_W the node's depth along the rail, m. F grows as cable is paid out (x
// falls), as a spring's does. Conservative: V(x) = -pull_N x + rate_N_m (x_mid_m - x)^2 / 2.
struct RetractionPull {
  int node = 0;
  Vec3 origin_W = Vec3::Zero();
  Vec3 axis_W = Vec3::UnitX();
  double pull_N = 0.0;
  double rate_N_m = 0.0;
  double x_mid_m = 0.0;

  [[nodiscard]] double depth(const Vec3& p_W) const { return (p_W - origin_W).dot(axis_W); }
  [[nodiscard]] double force(double x_m) const { return pull_N + rate_N_m * (x_mid_m - x_m); }
  [[nodiscard]] double potential(double x_m) const {
    return -pull_N * x_m + 0.5 * rate_N_m * (x_mid_m - x_m) * (x_mid_m - x_m);
  }
};

// All loads of a cable at load factor 1; the solver scales them by the step's load factor.
struct Loads {
  std::vector<LineLoad> line_loads;
  std::vector<PointForce> point_forces;
  std::vector<PointMoment> point_moments;
  std::vector<RetractionPull> pulls;  // pull_N and rate_N_m scale with the load factor
};

}  // namespace wiresim
