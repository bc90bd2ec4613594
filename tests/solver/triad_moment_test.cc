// The triad moment law (solver/triad_moment.h): its angle, spatial moment and derivatives.
#include "solver/triad_moment.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "beam/smallest_rotation.h"

namespace wiresim {
namespace {

const Eigen::Vector3d kAxis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();

// psi is the angle of a turn about the axis, 0 for a turn about a normal to it, and the twist
// part of a swing-twist product; -pi < psi <= pi.
TEST(TriadMoment, AngleOfTurnsAboutAndNormalToTheAxis) {
  for (const double angle : {-3.0, -1.0, 0.0, 0.4, 2.5, 3.1}) {
    EXPECT_NEAR(twist_angle_about<double>(rotation_about(kAxis, angle), kAxis), angle, 1e-13);
    const Eigen::Vector3d normal = kAxis.unitOrthogonal();
    EXPECT_NEAR(twist_angle_about<double>(rotation_about(normal, angle), kAxis), 0.0, 1e-13);
    // Swing (about a normal) times twist (about the axis), either order.
    const Eigen::Matrix3d swing = rotation_about(normal, 0.7), twist = rotation_about(kAxis, angle);
    EXPECT_NEAR(twist_angle_about<double>(swing * twist, kAxis), angle, 1e-13);
    EXPECT_NEAR(twist_angle_about<double>(twist * swing, kAxis), angle, 1e-13);
  }
}

// The spatial moment per unit |M| is the axis at the start triad and after turns about the axis;
// elsewhere it is the closed form (w^2 m + w v x m + (v.m) v) / (w^2 + (v.m)^2).
TEST(TriadMoment, SpatialMoment) {
  const Eigen::Matrix3d start = rotation_about(Eigen::Vector3d(1, 2, 3).normalized(), 0.9);
  EXPECT_LT((triad_moment_direction(start, start, kAxis) - kAxis).norm(), 1e-14);
  EXPECT_LT(
      (triad_moment_direction(rotation_about(kAxis, 2.0) * start, start, kAxis) - kAxis).norm(),
      1e-14);
  const Eigen::Matrix3d rotation = rotation_about(Eigen::Vector3d(-1, 0.4, 2).normalized(), 1.7);
  const Eigen::Quaterniond q(rotation);
  const double w = q.w();
  const Eigen::Vector3d v = q.vec();
  const double vm = v.dot(kAxis);
  const Eigen::Vector3d expected =
      (w * w * kAxis + w * v.cross(kAxis) + vm * v) / (w * w + vm * vm);
  EXPECT_LT((triad_moment_direction(rotation * start, start, kAxis) - expected).norm(), 1e-13);
}

// Gradient and Hessian with respect to (t, alpha) by central differences.
TEST(TriadMoment, DerivativesMatchFiniteDifferences) {
  const ReferenceTriad reference{Eigen::Vector3d(1, 0.2, -0.1).normalized(),
                                 Eigen::Vector3d(0.2, -1, 0).normalized()};
  ReferenceTriad orthogonal = reference;
  orthogonal.director_W -= orthogonal.director_W.dot(reference.tangent_W) * reference.tangent_W;
  orthogonal.director_W.normalize();
  const Eigen::Matrix3d start = rotation_about(Eigen::Vector3d(0, 1, 1).normalized(), 0.3);
  Eigen::Vector4d x(0.9, 0.5, -0.3, 0.8);
  const TriadMomentAngle a = triad_moment_angle(x.head<3>(), x[3], orthogonal, start, kAxis, true);
  const double h = 1e-6;
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector4d xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const TriadMomentAngle p =
        triad_moment_angle(xp.head<3>(), xp[3], orthogonal, start, kAxis, false);
    const TriadMomentAngle m =
        triad_moment_angle(xm.head<3>(), xm[3], orthogonal, start, kAxis, false);
    EXPECT_NEAR(a.gradient[i], (p.psi - m.psi) / (2 * h), 1e-8) << i;
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(a.hessian(i, j), (p.gradient[j] - m.gradient[j]) / (2 * h), 1e-7) << i << j;
    }
  }
  // The twist turns the triad about t_hat: d psi / d alpha = law moment . t_hat.
  const Eigen::Matrix3d triad = nodal_triad_of<double>(x.head<3>(), x[3], orthogonal);
  EXPECT_NEAR(a.gradient[3], triad_moment_direction(triad, start, kAxis).dot(triad.col(0)), 1e-12);
}

TEST(TriadMoment, Unwrapping) {
  EXPECT_NEAR(unwrapped_near(-3.0, 3.0), 2.0 * std::numbers::pi - 3.0, 1e-15);
  EXPECT_NEAR(unwrapped_near(0.5, 4.0 * std::numbers::pi), 4.0 * std::numbers::pi + 0.5, 1e-14);
  EXPECT_EQ(unwrapped_near(0.5, 0.4), 0.5);
}

}  // namespace
}  // namespace wiresim
