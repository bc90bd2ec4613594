#include "beam/twist_rate.h"

#include <Eigen/Geometry>

#include "beam/skew.h"

namespace wiresim {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace

// omega = -N / D with N = a . (p x c) = det[a, p, c] and D = n (n + a . p), p = r', c = r'',
// n = |p|, differentiated first in x = (a, p, c) and then chained through a = t / |t|:
//   N_x = (p x c, c x a, a x p),  N_ap = -[c], N_ac = [p], N_pc = -[a], other N_xy = 0;
//   D_x = (n p, 2p + (a.p) p/n + n a, 0),  D_ap = n I + p p^T/n,
//   D_pp = 2I + (p a^T + a p^T)/n + (a.p)(I/n - p p^T/n^3), other D_xy = 0;
//   omega_x = -N_x/D + N D_x/D^2,
//   omega_xy = -N_xy/D + (N_x D_y^T + D_x N_y^T)/D^2 + N D_xy/D^2 - 2 N D_x D_y^T/D^3.
// With J = da/dt = (I - a a^T)/|t| (symmetric) and g = omega_a: omega_t = J g and
//   omega_tt = J omega_aa J + (3 (g.a) a a^T - a g^T - g a^T - (g.a) I) / |t|^2,
// the last term being g contracted with the second derivative of the normalisation.
double smallest_rotation_twist_rate_derivatives(const TwistRateInputs& inputs,
                                                TwistRateInputs& gradient,
                                                TwistRateHessian* hessian) {
  const Vec3 t = inputs.segment<3>(0);
  const Vec3 p = inputs.segment<3>(3);
  const Vec3 c = inputs.segment<3>(6);
  const double t_norm = t.norm();
  const Vec3 a = t / t_norm;
  const double n = p.norm();
  const double a_p = a.dot(p);
  const double numerator = a.dot(p.cross(c));
  const double denominator = n * (n + a_p);
  const double omega = -numerator / denominator;

  TwistRateInputs n_x, d_x;
  n_x << p.cross(c), c.cross(a), a.cross(p);
  d_x << n * p, 2.0 * p + (a_p / n) * p + n * a, Vec3::Zero();
  const TwistRateInputs omega_x =
      -n_x / denominator + (numerator / (denominator * denominator)) * d_x;
  const Mat3 jacobian = (Mat3::Identity() - a * a.transpose()) / t_norm;
  gradient = omega_x;
  gradient.head<3>() = jacobian * omega_x.head<3>();
  if (hessian == nullptr) return omega;

  // The dense part (outer products of the first derivatives), then the block-sparse second
  // derivatives of N and D added block by block (N_xx has six non-zero blocks, D_xx three):
  // forming them as dense 9x9 matrices cost a third of the whole torsion element.
  const double d2 = denominator * denominator;
  // (n_x d_x^T + d_x n_x^T) / D^2 - 2 N d_x d_x^T / D^3 = u d_x^T + d_x u^T:
  const TwistRateInputs u = n_x / d2 - (numerator / (d2 * denominator)) * d_x;
  TwistRateHessian h = u * d_x.transpose();
  h += h.transpose().eval();
  // -N_xy / D:
  const double inv_d = 1.0 / denominator;
  const Mat3 n_ap = inv_d * skew(c);
  const Mat3 n_ac = -inv_d * skew(p);
  const Mat3 n_pc = inv_d * skew(a);
  const double dd = numerator / d2;
  const Mat3 pp = p * p.transpose();
  const Mat3 d_ap = dd * (n * Mat3::Identity() + pp / n);
  const Mat3 d_pp = dd * (2.0 * Mat3::Identity() + (p * a.transpose() + a * p.transpose()) / n +
                          a_p * (Mat3::Identity() / n - pp / (n * n * n)));
  h.block<3, 3>(0, 3) += n_ap + d_ap;
  h.block<3, 3>(3, 0) += n_ap.transpose() + d_ap;
  h.block<3, 3>(0, 6) += n_ac;
  h.block<3, 3>(6, 0) += n_ac.transpose();
  h.block<3, 3>(3, 6) += n_pc;
  h.block<3, 3>(6, 3) += n_pc.transpose();
  h.block<3, 3>(3, 3) += d_pp;

  // Chain the a-rows and columns to t.
  const Vec3 g = omega_x.head<3>();
  const double g_a = g.dot(a);
  const Mat3 normalisation = (3.0 * g_a * a * a.transpose() - a * g.transpose() -
                              g * a.transpose() - g_a * Mat3::Identity()) /
                             (t_norm * t_norm);
  h.block<3, 3>(0, 0) = jacobian * h.block<3, 3>(0, 0) * jacobian + normalisation;
  h.block<3, 6>(0, 3) = jacobian * h.block<3, 6>(0, 3);
  h.block<6, 3>(3, 0) = h.block<3, 6>(0, 3).transpose();
  *hessian = h;
  return omega;
}

}  // namespace wiresim
