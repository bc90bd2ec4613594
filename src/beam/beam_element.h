// The torsion-free geometrically exact Kirchhoff beam element (Meier et al. 2015; SPEC §2).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "beam/gauss_legendre.h"
#include "beam/hermite.h"
#include "beam/section.h"

namespace wiresim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

// Kinematics and stress resultants of the centreline at one point of an element.
struct BeamPoint {
  Vec3 position_W;        // r
  Vec3 tangent_W;         // r' (not unit: |r'| = 1 + axial strain)
  double axial_strain;    // |r'| - 1
  Vec3 curvature_W;       // kappa = r' x r'' / |r'|^2, 1/m
  double axial_force_N;   // EA * strain
  double bending_moment_Nm;  // EI * |kappa|
  double bend_radius_m;   // 1/|kappa|; +infinity when straight
  double axial_stress_Pa;    // N / A
  double bending_stress_Pa;  // M * R / I
  double max_stress_Pa;      // |N/A| + M R / I
};

// One two-node element of reference (straight, unstressed) length length_m.
// Internal energy Pi = int_0^l ( EA/2 (|r'|-1)^2 + EI/2 |r' x r''|^2 / |r'|^4 ) ds; the residual is
// its gradient with respect to q = [x1, t1, x2, t2] and the tangent its Hessian (symmetric).
// The element precomputes its shape functions at the Gauss points, so evaluation never allocates.
class BeamElement {
 public:
  BeamElement(const Section& section, double length_m, const GaussRule& rule);

  [[nodiscard]] double length() const { return length_m_; }
  [[nodiscard]] const GaussRule& rule() const { return rule_; }
  [[nodiscard]] const HermiteBasis& basis_at_gauss_point(int g) const { return basis_[g]; }

  // Internal energy, J.
  [[nodiscard]] double energy(const Vec12& q) const;

  // Internal force vector (gradient of energy()) into residual; the tangent (Hessian) into
  // tangent when it is not null. Both are overwritten, not accumulated.
  void internal_force(const Vec12& q, Vec12& residual, Mat12* tangent) const;

  // Centreline kinematics and resultants at xi in [-1, 1].
  [[nodiscard]] BeamPoint evaluate(const Vec12& q, double xi) const;

 private:
  Section section_;
  double length_m_;
  GaussRule rule_;
  std::array<HermiteBasis, GaussRule::kMaxPoints> basis_{};
};

// Centreline position at xi of the element with nodal vector q.
Vec3 interpolate_position(const Vec12& q, const HermiteBasis& basis);

}  // namespace wiresim
