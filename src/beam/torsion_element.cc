#include "beam/torsion_element.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "beam/hermite.h"
#include "beam/twist_rate.h"
#include "beam/untwisted_angle.h"

namespace wiresim {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

Vec3 nodal_tangent(const ElementVector& q, int node) {
  return q.segment<3>(element_hermite_dof(2 * node + 1));
}

void require_domain(bool inside, const char* what) {
  if (!inside) throw std::domain_error(std::string("torsion element: ") + what);
}

// alpha_12 in (-pi, pi] and, when gradient_t is not null, d alpha_12 / d(t_1, t_2) (and the
// Hessian). The twists enter linearly with coefficients -1, +1.
double relative_twist_angle_of(const ElementVector& q, const ElementReferenceTriads& references,
                               Vec6* gradient_t, Mat6* hessian_t) {
  Vec6 x;
  x << nodal_tangent(q, 0), nodal_tangent(q, 1);
  const Vec3 unit_1 = x.head<3>().normalized();
  const Vec3 unit_2 = x.tail<3>().normalized();
  require_domain(smallest_rotation_defined(references[0].tangent_W, unit_1),
                 "node 1's tangent is antiparallel to its reference tangent");
  require_domain(smallest_rotation_defined(references[1].tangent_W, unit_2),
                 "node 2's tangent is antiparallel to its reference tangent");
  require_domain(smallest_rotation_defined(unit_1, unit_2), "the nodal tangents are antiparallel");
  const double beta =
      gradient_t == nullptr
          ? untwisted_relative_angle<double>(x.head<3>(), x.tail<3>(), references[0], references[1])
          : untwisted_relative_angle_derivatives(x, references[0], references[1], *gradient_t,
                                                 hessian_t);
  const double twist = q[element_twist_dof(1)] - q[element_twist_dof(0)] + beta;
  return std::remainder(twist, 2.0 * std::numbers::pi);
}

// The inputs (t_1, r', r'') of omega_SR at a point.
Vec9 point_inputs(const ElementVector& q, const HermiteBasis& basis) {
  Vec9 u = Vec9::Zero();
  u.head<3>() = nodal_tangent(q, 0);
  for (int k = 0; k < kHermiteShapes; ++k) {
    u.segment<3>(3) += basis.d_ds[k] * q.segment<3>(element_hermite_dof(k));
    u.segment<3>(6) += basis.d2_ds2[k] * q.segment<3>(element_hermite_dof(k));
  }
  return u;
}

// The inputs (t_1, r', r'') are three 3-blocks X = 0, 1, 2, each a sum over the Hermite
// coefficients k of input_weight(X, k) * q_k: d(input X)/dq_k = input_weight(X, k) I. Products
// with this Jacobian B are done blockwise (B is 9x14 and mostly zeros; dense, Eigen's GEMM path
// cost more than the rest of the element).
double input_weight(const HermiteBasis& basis, int block, int k) {
  if (block == 0) return k == 1 ? 1.0 : 0.0;
  return block == 1 ? basis.d_ds[k] : basis.d2_ds2[k];
}

// B^T v.
ElementVector pull_back(const HermiteBasis& basis, const Vec9& v) {
  ElementVector out = ElementVector::Zero();
  for (int k = 0; k < kHermiteShapes; ++k) {
    for (int x = 0; x < 3; ++x) {
      out.segment<3>(element_hermite_dof(k)) += input_weight(basis, x, k) * v.segment<3>(3 * x);
    }
  }
  return out;
}

// tangent += scale B^T H B for a symmetric H. Block 0 (t_1) enters only through the Hermite
// coefficient k = 1, so its products are skipped elsewhere; the blocks below the diagonal are
// computed and mirrored (half the 3x3 products of the plain double loop).
void add_pulled_back(const HermiteBasis& basis, const Mat9& h, double scale,
                     ElementMatrix& tangent) {
  std::array<std::array<Mat3, kHermiteShapes>, 3> h_b;  // (H B) in 3x3 blocks (X, m)
  for (int x = 0; x < 3; ++x) {
    for (int m = 0; m < kHermiteShapes; ++m) {
      h_b[x][m] =
          basis.d_ds[m] * h.block<3, 3>(3 * x, 3) + basis.d2_ds2[m] * h.block<3, 3>(3 * x, 6);
    }
    h_b[x][1] += h.block<3, 3>(3 * x, 0);
  }
  for (int k = 0; k < kHermiteShapes; ++k) {
    const double w1 = scale * basis.d_ds[k];
    const double w2 = scale * basis.d2_ds2[k];
    for (int m = 0; m <= k; ++m) {
      Mat3 block = w1 * h_b[1][m] + w2 * h_b[2][m];
      if (k == 1) block += scale * h_b[0][m];
      tangent.block<3, 3>(element_hermite_dof(k), element_hermite_dof(m)) += block;
      if (m != k) {
        tangent.block<3, 3>(element_hermite_dof(m), element_hermite_dof(k)) += block.transpose();
      }
    }
  }
}

// Lambda_SR(t_hat_1 -> t_hat(s)) must be defined at the point with inputs u = (t_1, r', r'').
// (smallest_rotation_defined of the two unit vectors, without forming them: this runs at every
// Gauss point of every evaluation.)
void require_point_domain(const Vec9& u) {
  const double norms = std::sqrt(u.head<3>().squaredNorm() * u.segment<3>(3).squaredNorm());
  require_domain(norms + u.head<3>().dot(u.segment<3>(3)) > kSmallestRotationMinOnePlusCos * norms,
                 "the centreline tangent turns antiparallel to node 1's within the element");
}

// omega_SR at a point from its inputs, after the domain check (with derivatives: twist_rate.h).
double twist_rate(const Vec9& u) {
  require_point_domain(u);
  return smallest_rotation_twist_rate<double>(u.head<3>(), u.segment<3>(3), u.segment<3>(6));
}

double twist_rate(const Vec9& u, Vec9& gradient, Mat9* hessian) {
  require_point_domain(u);
  return smallest_rotation_twist_rate_derivatives(u, gradient, hessian);
}

}  // namespace

