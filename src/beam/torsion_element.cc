#include "beam/torsion_element.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "beam/hermite.h"
#include "beam/skew.h"
#include "beam/twist_rate.h"
#include "beam/untwisted_angle.h"

namespace wiresim {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

Vec3 nodal_tangent(const ElementVector& q, int node) {
  return q.segment<3>(element_hermite_dof(2 * node + 1));
}

constexpr const char* kPointOutsideDomain =
    "the centreline tangent turns antiparallel to node 1's within the element";

void require_domain(bool inside, const char* what) {
  if (!inside) throw std::domain_error(std::string("torsion element: ") + what);
}

// alpha_12 in (-pi, pi] and, when gradient_t is not null, d alpha_12 / d(t_1, t_2) (and the
// Hessian), from the nodal tangents' chains (chain_i of node i's tangent). The twists enter
// linearly with coefficients -1, +1.
double relative_twist_angle_of(const ElementVector& q, const ElementReferenceTriads& references,
                               const UnitVectorChain& chain_1, const UnitVectorChain& chain_2,
                               Vec6* gradient_t, Mat6* hessian_t) {
  const Vec3& unit_1 = chain_1.unit;
  const Vec3& unit_2 = chain_2.unit;
  require_domain(smallest_rotation_defined(references[0].tangent_W, unit_1),
                 "node 1's tangent is antiparallel to its reference tangent");
  require_domain(smallest_rotation_defined(references[1].tangent_W, unit_2),
                 "node 2's tangent is antiparallel to its reference tangent");
  require_domain(smallest_rotation_defined(unit_1, unit_2), "the nodal tangents are antiparallel");
  const double beta =
      gradient_t == nullptr
          ? untwisted_relative_angle_of_units<double>(unit_1, unit_2, references[0], references[1])
          : untwisted_relative_angle_derivatives(chain_1, chain_2, references[0], references[1],
                                                 *gradient_t, hessian_t);
  const double twist = q[element_twist_dof(1)] - q[element_twist_dof(0)] + beta;
  // remainder() costs as much as a tenth of the twist energy's tangent; the angle is nearly
  // always in range already (and remainder() is the identity there).
  if (std::abs(twist) <= std::numbers::pi) return twist;
  return std::remainder(twist, 2.0 * std::numbers::pi);
}

double relative_twist_angle_of(const ElementVector& q, const ElementReferenceTriads& references) {
  return relative_twist_angle_of(q, references, UnitVectorChain(nodal_tangent(q, 0)),
                                 UnitVectorChain(nodal_tangent(q, 1)), nullptr, nullptr);
}

// The inputs (t_1, r', r'') of omega_SR at a point.
[[gnu::always_inline]] inline Vec9 point_inputs(const ElementVector& q, const HermiteBasis& basis) {
  Vec9 u = Vec9::Zero();
  u.head<3>() = nodal_tangent(q, 0);
  for (int k = 0; k < kHermiteShapes; ++k) {
    u.segment<3>(3) += basis.d_ds[k] * q.segment<3>(element_hermite_dof(k));
    u.segment<3>(6) += basis.d2_ds2[k] * q.segment<3>(element_hermite_dof(k));
  }
  return u;
}

// The inputs (t_1, r', r'') are three 3-blocks X = 0, 1, 2, each a sum over the Hermite
// coefficients k of E(X, k) q_k with E(0, k) = [k = 1], E(1, k) = d_ds[k], E(2, k) = d2_ds2[k]:
// d(input X)/dq_k = E(X, k) I. B^T v for v = (v_t, v_p, v_c), for this Jacobian B, blockwise (B
// is 9x14 and mostly zeros; dense, Eigen's GEMM path cost more than the rest of the element);
// v_c null for v_c = 0. Inlined, with the blocks passed separately: a copy of the 9-vector, read
// back in 16-byte packets across its 3-blocks, stalled on store forwarding.
[[gnu::always_inline]] inline ElementVector pull_back(const HermiteBasis& basis, const Vec3& v_t,
                                                      const Vec3& v_p, const Vec3* v_c) {
  ElementVector out = ElementVector::Zero();
  for (int k = 0; k < kHermiteShapes; ++k) {
    if (v_c == nullptr) {
      out.segment<3>(element_hermite_dof(k)) = basis.d_ds[k] * v_p;
    } else {
      out.segment<3>(element_hermite_dof(k)) = basis.d_ds[k] * v_p + basis.d2_ds2[k] * *v_c;
    }
  }
  out.segment<3>(element_hermite_dof(1)) += v_t;
  return out;
}

// (p p^T)'s unique entries xx, yx, zx, yy, zy, zz and the symmetric matrix they make.
Vec6 unique_outer(const Vec3& p) {
  Vec6 u;
  u << p.x() * p.x(), p.y() * p.x(), p.z() * p.x(), p.y() * p.y(), p.z() * p.y(), p.z() * p.z();
  return u;
}
Mat3 symmetric_from(const Vec6& u) {
  Mat3 m;
  m << u[0], u[1], u[2], u[1], u[3], u[4], u[2], u[4], u[5];
  return m;
}

// sum_g scale_g B_g^T S_g B_g over the Gauss points for the sparse part S of omega_SR's second
// derivative (twist_rate.h), gathered per element. With E as above, block (k, m) of B^T S B is
//   E1k E1m S_pp + (E1k E2m - E2k E1m) [a]x / D + [k = 1] (E1m S_ap + E2m S_ac) (chained to t_1)
//   + its transpose's counterpart for [m = 1],
// and every S block is a sum of I, [v]x, p a^T and p p^T with scalar weights, a being node 1's
// tangent at every point. The points only store their scalars and vectors; each 3x3 block is then
// formed once, its sums over the points being short dot and matrix-vector products (forming the
// blocks per point cost a quarter of the element).
class SparseHessianSum {
 public:
  SparseHessianSum(const std::array<HermiteBasis, kTorsionGaussPoints>& bases, int points) {
    for (int g = 0; g < kTorsionGaussPoints; ++g) {
      for (int k = 0; k < kHermiteShapes; ++k) {
        d1_(g, k) = g < points ? bases[g].d_ds[k] : 0.0;
        d2_(g, k) = g < points ? bases[g].d2_ds2[k] : 0.0;
      }
    }
  }

