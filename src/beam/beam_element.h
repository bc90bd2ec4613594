// The torsion-free geometrically exact Kirchhoff beam element (Meier, Popp, Wall 2015).
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "beam/dof_layout.h"
#include "beam/gauss_legendre.h"
#include "beam/hermite.h"
#include "beam/section.h"

namespace wiresim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Kinematics and stress resultants of the centreline at one point of an element.
struct BeamPoint {
  Vec3 position_W;           // r
  Vec3 tangent_W;            // r' (not unit: |r'| = 1 + axial strain)
  double axial_strain;       // |r'| - 1
  Vec3 curvature_W;          // kappa = r' x r'' / |r'|^2, 1/m
  double axial_force_N;      // EA * strain
  double bending_moment_Nm;  // EI * |kappa|
  double bend_radius_m;      // 1/|kappa|; +infinity when straight
  double axial_stress_Pa;    // N / A
  double bending_stress_Pa;  // M * R / I
  double max_stress_Pa;      // |N/A| + M R / I
};

// How the axial strain enters the energy.
enum class AxialStrain {
  // eps = |r'| - 1 at every Gauss point (the thesis). Locks in membrane mode when the element is
  // slender (l/R >> 10): bending then costs spurious stretching energy (thesis Fig. 4.4).
  kStandard,
  // Minimally constrained strains (Meier, Popp, Wall 2017): eps is computed at xi = -1, 0, 1 and
  // interpolated with quadratic Lagrange polynomials, removing membrane locking while keeping the
  // element hyperelastic (symmetric tangent) and its optimal order.
  kMinimallyConstrained,
};

// One two-node element of reference (straight, unstressed) length length_m.
// Internal energy Pi = int_0^l ( EA/2 eps^2 + EI/2 |r' x r''|^2 / |r'|^4 ) ds with eps as chosen by
// AxialStrain; the residual is its gradient with respect to the element vector q
// (beam/dof_layout.h; Hermite coefficients x1, t1, x2, t2) and the tangent its Hessian (symmetric).
// The element precomputes its shape functions at the Gauss points, so evaluation never allocates.
class BeamElement {
 public:
  BeamElement(const Section& section, double length_m, const GaussRule& rule,
              AxialStrain axial_strain = AxialStrain::kMinimallyConstrained);

  [[nodiscard]] double length() const { return length_m_; }
  [[nodiscard]] const GaussRule& rule() const { return rule_; }
  [[nodiscard]] const HermiteBasis& basis_at_gauss_point(int g) const { return basis_[g]; }

  // Internal energy, J.
  [[nodiscard]] double energy(const ElementVector& q) const;

  // Internal force vector (gradient of energy()) into residual; the tangent (Hessian) into
  // tangent when it is not null. Both are overwritten, not accumulated.
  void internal_force(const ElementVector& q, ElementVector& residual,
                      ElementMatrix* tangent) const;

  // Centreline kinematics and resultants at xi in [-1, 1]; the axial strain is the one the
  // energy uses (interpolated for kMinimallyConstrained).
  [[nodiscard]] BeamPoint evaluate(const ElementVector& q, double xi) const;

 private:
  // Axial energy of the minimally constrained strains, added to residual/tangent.
  double add_collocated_axial(const ElementVector& q, ElementVector* residual,
                              ElementMatrix* tangent) const;

  Section section_;
  double length_m_;
  GaussRule rule_;
  AxialStrain axial_strain_;
  std::array<HermiteBasis, GaussRule::kMaxPoints> basis_{};
  std::array<HermiteBasis, 3> collocation_basis_{};             // at xi = -1, 0, 1
  Eigen::Matrix3d collocation_mass_ = Eigen::Matrix3d::Zero();  // int L_c L_d ds
};

// Centreline position at xi of the element with nodal vector q.
Vec3 interpolate_position(const ElementVector& q, const HermiteBasis& basis);

}  // namespace wiresim
