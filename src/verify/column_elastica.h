// Reference solutions of the buckled column: the extensible elastica by shooting, and the
// inextensible one in closed form (complete elliptic integrals).
#pragma once

#include <Eigen/Core>

namespace wiresim {

struct ColumnElastica {
  Eigen::Vector2d tip_m = Eigen::Vector2d::Zero();  // (along the clamp's axis, across it)
  double tip_angle_rad = 0.0;                       // theta(L), the tip's turn from the axis
  double root_curvature_1_m = 0.0;                  // theta'(0)
};

// Planar column of reference length L clamped at the origin along +x, loaded at its free end by
// the dead force (-P, H): P compresses it, H is a lateral imperfection. The model is the continuum
// of wiresim's beam (energy EA/2 (lambda - 1)^2 + EI/2 theta'^2 per reference length):
//   x' = lambda cos(theta), y' = lambda sin(theta), EI theta'' = -lambda (P sin(theta) + H
//   cos(theta)), lambda = 1 + (H sin(theta) - P cos(theta)) / EA,  theta(0) = 0, theta'(L) = 0.
// First buckling mode, P above the Euler load pi^2 EI / (4 L^2) and below 9 times it (where the
// second mode appears): shooting on the tip angle theta(L) in (0, pi) -- classical Runge-Kutta
// from the tip (theta'(L) = 0) back to the clamp on `steps` intervals, bisection on theta(0) = 0
// -- so the branch is the one that leans towards +y. Shares no code with the finite elements.
ColumnElastica solve_column_elastica(double length_m, double bending_stiffness_Nm2,
                                     double axial_stiffness_N, double compression_N,
                                     double lateral_force_N, int steps = 4000);

// The inextensible elastica without imperfection (Timoshenko & Gere, Theory of Elastic Stability,
// 2.7): L sqrt(P / EI) = K(k), k = sin(alpha / 2), alpha the tip angle; the tip lies
// (2 E(k) / K(k) - 1) L along the axis and 2 k L / K(k) across it.
ColumnElastica column_elastica_closed_form(double length_m, double bending_stiffness_Nm2,
                                           double compression_N);

}  // namespace wiresim
