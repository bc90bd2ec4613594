#include "beam/twist_rate.h"

#include <Eigen/Geometry>

#include "beam/skew.h"

namespace wiresim {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace

// omega = -N / D with N = a . (p x c) = det[a, p, c] and D = n (n + a . p), p = r', c = r'',
// n = |p|, in x = (a, p, c):
//   N_x = (p x c, c x a, a x p),  N_ap = -[c], N_ac = [p], N_pc = -[a], other N_xy = 0;
//   D_x = (n p, 2p + (a.p) p/n + n a, 0),  D_ap = n I + p p^T/n,
//   D_pp = 2I + (p a^T + a p^T)/n + (a.p)(I/n - p p^T/n^3), other D_xy = 0;
//   omega_x = -N_x/D + N D_x/D^2,
//   omega_xy = -N_xy/D + (N_x D_y^T + D_x N_y^T)/D^2 + N D_xy/D^2 - 2 N D_x D_y^T/D^3.
// The outer products there are -(omega_x D_y^T + D_x omega_y^T)/D, which leaves
// S = -N_xy/D + N D_xy/D^2.
TwistRateExpansion smallest_rotation_twist_rate_expansion(const Vec3& unit_a, const Vec3& r_s,
                                                          const Vec3& r_ss) {
  const Vec3& a = unit_a;
  const Vec3& p = r_s;
  const Vec3& c = r_ss;
  const double n = p.norm();
  const double inv_n = 1.0 / n;
  const double a_p = a.dot(p);
  const double numerator = a.dot(p.cross(c));

  TwistRateExpansion e;
  e.one_plus_cos = 1.0 + a_p * inv_n;
  e.inverse_denominator = inv_n / (n + a_p);
  e.omega = -numerator * e.inverse_denominator;
  const double n_over_d2 = numerator * e.inverse_denominator * e.inverse_denominator;
  e.denominator_x << n * p, (2.0 + a_p * inv_n) * p + n * a, Vec3::Zero();
  TwistRateInputs n_x;
  n_x << p.cross(c), c.cross(a), a.cross(p);
  e.gradient_x = -e.inverse_denominator * n_x + n_over_d2 * e.denominator_x;
  e.ap_identity = n_over_d2 * n;
  e.ap_outer = n_over_d2 * inv_n;
  e.pp_identity = n_over_d2 * (2.0 + a_p * inv_n);
  e.pp_outer = -n_over_d2 * a_p * inv_n * inv_n * inv_n;
  return e;
}

// The expansion with its a-rows and -columns chained to t_1 (omega_t = J omega_a,
// omega_tt = J omega_aa J + curvature_term(omega_a), omega_ty = J omega_ay).
double smallest_rotation_twist_rate_derivatives(const TwistRateInputs& inputs,
                                                TwistRateInputs& gradient,
                                                TwistRateHessian* hessian) {
  const UnitVectorChain chain(inputs.segment<3>(0));
  const Vec3 a = chain.unit;
  const Vec3 p = inputs.segment<3>(3);
  const Vec3 c = inputs.segment<3>(6);
  const TwistRateExpansion e = smallest_rotation_twist_rate_expansion(a, p, c);
  gradient = e.gradient_x;
  gradient.head<3>() = chain.jacobian * e.gradient_x.head<3>();
  if (hessian == nullptr) return e.omega;

  TwistRateHessian h = -e.inverse_denominator * e.gradient_x * e.denominator_x.transpose();
  h += h.transpose().eval();
  const Mat3 pp = p * p.transpose();
  const Mat3 s_ap =
      e.inverse_denominator * skew(c) + e.ap_identity * Mat3::Identity() + e.ap_outer * pp;
  const Mat3 s_ac = -e.inverse_denominator * skew(p);
  const Mat3 s_pp = e.pp_identity * Mat3::Identity() +
                    e.ap_outer * (p * a.transpose() + a * p.transpose()) + e.pp_outer * pp;
  h.block<3, 3>(0, 3) += s_ap;
  h.block<3, 3>(3, 0) += s_ap.transpose();
  h.block<3, 3>(0, 6) += s_ac;
  h.block<3, 3>(6, 0) += s_ac.transpose();
  const Mat3 s_pc = e.inverse_denominator * skew(a);
  h.block<3, 3>(3, 6) += s_pc;
  h.block<3, 3>(6, 3) += s_pc.transpose();
  h.block<3, 3>(3, 3) += s_pp;

  h.block<3, 3>(0, 0) = chain.jacobian * h.block<3, 3>(0, 0) * chain.jacobian +
                        chain.curvature_term(e.gradient_x.head<3>());
  h.block<3, 6>(0, 3) = chain.jacobian * h.block<3, 6>(0, 3);
  h.block<6, 3>(3, 0) = h.block<3, 6>(0, 3).transpose();
  *hessian = h;
  return e.omega;
}

}  // namespace wiresim
