#include "beam/material_triad.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "beam/random_vectors.h"
#include "beam/smallest_rotation.h"

namespace wiresim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

TEST(SmallestRotation, MapsFromOntoToAndIsARotation) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector3d a = random_unit(rng);
    const Vector3d b = random_unit(rng);
    if (!smallest_rotation_defined(a, b)) continue;
    const Matrix3d r = smallest_rotation(a, b);
    EXPECT_LT((r * a - b).norm(), 1e-14);
    EXPECT_LT((r.transpose() * r - Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
    // It turns nothing about a x b (the rotation axis) ...
    const Vector3d axis = a.cross(b);
    EXPECT_LT((r * axis - axis).norm(), 1e-14);
    // ... and apply_smallest_rotation is the same map.
    const Vector3d v = random_unit(rng);
    EXPECT_LT((apply_smallest_rotation<double>(a, b, v) - r * v).norm(), 1e-14);
  }
  const Vector3d a = random_unit(rng);
  EXPECT_LT((smallest_rotation(a, a) - Matrix3d::Identity()).norm(), 1e-15);
}

// Antiparallel directions are outside the domain: an error, never a NaN matrix.
TEST(SmallestRotation, AntiparallelDirectionsAreReported) {
  const Vector3d a = Vector3d(1.0, -2.0, 0.5).normalized();
  EXPECT_FALSE(smallest_rotation_defined(a, -a));
  EXPECT_THROW(static_cast<void>(smallest_rotation(a, -a)), std::domain_error);
  // Just inside the domain the result is still a finite rotation.
  const Vector3d nearly = -(a + 1e-3 * Vector3d(2.0, 1.0, 0.0).normalized()).normalized();
  ASSERT_TRUE(smallest_rotation_defined(a, nearly));
  const Matrix3d r = smallest_rotation(a, nearly);
  EXPECT_TRUE(r.allFinite());
  EXPECT_LT((r * a - nearly).norm(), 1e-9);
}

// Rotating the reference triad onto t_hat = t_ref (any length of t) is the identity, so the
// triad is the reference rolled by exactly alpha about the tangent.
TEST(NodalTriad, TwistIsTheRollAboutAnUnchangedTangent) {
  std::mt19937 rng(11);
  for (const double alpha : {0.7, -2.9, 3.1, 0.0}) {
    const Vector3d t_ref = random_unit(rng);
    const ReferenceTriad reference{t_ref, random_normal_to(rng, t_ref)};
    const Matrix3d triad = nodal_triad(2.5 * t_ref, alpha, reference);
    // Exact up to the round-off of building and measuring the rotation (a few ulp).
    EXPECT_NEAR(roll_angle(triad, reference), alpha, 1e-15) << "alpha " << alpha;
    const Vector3d expected_director = std::cos(alpha) * reference.director_W +
                                       std::sin(alpha) * t_ref.cross(reference.director_W);
    EXPECT_LT((triad.col(1) - expected_director).norm(), 4e-15);
    EXPECT_LT((triad.col(0) - t_ref).norm(), 1e-15);
  }
  const Vector3d t_ref = random_unit(rng);
  const ReferenceTriad reference{t_ref, random_normal_to(rng, t_ref)};
  EXPECT_THROW(static_cast<void>(nodal_triad(-t_ref, 0.0, reference)), std::domain_error);
}

// For a turned tangent, roll_angle inverts nodal_triad; relative_twist_angle composes.
TEST(NodalTriad, RollAngleInvertsTheTwistForATurnedTangent) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Vector3d t_ref = random_unit(rng);
    const ReferenceTriad reference{t_ref, random_normal_to(rng, t_ref)};
    const Vector3d tangent = 1.3 * (t_ref + 0.8 * random_unit(rng));
    const double alpha = -3.0 + 0.6 * trial;
    const Matrix3d triad = nodal_triad(tangent, alpha, reference);
    EXPECT_LT((triad.transpose() * triad - Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_LT((triad.col(0) - tangent.normalized()).norm(), 1e-15);
    EXPECT_NEAR(roll_angle(triad, reference), alpha, 1e-14);
  }
}

// omega_SR (closed form) against the SR frame differentiated numerically along a curved, stretched
// centreline: d2(s) = Lambda_SR(a -> t_hat(s)) d, d3 = t_hat x d2, omega = d3 . d2'.
TEST(SmallestRotationTwistRate, MatchesTheNumericalTwistOfTheTransportedFrame) {
  std::mt19937 rng(21);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector3d a = random_unit(rng);
    const Vector3d c0 = 1.2 * (a + 0.7 * random_unit(rng));  // r'(0)
    const Vector3d c1 = 1.5 * random_unit(rng);              // r''(0)
    const Vector3d c2 = 0.8 * random_unit(rng);
    const auto d_ds = [&](double s) -> Vector3d { return c0 + s * c1 + s * s * c2; };
    const auto d2_ds2 = [&](double s) -> Vector3d { return c1 + 2.0 * s * c2; };
    const Vector3d director = random_normal_to(rng, a);
    const auto d2 = [&](double s) -> Vector3d {
      return smallest_rotation(a, d_ds(s).normalized()) * director;
    };
    const double s = 0.3, h = 1e-5;
    const Vector3d d3 = d_ds(s).normalized().cross(d2(s));
    const double numerical = d3.dot(d2(s + h) - d2(s - h)) / (2.0 * h);
    const double closed = smallest_rotation_twist_rate<double>(2.7 * a, d_ds(s), d2_ds2(s));
    ASSERT_TRUE(smallest_rotation_defined(a, d_ds(s).normalized()));
    EXPECT_NEAR(closed, numerical, 1e-8 * (1.0 + std::abs(numerical))) << "trial " << trial;
    worst = std::max(worst, std::abs(closed - numerical) / (1.0 + std::abs(numerical)));
  }
  std::printf("[ measured ] omega_SR vs finite-difference SR frame: worst error %.2e\n", worst);
}

}  // namespace
}  // namespace wiresim
