#include "beam/untwisted_angle.h"

#include <Eigen/Geometry>

#include "beam/skew.h"
#include "beam/unit_vector_chain.h"

namespace wiresim {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// f(u, v) = (u x v) / (1 + u.v) and its Jacobians with respect to u and v.
struct SpinTerm {
  Vec3 value;
  Mat3 d_du, d_dv;
};

SpinTerm spin_term(const Vec3& u, const Vec3& v) {
  const double inv = 1.0 / (1.0 + u.dot(v));
  const Vec3 f = inv * u.cross(v);
  return {f, -inv * skew(v) - inv * f * v.transpose(), inv * skew(u) - inv * f * u.transpose()};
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
  const Vec3 t_1 = tangents.head<3>();
  const Vec3 t_2 = tangents.tail<3>();
  const double beta = untwisted_relative_angle<double>(t_1, t_2, reference_1, reference_2);
  const UnitVectorChain chain_1(t_1), chain_2(t_2);
  const Vec3& a_1 = chain_1.unit;
  const Vec3& a_2 = chain_2.unit;
  const SpinTerm node_1 = spin_term(reference_1.tangent_W, a_1);
  const SpinTerm node_2 = spin_term(reference_2.tangent_W, a_2);
  const SpinTerm transport = spin_term(a_1, a_2);
  const Vec3 g_1 = node_1.value + transport.value;
  const Vec3 g_2 = -node_2.value + transport.value;
  const Mat3& j_1 = chain_1.jacobian;
  const Mat3& j_2 = chain_2.jacobian;
  gradient << j_1 * g_1, j_2 * g_2;
  if (hessian == nullptr) return beta;

  const Mat3 g_11 = node_1.d_dv + transport.d_du;
  const Mat3 g_12 = transport.d_dv;
  const Mat3 g_21 = transport.d_du;
  const Mat3 g_22 = -node_2.d_dv + transport.d_dv;
  TangentPairHessian h;
  h.block<3, 3>(0, 0) = j_1 * g_11 * j_1 + chain_1.curvature_term(g_1);
  h.block<3, 3>(0, 3) = j_1 * g_12 * j_2;
  h.block<3, 3>(3, 0) = j_2 * g_21 * j_1;
  h.block<3, 3>(3, 3) = j_2 * g_22 * j_2 + chain_2.curvature_term(g_2);
  // Symmetric up to round-off when the formulas are right (the test checks against AutoDiff).
  *hessian = 0.5 * (h + h.transpose());
  return beta;
}

}  // namespace wiresim