double default_torsional_stiffness(const Section& section, double poisson_ratio) {
  return section.bending_stiffness_Nm2 / (1.0 + poisson_ratio);
}

TorsionElement::TorsionElement(const Section& section, double torsional_stiffness_Nm2,
                               double length_m, const GaussRule& rule, AxialStrain axial_strain)
    : beam_(section, length_m, rule, axial_strain),
      torsional_stiffness_Nm2_(torsional_stiffness_Nm2),
      torsion_rule_(gauss_legendre(std::min(rule.count, kTorsionGaussPoints))) {
  for (int g = 0; g < torsion_rule_.count; ++g) {
    torsion_basis_[g] = hermite_basis(torsion_rule_.points[g], length_m);
  }
  if (!(torsional_stiffness_Nm2 > 0.0)) {
    throw std::invalid_argument("torsion element: torsional stiffness GJ must be positive");
  }
}

double TorsionElement::torsion_energy(const ElementVector& q,
                                      const ElementReferenceTriads& references) const {
  const double alpha_12 = relative_twist_angle_of(q, references, nullptr, nullptr);
  const double l = length();
  double total = 0.0;
  for (int g = 0; g < torsion_rule_.count; ++g) {
    const double kappa_3 = alpha_12 / l + twist_rate(point_inputs(q, torsion_basis_[g]));
    total +=
        torsion_rule_.weights[g] * 0.5 * l * 0.5 * torsional_stiffness_Nm2_ * kappa_3 * kappa_3;
  }
  return total;
}

double TorsionElement::energy(const ElementVector& q,
                              const ElementReferenceTriads& references) const {
  return beam_.energy(q) + torsion_energy(q, references);
}

