// Reference solution of the large-deflection cantilever: the extensible elastica.
#pragma once

#include <Eigen/Core>

namespace wiresim {

struct ElasticaSolution {
  Eigen::Vector2d tip_m = Eigen::Vector2d::Zero();  // (x, y) of the loaded end
  double root_curvature_1_m = 0.0;                  // theta'(0)
  double tip_angle_rad = 0.0;
  int integration_steps = 0;
};

// Planar cantilever of reference length L clamped at the origin along +x, with a dead tip force
// (0, -P). The model is the continuum of wiresim's beam: energy EA/2 (lambda - 1)^2 + EI/2 theta'^2
// per reference length, stretch lambda = |r'|, tangent angle theta. Its equilibrium equations are
//   x' = lambda cos(theta), y' = lambda sin(theta), EI theta'' = lambda P cos(theta),
//   lambda = 1 - P sin(theta) / EA,  theta(0) = 0, theta'(L) = 0,
// solved by shooting on theta'(0) (bisection, then secant) with classical Runge-Kutta on
// `steps` equal intervals. Independent of the finite element code: it shares no source with it.
ElasticaSolution solve_cantilever_elastica(double length_m, double bending_stiffness_Nm2,
                                           double axial_stiffness_N, double tip_force_N,
                                           int steps = 4000);

}  // namespace wiresim