  // Point g's share with weight scale (points not added weigh zero).
  void add(int g, const Vec3& p, const Vec3& c, const TwistRateExpansion& e, double scale) {
    p_.col(g) = p;
    c_.col(g) = c;
    pp_.col(g) = unique_outer(p);
    pp_identity_[g] = scale * e.pp_identity;
    pp_outer_[g] = scale * e.pp_outer;
    ap_identity_[g] = scale * e.ap_identity;
    ap_outer_[g] = scale * e.ap_outer;
    over_d_[g] = scale * e.inverse_denominator;
  }

  // tangent += the sum, with the t_1 row chained through a = t_1 / |t_1|.
  void add_to(const UnitVectorChain& chain, ElementMatrix& tangent) const {
    const Vec3& a = chain.unit;
    const Mat3 a_cross = skew(a);
    for (int k = 0; k < kHermiteShapes; ++k) {
      for (int m = 0; m <= k; ++m) {
        const Points c_km = d1_.col(k).array() * d1_.col(m).array();
        const Vec3 cross = p_ * (c_km * ap_outer_).matrix();
        const double axial =
            ((d1_.col(k).array() * d2_.col(m).array() - d2_.col(k).array() * d1_.col(m).array()) *
             over_d_)
                .sum();
        Mat3 block = symmetric_from(pp_ * (c_km * pp_outer_).matrix()) + cross * a.transpose() +
                     a * cross.transpose() + axial * a_cross;
        block.diagonal().array() += (c_km * pp_identity_).sum();
        tangent.block<3, 3>(element_hermite_dof(k), element_hermite_dof(m)) += block;
        if (m != k) {
          tangent.block<3, 3>(element_hermite_dof(m), element_hermite_dof(k)) += block.transpose();
        }
      }
    }
    const int t1 = element_hermite_dof(1);
    for (int m = 0; m < kHermiteShapes; ++m) {
      const Points d1_m = d1_.col(m).array();
      Mat3 unchained =
          symmetric_from(pp_ * (d1_m * ap_outer_).matrix()) +
          skew(c_ * (d1_m * over_d_).matrix() - p_ * (d2_.col(m).array() * over_d_).matrix());
      unchained.diagonal().array() += (d1_m * ap_identity_).sum();
      const Mat3 row = chain.jacobian * unchained;
      tangent.block<3, 3>(t1, element_hermite_dof(m)) += row;
      tangent.block<3, 3>(element_hermite_dof(m), t1) += row.transpose();
    }
  }

