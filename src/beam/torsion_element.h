// The geometrically exact Kirchhoff rod element with torsion (Meier, Popp, Wall 2014, CMAME 278:
// "SK" variant, smallest-rotation triad interpolation; 4C's beam3k): BeamElement's centreline
// (bending + axial energy, reused unchanged) plus one twist DOF per node and the torsion energy.
//
// Kinematics (material_triad.h for the nodal triads Lambda_1, Lambda_2). The field triad is the
// SR transport of node 1's triad, turned about the tangent by a linearly interpolated angle:
//   Lambda(s) = Rot(t_hat(s), alpha(s)) Lambda_SR(t_hat_1 -> t_hat(s)) Lambda_1,
//   alpha(s) = alpha_12 s / l,   alpha_12 = relative_twist_angle(Lambda_1, Lambda_2),
// s in [0, l] the reference arc length, t_hat = r'/|r'|. alpha_12 is the one angle that makes
// Lambda(l) = Lambda_2, so the element is C0 in the triad; linear alpha is the lowest order that
// does so (a higher-order rule would need interior twist DOFs, as the 4C element's optional middle
// node; not needed for cables whose torsion varies slowly). Torsional curvature, per reference arc
// length like BeamElement's bending curvature r' x r'' / |r'|^2 = t_hat x dt_hat/ds:
//   kappa_3(s) = alpha_12 / l + omega_SR(s),
//   omega_SR = -t_hat_1 . (r' x r'') / (|r'| (|r'| + t_hat_1 . r'))   (material_triad.h),
// the twist rate about t_hat of Lambda(s). Energy Pi = Pi_beam + int_0^l GJ/2 kappa_3^2 ds,
// by the element's Gauss rule.
//
// Properties: objective (every quantity is built from dot and cross products of rotated vectors)
// and path independent (a function of the physical nodal triads, not of the reference triads or
// twist DOFs that parametrise them). Because of the latter, alpha_12 lies in (-pi, pi]: an element
// must not be twisted by pi or more relative to its neighbour (mesh finer), and the energy jumps
// there. Domain: nonzero tangents, t_hat_i not antiparallel to its reference tangent, and
// t_hat_1 not antiparallel to t_hat(s) anywhere in the element (kSmallestRotationMinOnePlusCos);
// outside it evaluation throws std::domain_error.
//
// Derivatives: kappa_3 at a Gauss point is alpha_12 / l + omega(t_1, r', r''), with r', r''
// linear in q (Hermite shapes) and alpha_12 = alpha_2 - alpha_1 + beta(t_1, t_2) (mod 2 pi). The
// gradients and Hessians of omega (9 inputs, twist_rate.h) and beta (6 inputs, untwisted_angle.h)
// are closed-form (tested against nested AutoDiff, autodiff_hessian.h, which was 5x slower); the
// element residual and exact, symmetric tangent follow by the chain rule. No evaluation
// allocates.
#pragma once

#include <array>

#include <Eigen/Core>

#include "beam/beam_element.h"
#include "beam/dof_layout.h"
#include "beam/gauss_legendre.h"
#include "beam/material_triad.h"
#include "beam/section.h"

namespace wiresim {

// The reference triads of the element's two nodes (history data of the nodes).
using ElementReferenceTriads = std::array<ReferenceTriad, kNodesPerElement>;

// GJ = G J = E I / (1 + nu) of a solid circle (J = 2 I, G = E / (2 (1 + nu))) applied to the
// bundle's bending stiffness, N m^2: issue 11's default for cables, nu = 0.5.
double default_torsional_stiffness(const Section& section, double poisson_ratio = 0.5);

// Torsion at one point of an element.
struct TorsionPoint {
  double twist_curvature_radpm;               // kappa_3
  double torque_Nm;                           // GJ kappa_3
  double smallest_rotation_twist_rate_radpm;  // omega_SR, the part due to the centreline alone
};

// Gauss points of the torsion energy (fewer when the beam's rule has fewer). Its integrand
// (alpha_12 / l + omega_SR)^2 is smoother than the bending one: omega_SR varies only with the
// out-of-plane curvature, and four points are the least Meier, Popp and Wall (2014) found to keep
// the element's order; the torsion term then costs two thirds of what the beam's six would.
inline constexpr int kTorsionGaussPoints = 4;

// One two-node element of reference length length_m (see the header comment).
class TorsionElement {
 public:
  // torsional_stiffness_Nm2 = GJ > 0; the other arguments as BeamElement's. Throws
  // std::invalid_argument on a non-positive GJ (and as BeamElement does).
  TorsionElement(const Section& section, double torsional_stiffness_Nm2, double length_m,
                 const GaussRule& rule,
                 AxialStrain axial_strain = AxialStrain::kMinimallyConstrained);

  [[nodiscard]] double length() const { return beam_.length(); }
  [[nodiscard]] double torsional_stiffness() const { return torsional_stiffness_Nm2_; }
  [[nodiscard]] const BeamElement& beam() const { return beam_; }

  // Internal energy Pi_beam + Pi_T, J.
  [[nodiscard]] double energy(const ElementVector& q,
                              const ElementReferenceTriads& references) const;
  // Torsion energy Pi_T alone, J.
  [[nodiscard]] double torsion_energy(const ElementVector& q,
                                      const ElementReferenceTriads& references) const;

  // Gradient of energy() into residual, its Hessian into *tangent when tangent is not null; both
  // overwritten, not accumulated.
  void internal_force(const ElementVector& q, const ElementReferenceTriads& references,
                      ElementVector& residual, ElementMatrix* tangent) const;

  // alpha_12 of the header comment, rad.
  [[nodiscard]] double relative_twist(const ElementVector& q,
                                      const ElementReferenceTriads& references) const;
  // The physical triads Lambda_1, Lambda_2 of the two nodes.
  [[nodiscard]] std::array<Eigen::Matrix3d, kNodesPerElement> nodal_triads(
      const ElementVector& q, const ElementReferenceTriads& references) const;
  // The twist angle accumulated from node 1 to xi in [-1, 1]: the integral of kappa_3 over the
  // reference arc length (rad; alpha_12 at xi = 1 plus the centreline's share). 6-point Gauss
  // rule on [-1, xi].
  [[nodiscard]] double twist_from_start(const ElementVector& q,
                                        const ElementReferenceTriads& references, double xi) const;
  // Torsion resultants at xi in [-1, 1].
  [[nodiscard]] TorsionPoint evaluate(const ElementVector& q,
                                      const ElementReferenceTriads& references, double xi) const;

 private:
  BeamElement beam_;
  double torsional_stiffness_Nm2_;
  // The torsion energy's own Gauss rule and shapes at its points (see kTorsionGaussPoints).
  GaussRule torsion_rule_;
  std::array<HermiteBasis, kTorsionGaussPoints> torsion_basis_{};
};

}  // namespace wiresim
