#include "beam/untwisted_angle.h"

#include <Eigen/Geometry>

#include "beam/skew.h"
#include "beam/unit_vector_chain.h"

namespace wiresim {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// f(u, v) = (u x v) / (1 + u.v) with its factor 1 / (1 + u.v). Its Jacobians,
//   df/du = -([v]x + f v^T) / (1 + u.v),   df/dv = ([u]x - f u^T) / (1 + u.v),
// enter the Hessian below only projected and symmetrised, which leaves rank-two terms.
struct SpinTerm {
  Vec3 value;
  double inverse;
};

SpinTerm spin_term(const Vec3& u, const Vec3& v) {
  const double inverse = 1.0 / (1.0 + u.dot(v));
  return {inverse * u.cross(v), inverse};
}

// x y^T + y x^T.
Mat3 symmetric_outer(const Vec3& x, const Vec3& y) {
  return x * y.transpose() + y * x.transpose();
}

}  // namespace

// Variation. The twist (spin about the tangent) of the untwisted nodal triad
// Lambda_SR(r_i -> a_i) Lambda_ref_i under a variation of the unit tangent a_i is
// -(r_i x a_i) . da_i / (1 + r_i . a_i) (the omega_SR of material_triad.h). Transporting node 1's
// triad by Lambda_SR(a_1 -> a_2) adds the twist -(a_1 x a_2) . (da_1 + da_2) / (1 + a_1 . a_2)
// (varying the target as above; varying the source by Lambda_SR(a -> b) = Lambda_SR(b -> a)^T).
// beta, the angle from the transported triad to node 2's, changes by node 2's twist minus the
// transported one:
//   d beta = g_1 . da_1 + g_2 . da_2,
//   g_1 = f(r_1, a_1) + f(a_1, a_2),   g_2 = -f(r_2, a_2) + f(a_1, a_2),
// f(u, v) = (u x v)/(1 + u.v). Chained through a_i = t_i/|t_i| (J_i = (I - a_i a_i^T)/|t_i|):
// d beta/dt_i = J_i g_i and d2 beta/dt_i dt_j = J_i (dg_i/da_j) J_j (+ the normalisation curvature
// on the diagonal blocks). g is only meaningful for da tangent to the sphere, which J ensures.
double untwisted_relative_angle_derivatives(const TangentPair& tangents,
                                            const ReferenceTriad& reference_1,
                                            const ReferenceTriad& reference_2,
                                            TangentPair& gradient, TangentPairHessian* hessian) {
  return untwisted_relative_angle_derivatives(UnitVectorChain(tangents.head<3>()),
                                              UnitVectorChain(tangents.tail<3>()), reference_1,
                                              reference_2, gradient, hessian);
}

double untwisted_relative_angle_derivatives(const UnitVectorChain& chain_1,
                                            const UnitVectorChain& chain_2,
                                            const ReferenceTriad& reference_1,
                                            const ReferenceTriad& reference_2,
                                            TangentPair& gradient, TangentPairHessian* hessian) {
  const Vec3& a_1 = chain_1.unit;
  const Vec3& a_2 = chain_2.unit;
  const double beta = untwisted_relative_angle_of_units<double>(a_1, a_2, reference_1, reference_2);
  const SpinTerm node_1 = spin_term(reference_1.tangent_W, a_1);
  const SpinTerm node_2 = spin_term(reference_2.tangent_W, a_2);
  const SpinTerm transport = spin_term(a_1, a_2);
  const Vec3 g_1 = node_1.value + transport.value;
  const Vec3 g_2 = -node_2.value + transport.value;
  const Mat3& j_1 = chain_1.jacobian;
  const Mat3& j_2 = chain_2.jacobian;
  gradient << j_1 * g_1, j_2 * g_2;
  if (hessian == nullptr) return beta;

  // dg_i/da_j (G_ij), symmetrised: the Hessian is symmetric up to round-off when the formulas
  // are right (the test checks against AutoDiff), and with J_i symmetric,
  // (J_i G_ij J_j + (J_j G_ji J_i)^T) / 2 = J_i (G_ij + G_ji^T) / 2 J_j. The skew parts of the
  // spin terms' Jacobians cancel on the diagonal blocks; with f_1 = f(r_1, a_1), f_2 = f(r_2,
  // a_2), f_t = f(a_1, a_2) and their factors i_1, i_2, i_t:
  //   (G_11 + G_11^T)/2 = -i_1 (f_1 r_1^T + r_1 f_1^T)/2 - i_t (f_t a_2^T + a_2 f_t^T)/2,
  //   (G_22 + G_22^T)/2 = i_2 (f_2 r_2^T + r_2 f_2^T)/2 - i_t (f_t a_1^T + a_1 f_t^T)/2,
  //   (G_12 + G_21^T)/2 = i_t ([a_1 + a_2]x - f_t a_1^T - a_2 f_t^T)/2,
  // and J_1 [a_1 + a_2]x J_2 = ([a_1 + a_2]x - a_1 c^T - c a_2^T) / (|t_1| |t_2|), c = a_1 x a_2
  // (J_i a_i = 0).
  const Vec3 j1_f1 = j_1 * node_1.value, j1_r1 = j_1 * reference_1.tangent_W;
  const Vec3 j2_f2 = j_2 * node_2.value, j2_r2 = j_2 * reference_2.tangent_W;
  const Vec3 j1_ft = j_1 * transport.value, j2_ft = j_2 * transport.value;
  const Vec3 j1_a2 = j_1 * a_2, j2_a1 = j_2 * a_1;
  const double i_1 = node_1.inverse, i_2 = node_2.inverse, i_t = transport.inverse;
  TangentPairHessian& h = *hessian;
  h.block<3, 3>(0, 0) = -0.5 * i_1 * symmetric_outer(j1_f1, j1_r1) -
                        0.5 * i_t * symmetric_outer(j1_ft, j1_a2) + chain_1.curvature_term(g_1);
  h.block<3, 3>(3, 3) = 0.5 * i_2 * symmetric_outer(j2_f2, j2_r2) -
                        0.5 * i_t * symmetric_outer(j2_ft, j2_a1) + chain_2.curvature_term(g_2);
  const Vec3 c = a_1.cross(a_2);
  const Mat3 projected_skew = (skew(a_1 + a_2) - a_1 * c.transpose() - c * a_2.transpose()) *
                              (chain_1.inverse_norm * chain_2.inverse_norm);
  const Mat3 off_diagonal =
      0.5 * i_t * (projected_skew - j1_ft * j2_a1.transpose() - j1_a2 * j2_ft.transpose());
  h.block<3, 3>(0, 3) = off_diagonal;
  h.block<3, 3>(3, 0) = off_diagonal.transpose();
  return beta;
}

}  // namespace wiresim
