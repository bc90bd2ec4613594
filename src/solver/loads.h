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

// All loads of a cable at load factor 1; the solver scales them by the step's load factor.
struct Loads {
  std::vector<LineLoad> line_loads;
  std::vector<PointForce> point_forces;
  std::vector<PointMoment> point_moments;
};

}  // namespace wiresim