 private:
  using Points = Eigen::Array<double, kTorsionGaussPoints, 1>;
  // d_ds and d2_ds2 per point (row) and Hermite coefficient (column).
  Eigen::Matrix<double, kTorsionGaussPoints, kHermiteShapes> d1_, d2_;
  Eigen::Matrix<double, 3, kTorsionGaussPoints> p_ = decltype(p_)::Zero();
  Eigen::Matrix<double, 3, kTorsionGaussPoints> c_ = decltype(c_)::Zero();
  Eigen::Matrix<double, 6, kTorsionGaussPoints> pp_ = decltype(pp_)::Zero();
  Points pp_identity_ = Points::Zero(), pp_outer_ = Points::Zero();
  Points ap_identity_ = Points::Zero(), ap_outer_ = Points::Zero(), over_d_ = Points::Zero();
};

// Lambda_SR(t_hat_1 -> t_hat(s)) must be defined at the point with inputs u = (t_1, r', r'').
// (smallest_rotation_defined of the two unit vectors, without forming them: this runs at every
// Gauss point of every evaluation.)
void require_point_domain(const Vec9& u) {
  const double norms = std::sqrt(u.head<3>().squaredNorm() * u.segment<3>(3).squaredNorm());
  require_domain(norms + u.head<3>().dot(u.segment<3>(3)) > kSmallestRotationMinOnePlusCos * norms,
                 kPointOutsideDomain);
}

// omega_SR at a point from its inputs, after the domain check (with derivatives: twist_rate.h).
double twist_rate(const Vec9& u) {
  require_point_domain(u);
  return smallest_rotation_twist_rate<double>(u.head<3>(), u.segment<3>(3), u.segment<3>(6));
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
  const double alpha_12 = relative_twist_angle_of(q, references);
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
  const UnitVectorChain chain(nodal_tangent(q, 0));
  const double alpha_12 =
      relative_twist_angle_of(q, references, chain, UnitVectorChain(nodal_tangent(q, 1)),
                              &beta_gradient, tangent != nullptr ? &beta_hessian : nullptr);
  const double l = length();
  ElementVector alpha_gradient_over_l = ElementVector::Zero();
  alpha_gradient_over_l.segment<3>(element_hermite_dof(1)) = beta_gradient.head<3>() / l;
  alpha_gradient_over_l.segment<3>(element_hermite_dof(3)) = beta_gradient.tail<3>() / l;
  alpha_gradient_over_l[element_twist_dof(0)] = -1.0 / l;
  alpha_gradient_over_l[element_twist_dof(1)] = 1.0 / l;

  // Pi_T = sum_g w_g GJ/2 kappa_3^2 with kappa_3 = alpha_12 / l + omega(B_g q):
  //   dPi_T = sum w GJ kappa_3 k,  k = dkappa_3 = B^T omega_u + dalpha_12 / l,
  //   d2Pi_T = sum w GJ (k k^T + kappa_3 B^T omega_uu B) + (sum w GJ kappa_3 / l) d2alpha_12.
  // With omega_uu = -(omega_u D_u^T + D_u omega_u^T) / D + S (twist_rate.h) and e = B^T D_u,
  // B^T omega_u = k - dalpha_12 / l turns the dense part of a point into
  //   w GJ [(k - beta e)(k - beta e)^T - beta^2 e e^T] + (w GJ kappa_3 / D)(dalpha e^T + e
  //   dalpha^T)/l
  // with beta = kappa_3 / D: two columns per point of one product V W V^T for the element, and
  // the sparse S summed per element (SparseHessianSum).
  constexpr int kColumns = 2 * kTorsionGaussPoints;
  using ColumnEntries = Eigen::Matrix<double, kColumns, 1>;
  // Stored as rows (one contiguous kColumns-vector per DOF) for the dot products below.
  Eigen::Matrix<double, kColumns, kElementDofs> columns_t =
      Eigen::Matrix<double, kColumns, kElementDofs>::Zero();
  ColumnEntries column_weights = ColumnEntries::Zero();
  ElementVector e_sum = ElementVector::Zero();
  SparseHessianSum sparse(torsion_basis_, torsion_rule_.count);
  Vec3 omega_a_sum = Vec3::Zero();
  double alpha_hessian_factor = 0.0;
  for (int g = 0; g < torsion_rule_.count; ++g) {
    const HermiteBasis& basis = torsion_basis_[g];
    const Vec9 u = point_inputs(q, basis);
    const TwistRateExpansion e =
        smallest_rotation_twist_rate_expansion(chain.unit, u.segment<3>(3), u.segment<3>(6));
    require_domain(e.one_plus_cos > kSmallestRotationMinOnePlusCos, kPointOutsideDomain);
    const double kappa_3 = alpha_12 / l + e.omega;
    const double w = torsion_rule_.weights[g] * 0.5 * l * torsional_stiffness_Nm2_;
    const Vec3 omega_c = e.gradient_x.segment<3>(6);
    const ElementVector k = pull_back(basis, chain.jacobian * e.gradient_x.head<3>(),
                                      e.gradient_x.segment<3>(3), &omega_c) +
                            alpha_gradient_over_l;
    residual += w * kappa_3 * k;
    if (tangent == nullptr) continue;
    // Early in the iteration: add_to() reads these back, and stores still in flight stall it.
    sparse.add(g, u.segment<3>(3), u.segment<3>(6), e, w * kappa_3);
    const ElementVector e_vector = pull_back(basis, chain.jacobian * e.denominator_x.head<3>(),
                                             e.denominator_x.segment<3>(3), nullptr);
    const double beta = kappa_3 * e.inverse_denominator;
    // Both of the point's columns at once: they are adjacent in each DOF's row, and writing them
    // as one pair lets the products below read them back without store-forwarding stalls.
    Eigen::Matrix<double, 2, kElementDofs> pair;
    pair.row(0) = (k - beta * e_vector).transpose();
    pair.row(1) = e_vector.transpose();
    columns_t.middleRows<2>(2 * g) = pair;
    column_weights.segment<2>(2 * g) = Eigen::Vector2d(w, -w * beta * beta);
    e_sum += (w * beta) * e_vector;
    omega_a_sum += (w * kappa_3) * e.gradient_x.head<3>();
    alpha_hessian_factor += w * kappa_3 / l;
  }
  if (tangent == nullptr) return;
  // The sparse sum's 3x3 blocks first: reading entries that the scalar stores below have just
  // written, in 16-byte packets, stalls on store forwarding (measured: 50 ns per element).
  sparse.add_to(chain, *tangent);
  // V W V^T + dalpha e_sum^T + e_sum dalpha^T, symmetric: each lower entry once, mirrored.
  const Eigen::Matrix<double, kColumns, kElementDofs> weighted_t =
      column_weights.asDiagonal() * columns_t;
  for (int j = 0; j < kElementDofs; ++j) {
    for (int i = j; i < kElementDofs; ++i) {
      const double entry = weighted_t.col(i).dot(columns_t.col(j)) +
                           alpha_gradient_over_l[i] * e_sum[j] +
                           e_sum[i] * alpha_gradient_over_l[j];
      (*tangent)(i, j) += entry;
      if (i != j) (*tangent)(j, i) += entry;
    }
  }
  const int t1 = element_hermite_dof(1);
  const int t2 = element_hermite_dof(3);
  tangent->block<3, 3>(t1, t1) += chain.curvature_term(omega_a_sum);
  tangent->block<3, 3>(t1, t1) += alpha_hessian_factor * beta_hessian.block<3, 3>(0, 0);
  tangent->block<3, 3>(t1, t2) += alpha_hessian_factor * beta_hessian.block<3, 3>(0, 3);
  tangent->block<3, 3>(t2, t1) += alpha_hessian_factor * beta_hessian.block<3, 3>(3, 0);
  tangent->block<3, 3>(t2, t2) += alpha_hessian_factor * beta_hessian.block<3, 3>(3, 3);
}

double TorsionElement::relative_twist(const ElementVector& q,
                                      const ElementReferenceTriads& references) const {
  return relative_twist_angle_of(q, references);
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
  if (xi == -1.0) return 0.0;  // the first node itself (every section sample of an element)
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
