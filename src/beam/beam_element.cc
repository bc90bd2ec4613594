#include "beam/beam_element.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "beam/skew.h"

namespace wiresim {
namespace {

// r' and r'' at a point: derivatives of the Hermite interpolation.
void centreline_derivatives(const ElementVector& q, const HermiteBasis& b, Vec3& a, Vec3& c) {
  a.setZero();
  c.setZero();
  for (int k = 0; k < kHermiteShapes; ++k) {
    a += b.d_ds[k] * q.segment<3>(element_hermite_dof(k));
    c += b.d2_ds2[k] * q.segment<3>(element_hermite_dof(k));
  }
}

// Energy density W(a, b) = EA/2 (|a|-1)^2 + EI/2 |a x b|^2 / |a|^4 and its first and second
// derivatives with respect to a = r' and b = r''. Derivation (C = |a x b|^2, A = |a|^2,
// f = C / A^2, c = a x b):
//   dC/da = 2 b x c,  dC/db = 2 c x a,  d(b x c)/da = -[b]^2,  d(c x a)/db = -[a]^2,
//   d(b x c)/db = [b][a] - [c],  d(c x a)/da = [a][b] + [c]  (with [v] the cross-product matrix).
struct DensityDerivatives {
  double energy;
  Vec3 w_a, w_b;
  Mat3 w_aa, w_ab, w_bb;  // w_ab(i, j) = d2W / da_i db_j
};

DensityDerivatives density(double ea, double ei, const Vec3& a, const Vec3& b, bool hessian) {
  DensityDerivatives d{};
  const double norm_a = a.norm();
  const double A = norm_a * norm_a;
  const Vec3 c = a.cross(b);
  const double C = c.squaredNorm();
  const double strain = norm_a - 1.0;
  const Vec3 b_x_c = b.cross(c);
  const Vec3 c_x_a = c.cross(a);
  const double inv_A = 1.0 / A;
  const double inv_A2 = inv_A * inv_A;
  const double inv_A3 = inv_A2 * inv_A;

  d.energy = 0.5 * ea * strain * strain + 0.5 * ei * C * inv_A2;
  const Vec3 a_hat = a / norm_a;
  d.w_a = ea * strain * a_hat + 0.5 * ei * (2.0 * inv_A2 * b_x_c - 4.0 * C * inv_A3 * a);
  d.w_b = 0.5 * ei * 2.0 * inv_A2 * c_x_a;
  if (!hessian) return d;

  const Mat3 I = Mat3::Identity();
  const Mat3 aa = a_hat * a_hat.transpose();
  const Mat3 axial = ea * (aa + (strain / norm_a) * (I - aa));
  const Mat3 sa = skew(a);
  const Mat3 sb = skew(b);
  const Mat3 sc = skew(c);
  const Mat3 f_aa = -2.0 * inv_A2 * sb * sb -
                    8.0 * inv_A3 * (b_x_c * a.transpose() + a * b_x_c.transpose()) +
                    24.0 * C * inv_A3 * inv_A * (a * a.transpose()) - 4.0 * C * inv_A3 * I;
  const Mat3 f_ab = 2.0 * inv_A2 * (sb * sa - sc) - 8.0 * inv_A3 * a * c_x_a.transpose();
  const Mat3 f_bb = -2.0 * inv_A2 * sa * sa;
  d.w_aa = axial + 0.5 * ei * f_aa;
  d.w_ab = 0.5 * ei * f_ab;
  d.w_bb = 0.5 * ei * f_bb;
  return d;
}

// Quadratic Lagrange polynomials on the nodes xi = -1, 0, 1.
Vec3 lagrange_quadratic(double xi) {
  return {0.5 * xi * (xi - 1.0), 1.0 - xi * xi, 0.5 * xi * (xi + 1.0)};
}

}  // namespace

Vec3 interpolate_position(const ElementVector& q, const HermiteBasis& basis) {
  Vec3 r = Vec3::Zero();
  for (int k = 0; k < kHermiteShapes; ++k)
    r += basis.value[k] * q.segment<3>(element_hermite_dof(k));
  return r;
}

BeamElement::BeamElement(const Section& section, double length_m, const GaussRule& rule,
                         AxialStrain axial_strain)
    : section_(section), length_m_(length_m), rule_(rule), axial_strain_(axial_strain) {
  if (!(length_m > 0.0)) throw std::invalid_argument("beam element: length must be positive");
  if (rule.count < 1) throw std::invalid_argument("beam element: empty quadrature rule");
  for (int g = 0; g < rule_.count; ++g) basis_[g] = hermite_basis(rule_.points[g], length_m_);
  for (int c = 0; c < 3; ++c) collocation_basis_[c] = hermite_basis(c - 1.0, length_m_);
  for (int g = 0; g < rule_.count; ++g) {
    const Vec3 l = lagrange_quadratic(rule_.points[g]);
    collocation_mass_ += rule_.weights[g] * 0.5 * length_m_ * l * l.transpose();
  }
}

double BeamElement::add_collocated_axial(const ElementVector& q, ElementVector* residual,
                                         ElementMatrix* tangent) const {
  const double ea = section_.axial_stiffness_N;
  std::array<Vec3, 3> a_hat;
  Vec3 strain, norm_a;
  for (int c = 0; c < 3; ++c) {
    Vec3 a, b;
    centreline_derivatives(q, collocation_basis_[c], a, b);
    norm_a[c] = a.norm();
    strain[c] = norm_a[c] - 1.0;
    a_hat[c] = a / norm_a[c];
  }
  // Pi_axial = EA/2 eps^T M eps, M = int L L^T ds; d eps_c / d q_k = N'_k(xi_c) a_hat_c.
  const Vec3 force = ea * (collocation_mass_ * strain);
  if (residual != nullptr) {
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < kHermiteShapes; ++k) {
        residual->segment<3>(element_hermite_dof(k)) +=
            force[c] * collocation_basis_[c].d_ds[k] * a_hat[c];
      }
    }
  }
  if (tangent != nullptr) {
    for (int c = 0; c < 3; ++c) {
      const Mat3 geometric =
          force[c] / norm_a[c] * (Mat3::Identity() - a_hat[c] * a_hat[c].transpose());
      for (int d = 0; d < 3; ++d) {
        const Mat3 material = ea * collocation_mass_(c, d) * a_hat[c] * a_hat[d].transpose();
        for (int k = 0; k < kHermiteShapes; ++k) {
          for (int m = 0; m < kHermiteShapes; ++m) {
            const double nk = collocation_basis_[c].d_ds[k];
            const double nm = collocation_basis_[d].d_ds[m];
            auto block = tangent->block<3, 3>(element_hermite_dof(k), element_hermite_dof(m));
            block += nk * nm * material;
            if (c == d) block += nk * nm * geometric;
          }
        }
      }
    }
  }
  return 0.5 * ea * strain.dot(collocation_mass_ * strain);
}

