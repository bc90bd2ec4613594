#include "solver/sliding.h"

#include <algorithm>

#include "beam/hermite.h"
#include "solver/constraints.h"

namespace wiresim {
namespace {

using RowsByDofs = Eigen::Matrix<double, kMaxSlidingRows, kElementDofs>;

// Third derivatives d3/ds3 of the Hermite shapes of beam/hermite.h (constant on the element).
std::array<double, kHermiteShapes> hermite_third_derivatives(double length_m) {
  const double ds = 2.0 / length_m;
  const double ds3 = ds * ds * ds;
  const double half = 0.5 * length_m;
  return {1.5 * ds3, half * 1.5 * ds3, -1.5 * ds3, half * 1.5 * ds3};
}

// Rows of a matrix whose row i is d(row_i . r^(n)) / dq for the shapes' n-th derivative
// `shape`: the position rows take the world axes, the direction rows the guide's normals.
void fill_rows(const std::array<double, kHermiteShapes>& position_shape,
               const std::array<double, kHermiteShapes>& direction_shape, const Mat3& basis,
               int rows, RowsByDofs& out) {
  out.setZero();
  for (int k = 0; k < kHermiteShapes; ++k) {
    const int first = element_hermite_dof(k);
    for (int i = 0; i < 3; ++i) out(i, first + i) = position_shape[k];
    for (int j = 0; j + 3 < rows; ++j) {
      out.block<1, 3>(3 + j, first) = direction_shape[k] * basis.col(1 + j).transpose();
    }
  }
}

}  // namespace

int sliding_element(const CableModel& model, double s_m) {
  const std::vector<double>& node_s = model.node_arc_lengths();
  const auto above = std::upper_bound(node_s.begin(), node_s.end(), s_m);
  const int e = static_cast<int>(above - node_s.begin()) - 1;
  return std::clamp(e, 0, model.elements() - 1);
}

SlidingVector sliding_penalty(const CableModel& model, int element) {
  const double h = model.element_length(element);
  SlidingVector p;
  p.head<3>().setConstant(model.section().axial_stiffness_N / h);
  p.tail<2>().setConstant(model.section().bending_stiffness_Nm2 / h);
  return p;
}

SlidingTerms sliding_terms(const CableModel& model, const Eigen::VectorXd& u,
                           const SlidingConstraint& c, const SlidingUnknowns& x) {
  SlidingTerms t;
  t.rows = c.rows();
  t.element = sliding_element(model, x.s_m);
  const double l = model.element_length(t.element);
  t.xi = 2.0 * (x.s_m - model.node_s(t.element)) / l - 1.0;
  const HermiteBasis b = hermite_basis(t.xi, l);
  const std::array<double, kHermiteShapes> d3 = hermite_third_derivatives(l);
  const ElementVector q = CableModel::element_dofs(u, t.element);
  const Mat3 basis = c.holds_direction ? basis_from_direction(c.axis_W) : Mat3::Identity();

  Vec3 r = Vec3::Zero();
  Vec3 r1 = Vec3::Zero();
  Vec3 r2 = Vec3::Zero();
  Vec3 r3 = Vec3::Zero();
  for (int k = 0; k < kHermiteShapes; ++k) {
    const Vec3 qk = q.segment<3>(element_hermite_dof(k));
    r += b.value[k] * qk;
    r1 += b.d_ds[k] * qk;
    r2 += b.d2_ds2[k] * qk;
    r3 += d3[k] * qk;
  }
  t.point_W = r;
  t.tangent_W = r1;

  const int m = t.rows;
  SlidingVector dg = SlidingVector::Zero();   // dg/dsigma
  SlidingVector d2g = SlidingVector::Zero();  // d2g/dsigma2
  t.g.head<3>() = r - c.p_W;
  dg.head<3>() = r1;
  d2g.head<3>() = r2;
  for (int j = 0; j + 3 < m; ++j) {
    const Vec3 n = basis.col(1 + j);
    t.g[3 + j] = n.dot(r1);
    dg[3 + j] = n.dot(r2);
    d2g[3 + j] = n.dot(r3);
  }
  // Rows past rows() stay zero throughout (fixed sizes, no dynamic blocks in the hot path).
  SlidingVector penalty = sliding_penalty(model, t.element);
  for (int i = m; i < kMaxSlidingRows; ++i) penalty[i] = 0.0;
  SlidingVector lambda = x.multiplier;
  for (int i = m; i < kMaxSlidingRows; ++i) lambda[i] = 0.0;
  const SlidingVector mu = lambda + penalty.cwiseProduct(t.g);
  t.multiplier_effective = mu;

  RowsByDofs g_q;        // dg/dq
  RowsByDofs g_sigma_q;  // d2g/(dsigma dq)
  fill_rows(b.value, b.d_ds, basis, m, g_q);
  fill_rows(b.d_ds, b.d2_ds2, basis, m, g_sigma_q);
  const auto P = penalty.asDiagonal();
  t.residual_u.noalias() = g_q.transpose() * mu;
  t.tangent_uu.noalias() = g_q.transpose() * P * g_q;
  // The curvature terms take lambda, not mu: see the header (the P rows are a row operation on
  // the Newton system of Pi + lambda . g, not a penalty).
  t.tangent_u_sigma.noalias() =
      g_sigma_q.transpose() * lambda + g_q.transpose() * penalty.cwiseProduct(dg);
  t.tangent_u_lambda = g_q.transpose();
  t.residual_sigma = mu.dot(dg) + c.pull_force(x.s_m);
  t.tangent_sigma_sigma = lambda.dot(d2g) + dg.dot(penalty.cwiseProduct(dg)) + c.spring_rate_N_m;
  t.tangent_sigma_lambda = dg;
  return t;
}

}  // namespace wiresim
