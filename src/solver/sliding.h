// Sliding attachments (guides and rings): the cable passes through a point and slides through it
// without friction. docs/sliding.md derives the formulation; in short:
//
// The material arc length sigma of the cable at the point is an unknown of the solve, and so are
// the multipliers lambda of the constraint g(u, sigma) = 0,
//   ring:   r(sigma) - p = 0                                  (3 rows: the position),
//   guide:  r(sigma) - p = 0,  b1 . r'(sigma) = b2 . r'(sigma) = 0   (+2: the direction e),
// r the element's Hermite centreline at sigma, p the point, {e, b1, b2} the guide's axis and two
// normals. The solve finds a stationary point of the Lagrangian
//   L(u, sigma, lambda) = Pi(u) + V(sigma) + lambda . g,
// with Newton's method on all of (u, sigma, lambda). dL/dsigma = lambda . dg/dsigma + V'(sigma) = 0
// is the frictionless sliding: for a ring it says that the support force -lambda is normal to
// the cable, exactly. V is the potential of a force that pulls the cable through the point (0 for
// guides and rings). The tangent is the Hessian of L: symmetric and exact, so Newton converges
// quadratically. g is linear in u, so only the sigma derivatives add curvature.
//
// The band block alone (K, the cable's own tangent) is singular where only a sliding point holds
// the cable (a cable hanging through a ring). Each Newton system is therefore taken with P times
// the constraint rows added to the u rows and the sigma row (P diagonal positive, EA / h and
// EI / h): a row operation, which changes neither the solution nor the symmetry, and makes the
// u-u block K + G^T P G, regular wherever the constraint holds what K leaves free. In the terms
// below it appears as mu = lambda + P g in the residuals and the G^T P G, G^T P dg/dsigma,
// dg/dsigma . P dg/dsigma parts of the tangent; the curvature terms keep lambda (with mu they
// would be the Hessian of the augmented Lagrangian L + g . P g / 2, whose curvature P g d2g/ds2
// misleads the first iteration of a step that moved the point, g != 0, by far). At a solution
// g = 0 and mu = lambda. G^T P G lies on one element, so the band is kept, and sigma and lambda
// form a border of a few columns (solver/bordered_solve.h).
//
// Travel: sigma stays within [s_min, s_max]. At a bound the point holds the cable like a clamp
// (a stop): sigma is fixed and dL/dsigma is the force the stop takes along the cable.
#pragma once

#include <array>

#include <Eigen/Core>

#include "beam/beam_element.h"
#include "beam/dof_layout.h"
#include "solver/cable_model.h"

namespace wiresim {

inline constexpr int kMaxSlidingRows = 5;  // position (3) and direction (2)
using SlidingVector = Eigen::Matrix<double, kMaxSlidingRows, 1>;

// Where and how one sliding attachment holds its cable at one step, world frame.
struct SlidingConstraint {
  bool holds_direction = false;  // a guide; false: a ring (position only)
  Vec3 p_W = Vec3::Zero();       // the point the cable passes through, m
  Vec3 axis_W = Vec3::UnitX();   // guides: unit direction of the passage
  double s_min_m = 0.0;          // travel: the arc length at the point stays within
  double s_max_m = 0.0;          //   [s_min_m, s_max_m] of the cable
  // The pull through the point: V(sigma) = pull_N sigma + spring_rate_N_m (sigma - s_pull0_m)^2
  // / 2, so a positive pull draws the cable towards smaller arc lengths (0 for guides and rings).
  double pull_N = 0.0;
  double spring_rate_N_m = 0.0;
  double s_pull0_m = 0.0;

  [[nodiscard]] int rows() const { return holds_direction ? 5 : 3; }
  // dV/dsigma at sigma (d2V/dsigma2 is spring_rate_N_m).
  [[nodiscard]] double pull_force(double s_m) const {
    return pull_N + spring_rate_N_m * (s_m - s_pull0_m);
  }
};

// The unknowns of one sliding attachment beyond the cable's DOFs.
struct SlidingUnknowns {
  double s_m = 0.0;                                  // sigma, the material arc length at the point
  SlidingVector multiplier = SlidingVector::Zero();  // lambda (rows() of them)
  int stop = 0;  // -1: held at s_min_m, +1: at s_max_m, 0: sliding
};

// Everything the solve needs of one sliding attachment at (u, sigma, lambda): the element that
// holds sigma and the contributions to residual and tangent, in global coordinates.
struct SlidingTerms {
  int element = 0;
  double xi = 0.0;
  int rows = 0;
  SlidingVector g = SlidingVector::Zero();  // constraint value (m; unitless for the direction)
  SlidingVector multiplier_effective = SlidingVector::Zero();  // mu = lambda + P g
  ElementVector residual_u = ElementVector::Zero();            // G^T mu, on the element's DOFs
  ElementMatrix tangent_uu = ElementMatrix::Zero();            // G^T P G
  ElementVector tangent_u_sigma = ElementVector::Zero();  // dG^T/dsigma lambda + G^T P dg/dsigma
  // G^T: column i is d g_i / d q (rows() columns are used).
  Eigen::Matrix<double, kElementDofs, kMaxSlidingRows> tangent_u_lambda =
      Eigen::Matrix<double, kElementDofs, kMaxSlidingRows>::Zero();
  double residual_sigma = 0.0;  // dL/dsigma, N
  double tangent_sigma_sigma = 0.0;
  SlidingVector tangent_sigma_lambda = SlidingVector::Zero();  // dg/dsigma
  Vec3 point_W = Vec3::Zero();                                 // r(sigma)
  Vec3 tangent_W = Vec3::Zero();                               // r'(sigma)
};

// The element holding arc length s_m (the one that starts there at an interior node; the last
// at the cable's end). s_m within [0, L].
int sliding_element(const CableModel& model, double s_m);

// The diagonal P of the row operation (see the header): EA / h for position rows, EI / h for
// direction rows, h the element's length: the size of the band block's own diagonal there.
SlidingVector sliding_penalty(const CableModel& model, int element);

// The terms of constraint c with unknowns x at state u.
SlidingTerms sliding_terms(const CableModel& model, const Eigen::VectorXd& u,
                           const SlidingConstraint& c, const SlidingUnknowns& x);

}  // namespace wiresim