double BeamElement::energy(const ElementVector& q) const {
  const bool collocated = axial_strain_ == AxialStrain::kMinimallyConstrained;
  const double ea = collocated ? 0.0 : section_.axial_stiffness_N;
  const double ei = section_.bending_stiffness_Nm2;
  const double jacobian = 0.5 * length_m_;
  double total = 0.0;
  for (int g = 0; g < rule_.count; ++g) {
    Vec3 a, b;
    centreline_derivatives(q, basis_[g], a, b);
    total += rule_.weights[g] * jacobian * density(ea, ei, a, b, false).energy;
  }
  if (collocated) total += add_collocated_axial(q, nullptr, nullptr);
  return total;
}

void BeamElement::internal_force(const ElementVector& q, ElementVector& residual,
                                 ElementMatrix* tangent) const {
  const bool collocated = axial_strain_ == AxialStrain::kMinimallyConstrained;
  const double ea = collocated ? 0.0 : section_.axial_stiffness_N;
  const double ei = section_.bending_stiffness_Nm2;
  const double jacobian = 0.5 * length_m_;
  residual.setZero();
  if (tangent != nullptr) tangent->setZero();
  for (int g = 0; g < rule_.count; ++g) {
    const HermiteBasis& basis = basis_[g];
    Vec3 a, b;
    centreline_derivatives(q, basis, a, b);
    const DensityDerivatives d = density(ea, ei, a, b, tangent != nullptr);
    const double w = rule_.weights[g] * jacobian;
    // r' and r'' are linear in q with scalar shape factors per nodal 3-vector, so the element
    // matrices are assembled from 3x3 blocks.
    for (int k = 0; k < kHermiteShapes; ++k) {
      residual.segment<3>(element_hermite_dof(k)) +=
          w * (basis.d_ds[k] * d.w_a + basis.d2_ds2[k] * d.w_b);
    }
    if (tangent == nullptr) continue;
    for (int k = 0; k < kHermiteShapes; ++k) {
      for (int m = 0; m < kHermiteShapes; ++m) {
        const double pk = basis.d_ds[k], qk = basis.d2_ds2[k];
        const double pm = basis.d_ds[m], qm = basis.d2_ds2[m];
        auto block = tangent->block<3, 3>(element_hermite_dof(k), element_hermite_dof(m));
        block += w * (pk * pm * d.w_aa + pk * qm * d.w_ab + qk * pm * d.w_ab.transpose() +
                      qk * qm * d.w_bb);
      }
    }
  }
  if (collocated) add_collocated_axial(q, &residual, tangent);
}

BeamPoint BeamElement::evaluate(const ElementVector& q, double xi) const {
  const HermiteBasis basis = hermite_basis(xi, length_m_);
  Vec3 a, b;
  centreline_derivatives(q, basis, a, b);
  BeamPoint p{};
  p.position_W = interpolate_position(q, basis);
  p.tangent_W = a;
  const double norm_a = a.norm();
  p.axial_strain = norm_a - 1.0;
  if (axial_strain_ == AxialStrain::kMinimallyConstrained) {
    Vec3 strain;
    for (int c = 0; c < 3; ++c) {
      Vec3 ac, bc;
      centreline_derivatives(q, collocation_basis_[c], ac, bc);
      strain[c] = ac.norm() - 1.0;
    }
    p.axial_strain = lagrange_quadratic(xi).dot(strain);
  }
  p.curvature_W = a.cross(b) / (norm_a * norm_a);
  const double kappa = p.curvature_W.norm();
  p.axial_force_N = section_.axial_stiffness_N * p.axial_strain;
  p.bending_moment_Nm = section_.bending_stiffness_Nm2 * kappa;
  p.bend_radius_m = kappa > 0.0 ? 1.0 / kappa : std::numeric_limits<double>::infinity();
  p.axial_stress_Pa = p.axial_force_N / section_.area_m2;
  p.bending_stress_Pa = p.bending_moment_Nm * section_.outer_radius_m / section_.second_moment_m4;
  p.max_stress_Pa = std::abs(p.axial_stress_Pa) + p.bending_stress_Pa;
  return p;
}

}  // namespace wiresim
