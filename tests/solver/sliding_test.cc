// Sliding attachments (solver/sliding.h): the terms against finite differences of the
// Lagrangian. Through Newton they are checked by the verification cases s2 and s3
// (tests/verify/sliding_cases_test.cc) and through the run by tests/sim/sliding_run_test.cc.
#include "solver/sliding.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "beam/dof_layout.h"

namespace wiresim {
namespace {

const Section kSection = Section::from_stiffness(2e3, 0.7, 0.01);

// A bent, stretched and twisted state of a 5-element cable of length 1.2.
Eigen::VectorXd bent_state(const CableModel& model) {
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  for (int i = 0; i < model.nodes(); ++i) {
    const double s = model.node_s(i);
    u.segment<3>(position_dof(i)) += Vec3(0.03 * s * s, 0.2 * std::sin(2.0 * s), 0.05 * s);
    u.segment<3>(tangent_dof(i)) += Vec3(0.06 * s, 0.4 * std::cos(2.0 * s), 0.05 + 0.01 * i);
  }
  return u;
}

// L = lambda . g + 1/2 g . P g + V(sigma), from the terms' own constraint value.
double lagrangian(const CableModel& model, const Eigen::VectorXd& u, const SlidingConstraint& c,
                  const SlidingUnknowns& x) {
  const SlidingTerms t = sliding_terms(model, u, c, x);
  const SlidingVector p = sliding_penalty(model, t.element);
  double l = c.pull_N * x.s_m + 0.5 * c.spring_rate_N_m * std::pow(x.s_m - c.s_pull0_m, 2);
  for (int i = 0; i < t.rows; ++i) l += x.multiplier[i] * t.g[i] + 0.5 * p[i] * t.g[i] * t.g[i];
  return l;
}

struct FdCase {
  bool guide;
  double s_m;
};

class SlidingTermsTest : public ::testing::TestWithParam<FdCase> {};

TEST_P(SlidingTermsTest, ResidualAndTangentAreDerivativesOfTheLagrangian) {
  const CableModel model(kSection, 1.2, 5);
  const Eigen::VectorXd u = bent_state(model);
  SlidingConstraint c;
  c.holds_direction = GetParam().guide;
  c.p_W = Vec3(0.4, 0.1, -0.05);
  c.axis_W = Vec3(1.0, 0.3, -0.2).normalized();
  c.s_min_m = 0.0;
  c.s_max_m = 1.2;
  c.pull_N = 0.7;
  c.spring_rate_N_m = 3.0;
  c.s_pull0_m = 0.5;
  SlidingUnknowns x;
  x.s_m = GetParam().s_m;
  x.multiplier << 0.3, -1.1, 0.4, 0.05, -0.02;
  // On the constraint (g = 0), where the Newton system's P rows (solver/sliding.h) make the
  // tangent the Hessian of L + g . P g / 2.
  const SlidingTerms on = sliding_terms(model, u, c, x);
  c.p_W = on.point_W;
  c.axis_W = on.tangent_W.normalized();
  const SlidingTerms t = sliding_terms(model, u, c, x);
  ASSERT_LT(t.g.norm(), 1e-15);
  const int e0 = element_first_dof(t.element);
  const double h = 1e-6;

  // dL/dq, dL/dsigma, dL/dlambda = g.
  double worst = 0.0;
  for (int i = 0; i < kElementDofs; ++i) {
    Eigen::VectorXd up = u, um = u;
    up[e0 + i] += h;
    um[e0 + i] -= h;
    const double fd = (lagrangian(model, up, c, x) - lagrangian(model, um, c, x)) / (2 * h);
    worst = std::max(worst, std::abs(fd - t.residual_u[i]) / (1.0 + std::abs(fd)));
  }
  SlidingUnknowns xp = x, xm = x;
  xp.s_m += h;
  xm.s_m -= h;
  const double fd_sigma = (lagrangian(model, u, c, xp) - lagrangian(model, u, c, xm)) / (2 * h);
  worst = std::max(worst, std::abs(fd_sigma - t.residual_sigma) / (1.0 + std::abs(fd_sigma)));
  EXPECT_LT(worst, 1e-6);

  // Tangent: derivatives of the residuals.
  double worst_tangent = 0.0;
  for (int j = 0; j < kElementDofs; ++j) {
    Eigen::VectorXd up = u, um = u;
    up[e0 + j] += h;
    um[e0 + j] -= h;
    const SlidingTerms tp = sliding_terms(model, up, c, x);
    const SlidingTerms tm = sliding_terms(model, um, c, x);
    const ElementVector fd = (tp.residual_u - tm.residual_u) / (2 * h);
    worst_tangent = std::max(worst_tangent, (fd - t.tangent_uu.col(j)).cwiseAbs().maxCoeff() /
                                                (1.0 + fd.cwiseAbs().maxCoeff()));
    const double fd_us = (tp.residual_sigma - tm.residual_sigma) / (2 * h);
    worst_tangent =
        std::max(worst_tangent, std::abs(fd_us - t.tangent_u_sigma[j]) / (1.0 + std::abs(fd_us)));
    for (int i = 0; i < t.rows; ++i) {
      const double fd_g = (tp.g[i] - tm.g[i]) / (2 * h);
      worst_tangent = std::max(worst_tangent, std::abs(fd_g - t.tangent_u_lambda(j, i)));
    }
  }
  const SlidingTerms tp = sliding_terms(model, u, c, xp);
  const SlidingTerms tm = sliding_terms(model, u, c, xm);
  const double fd_ss = (tp.residual_sigma - tm.residual_sigma) / (2 * h);
  worst_tangent =
      std::max(worst_tangent, std::abs(fd_ss - t.tangent_sigma_sigma) / (1.0 + std::abs(fd_ss)));
  const ElementVector fd_su = (tp.residual_u - tm.residual_u) / (2 * h);
  worst_tangent = std::max(worst_tangent, (fd_su - t.tangent_u_sigma).cwiseAbs().maxCoeff() /
                                              (1.0 + fd_su.cwiseAbs().maxCoeff()));
  for (int i = 0; i < t.rows; ++i) {
    const double fd_g = (tp.g[i] - tm.g[i]) / (2 * h);
    worst_tangent = std::max(worst_tangent, std::abs(fd_g - t.tangent_sigma_lambda[i]));
    SlidingUnknowns xl = x, xk = x;
    xl.multiplier[i] += h;
    xk.multiplier[i] -= h;
    const double fd_sl = (sliding_terms(model, u, c, xl).residual_sigma -
                          sliding_terms(model, u, c, xk).residual_sigma) /
                         (2 * h);
    worst_tangent = std::max(worst_tangent, std::abs(fd_sl - t.tangent_sigma_lambda[i]));
  }
  EXPECT_LT(worst_tangent, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(RingAndGuide, SlidingTermsTest,
                         ::testing::Values(FdCase{false, 0.37}, FdCase{true, 0.37},
                                           FdCase{true, 0.961}, FdCase{false, 0.05}));

}  // namespace
}  // namespace wiresim