void TorsionElement::internal_force(const ElementVector& q,
                                    const ElementReferenceTriads& references,
                                    ElementVector& residual, ElementMatrix* tangent) const {
  // Bending and axial: the torsion-free element (its twist rows are zero).
  beam_.internal_force(q, residual, tangent);

  // alpha_12 and its derivatives with respect to q.
  Vec6 beta_gradient;
  Mat6 beta_hessian;
  const double alpha_12 = relative_twist_angle_of(q, references, &beta_gradient,
                                                  tangent != nullptr ? &beta_hessian : nullptr);
  ElementVector alpha_gradient = ElementVector::Zero();
  alpha_gradient.segment<3>(element_hermite_dof(1)) = beta_gradient.head<3>();
  alpha_gradient.segment<3>(element_hermite_dof(3)) = beta_gradient.tail<3>();
  alpha_gradient[element_twist_dof(0)] = -1.0;
  alpha_gradient[element_twist_dof(1)] = 1.0;

  // Pi_T = sum_g w_g GJ/2 kappa_3^2 with kappa_3 = alpha_12 / l + omega(B_g q):
  //   dPi_T = sum w GJ kappa_3 dkappa_3,  dkappa_3 = B^T domega + dalpha_12 / l,
  //   d2Pi_T = sum w GJ (dkappa_3 dkappa_3^T + kappa_3 B^T d2omega B) + (sum w GJ kappa_3 / l)
  //            d2alpha_12.
  const double l = length();
  double alpha_hessian_factor = 0.0;
  for (int g = 0; g < torsion_rule_.count; ++g) {
    const HermiteBasis& basis = torsion_basis_[g];
    Vec9 omega_gradient;
    Mat9 omega_hessian;
    const double omega = twist_rate(point_inputs(q, basis), omega_gradient,
                                    tangent != nullptr ? &omega_hessian : nullptr);
    const double kappa_3 = alpha_12 / l + omega;
    const double w = torsion_rule_.weights[g] * 0.5 * l * torsional_stiffness_Nm2_;
    const ElementVector kappa_gradient = pull_back(basis, omega_gradient) + alpha_gradient / l;
    residual += w * kappa_3 * kappa_gradient;
    if (tangent == nullptr) continue;
    tangent->noalias() += w * kappa_gradient * kappa_gradient.transpose();
    add_pulled_back(basis, omega_hessian, w * kappa_3, *tangent);
    alpha_hessian_factor += w * kappa_3 / l;
  }
  if (tangent != nullptr) {
    const int t1 = element_hermite_dof(1);
    const int t2 = element_hermite_dof(3);
    tangent->block<3, 3>(t1, t1) += alpha_hessian_factor * beta_hessian.block<3, 3>(0, 0);
    tangent->block<3, 3>(t1, t2) += alpha_hessian_factor * beta_hessian.block<3, 3>(0, 3);
    tangent->block<3, 3>(t2, t1) += alpha_hessian_factor * beta_hessian.block<3, 3>(3, 0);
    tangent->block<3, 3>(t2, t2) += alpha_hessian_factor * beta_hessian.block<3, 3>(3, 3);
  }
}

double TorsionElement::relative_twist(const ElementVector& q,
                                      const ElementReferenceTriads& references) const {
  return relative_twist_angle_of(q, references, nullptr, nullptr);
}

std::array<Eigen::Matrix3d, kNodesPerElement> TorsionElement::nodal_triads(
    const ElementVector& q, const ElementReferenceTriads& references) const {
  std::array<Eigen::Matrix3d, kNodesPerElement> triads;
  for (int node = 0; node < kNodesPerElement; ++node) {
    triads[node] =
        nodal_triad(nodal_tangent(q, node), q[element_twist_dof(node)], references[node]);
  }
  return triads;
}

double TorsionElement::twist_from_start(const ElementVector& q,
                                        const ElementReferenceTriads& references, double xi) const {
  static const GaussRule rule = gauss_legendre(6);
  const double half_span = 0.5 * (xi + 1.0);  // d(xi) / d(eta) on eta in [-1, 1]
  const double l = length();
  double omega_integral = 0.0;
  for (int g = 0; g < rule.count; ++g) {
    const double at = -1.0 + half_span * (rule.points[g] + 1.0);
    omega_integral +=
        rule.weights[g] * half_span * 0.5 * l * twist_rate(point_inputs(q, hermite_basis(at, l)));
  }
  return relative_twist(q, references) * 0.5 * (xi + 1.0) + omega_integral;
}

TorsionPoint TorsionElement::evaluate(const ElementVector& q,
                                      const ElementReferenceTriads& references, double xi) const {
  const double omega = twist_rate(point_inputs(q, hermite_basis(xi, length())));
  TorsionPoint p{};
  p.smallest_rotation_twist_rate_radpm = omega;
  p.twist_curvature_radpm = relative_twist(q, references) / length() + omega;
  p.torque_Nm = torsional_stiffness_Nm2_ * p.twist_curvature_radpm;
  return p;
}

}  // namespace wiresim
