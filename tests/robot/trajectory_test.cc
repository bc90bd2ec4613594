// Trajectory interpolation against closed-form cubics and the default KR 120 job.
#include "robot/trajectory.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "robot_tables.h"

namespace wiresim {
namespace {

using test::deg;

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

Trajectory two_point_stop() {
  return Trajectory({{1.0, vec({0.0, 1.0})}, {3.0, vec({2.0, -1.0})}}, Interpolation::kStop);
}

TEST(TrajectoryStop, MatchesSmoothstepCubic) {
  // Zero end velocities make each segment q0 + dq (3 s^2 - 2 s^3), s = (t - t0)/h, with
  // qdot = 6 dq / h (s - s^2): at s = 1/2 the midpoint value, at s = 1/4 the value 5/32 dq.
  const Trajectory traj = two_point_stop();
  EXPECT_TRUE(traj.position(2.0).isApprox(vec({1.0, 0.0})));
  EXPECT_NEAR(traj.position(1.5)[0], 2.0 * 5.0 / 32.0, 1e-15);
  EXPECT_NEAR(traj.position(1.5)[1], 1.0 - 2.0 * 5.0 / 32.0, 1e-15);
  EXPECT_NEAR(traj.velocity(1.5)[0], 6.0 * 2.0 / 2.0 * (0.25 - 0.0625), 1e-15);
  EXPECT_NEAR(traj.velocity(1.0).norm(), 0.0, 1e-15);
  EXPECT_NEAR(traj.velocity(3.0).norm(), 0.0, 1e-15);
}

TEST(TrajectoryStop, ZeroVelocityAtInteriorWaypointsAndPeakIsOnePointFiveSlope) {
  const Trajectory traj({{0.0, vec({0.0})}, {2.0, vec({1.0})}, {2.5, vec({-1.0})}},
                        Interpolation::kStop);
  EXPECT_NEAR(traj.velocity(2.0)[0], 0.0, 1e-15);
  EXPECT_NEAR(traj.velocity(2.0 - 1e-12)[0], 0.0, 1e-10);
  EXPECT_NEAR(traj.velocity(2.0 + 1e-12)[0], 0.0, 1e-10);
  // Peak |qdot| = 1.5 |dq| / dt (docs/robots.md 1.6), at mid-segment.
  EXPECT_NEAR(traj.peak_speed(0.0, 2.0)[0], 1.5 * 1.0 / 2.0, 1e-14);
  EXPECT_NEAR(traj.peak_speed(2.0, 2.5)[0], 1.5 * 2.0 / 0.5, 1e-14);
  EXPECT_NEAR(traj.peak_speed(-10.0, 10.0)[0], 6.0, 1e-14);
  // Only part of the first segment: the peak is at the interval's right end, s = 1/4.
  EXPECT_NEAR(traj.peak_speed(0.0, 0.5)[0], 6.0 * 1.0 / 2.0 * (0.25 - 0.0625), 1e-14);
  const std::vector<LimitViolation> v = traj.check_speed_limits(vec({2.0}));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, LimitViolation::Kind::kSpeed);
  EXPECT_NEAR(v[0].value, 6.0, 1e-14);
  EXPECT_NEAR(v[0].time, 2.25, 1e-14);
}

TEST(Trajectory, ClampsOutsideItsTimeRange) {
  const Trajectory traj = two_point_stop();
  EXPECT_EQ(traj.position(-5.0), vec({0.0, 1.0}));
  EXPECT_EQ(traj.position(100.0), vec({2.0, -1.0}));
  EXPECT_EQ(traj.velocity(-5.0), vec({0.0, 0.0}));
  EXPECT_EQ(traj.velocity(100.0), vec({0.0, 0.0}));
}

TEST(Trajectory, SingleWaypointHolds) {
  const Trajectory traj({{2.0, vec({0.3, 0.4})}}, Interpolation::kSpline);
  EXPECT_EQ(traj.num_segments(), 0);
  EXPECT_EQ(traj.position(0.0), vec({0.3, 0.4}));
  EXPECT_EQ(traj.position(5.0), vec({0.3, 0.4}));
  EXPECT_EQ(traj.velocity(2.0), vec({0.0, 0.0}));
  EXPECT_TRUE(traj.check_speed_limits(vec({1.0, 1.0})).empty());
  EXPECT_EQ(traj.check_position_limits(vec({0.0, 0.0}), vec({0.35, 0.35})).size(), 1u);
}

TEST(Trajectory, ValidationReportsEveryProblem) {
  EXPECT_FALSE(validate_waypoints({}).empty());
  const std::vector<Waypoint> bad = {
      {0.0, vec({0.0, 0.0})}, {1.0, vec({1.0, 0.0})}, {1.0, vec({2.0, 0.0})}, {0.5, vec({1.0})}};
  const std::vector<std::string> errors = validate_waypoints(bad);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_NE(errors[0].find("waypoint 2"), std::string::npos);
  EXPECT_NE(errors[0].find("increase strictly"), std::string::npos);
  EXPECT_NE(errors[1].find("waypoint 3"), std::string::npos);
  EXPECT_NE(errors[2].find("has 1 joint values"), std::string::npos);
  EXPECT_THROW(Trajectory(bad, Interpolation::kStop), std::invalid_argument);
  EXPECT_THROW(Trajectory(bad, Interpolation::kSpline), std::invalid_argument);
}

// q(t) = 3 t^2 - 2 t^3 has q'(0) = q'(1) = 0, so the clamped spline through any samples of it on
// [0, 1] must reproduce it exactly (the clamped cubic spline is exact for cubics).
double smoothstep(double t) {
  return 3 * t * t - 2 * t * t * t;
}
double smoothstep_rate(double t) {
  return 6 * t - 6 * t * t;
}

TEST(TrajectorySpline, ReproducesACubicWithZeroEndSlopes) {
  std::vector<Waypoint> w;
  for (double t : {0.0, 0.15, 0.5, 0.55, 0.9, 1.0}) w.push_back({t, vec({smoothstep(t)})});
  const Trajectory traj(w, Interpolation::kSpline);
  for (double t = 0.0; t <= 1.0; t += 0.01) {
    EXPECT_NEAR(traj.position(t)[0], smoothstep(t), 1e-14) << t;
    EXPECT_NEAR(traj.velocity(t)[0], smoothstep_rate(t), 1e-13) << t;
  }
}

TEST(TrajectorySpline, InterpolatesAndIsC2AtInteriorWaypoints) {
  const std::vector<Waypoint> w = {{0.0, vec({0.0, 1.0})},
                                   {0.7, vec({1.0, -0.5})},
                                   {1.5, vec({0.2, 0.3})},
                                   {3.0, vec({2.0, 0.3})},
                                   {3.4, vec({1.5, -1.0})}};
  const Trajectory spline(w, Interpolation::kSpline);
  const Trajectory stop(w, Interpolation::kStop);
  for (const Waypoint& p : w) {
    EXPECT_NEAR((spline.position(p.time) - p.q).norm(), 0.0, 1e-14);
  }
  // Clamped: at rest at both ends.
  EXPECT_NEAR(spline.velocity(0.0).norm(), 0.0, 1e-14);
  EXPECT_NEAR(spline.velocity(3.4).norm(), 0.0, 1e-13);
  // One-sided finite differences on each side of every interior waypoint. Their mismatch is
  // O(delta) for a C1 / C2 curve and O(1) across a jump, which the stop-mode control shows.
  const double delta = 1e-6;
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const double t = w[i].time;
    auto jumps = [&](const Trajectory& traj) {
      const Eigen::VectorXd q = traj.position(t);
      const Eigen::VectorXd rate_left = (q - traj.position(t - delta)) / delta;
      const Eigen::VectorXd rate_right = (traj.position(t + delta) - q) / delta;
      const Eigen::VectorXd acc_left = (traj.velocity(t) - traj.velocity(t - delta)) / delta;
      const Eigen::VectorXd acc_right = (traj.velocity(t + delta) - traj.velocity(t)) / delta;
      return std::pair{(rate_right - rate_left).norm(), (acc_right - acc_left).norm()};
    };
    const auto [rate_jump, acc_jump] = jumps(spline);
    EXPECT_LT(rate_jump, 1e-4) << "C1 at waypoint " << i;
    EXPECT_LT(acc_jump, 1e-3) << "C2 at waypoint " << i;
    EXPECT_GT(jumps(stop).second, 1.0) << "stop mode is only C1";
  }
}

TEST(TrajectorySpline, PositionCheckFindsOvershootBetweenWaypoints) {
  // A spline through 0, 1, 1, 0 bulges above 1 between the equal middle points (its velocity
  // there is non-zero); the stop cubic stays flat at 1.
  const std::vector<Waypoint> w = {
      {0.0, vec({0.0})}, {1.0, vec({1.0})}, {2.0, vec({1.0})}, {3.0, vec({0.0})}};
  const Trajectory spline(w, Interpolation::kSpline);
  const std::vector<LimitViolation> v = spline.check_position_limits(vec({-0.5}), vec({1.0}));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, LimitViolation::Kind::kAboveUpper);
  EXPECT_NEAR(v[0].time, 1.5, 1e-12);  // By symmetry.
  EXPECT_NEAR(v[0].value, spline.position(1.5)[0], 1e-15);
  EXPECT_GT(v[0].value, 1.0);
  EXPECT_TRUE(Trajectory(w, Interpolation::kStop)
                  .check_position_limits(vec({-0.5}), vec({1.0 + 1e-12}))
                  .empty());
}

// docs/robots.md 1.6: the default KR 120 job, in KUKA axis degrees.
std::vector<Waypoint> kr120_default_job() {
  const double rows[7][7] = {{0.000, 0, -120, 140, 0, -20, 0},
                             {2.886, -75.3, -55.7, 109.3, 14.2, -55.7, -8.2},
                             {4.514, -75.2, -60.1, 109.4, 15.1, -51.5, -9.6},
                             {17.316, -87.8, -50.8, 83.6, 44.4, 27.9, -25.1},
                             {22.792, -81.4, -53.6, 86.5, 32.7, 33.1, -79.4},
                             {32.042, -90.2, -51.6, 87.5, -132.2, -76.6, 5.5},
                             {37.000, -90.2, -51.6, 87.5, -132.2, -76.6, 5.5}};
  std::vector<Waypoint> w;
  for (const auto& r : rows) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) q[j] = deg(r[j + 1]);
    w.push_back({r[0], q});
  }
  return w;
}

TEST(TrajectoryStop, Kr120DefaultJobSpeedsMatchDataDocument) {
  // docs/robots.md 1.6 lists the worst axis per segment as a fraction of the KR 210 R2700 extra
  // speed limit: 0.32 (A1 39 deg/s), 0.04, 0.05, 0.07, 0.15 (A4 26.7 deg/s), 0 (hold); rounded
  // to 0.01.
  const DhChain robot = test::kr120_r2700();
  const Trajectory traj(kr120_default_job(), Interpolation::kStop);
  const Eigen::VectorXd limits = robot.speed_limits();
  const double expected_fraction[6] = {0.32, 0.04, 0.05, 0.07, 0.15, 0.0};
  for (int s = 0; s < traj.num_segments(); ++s) {
    const double t0 = traj.waypoints()[static_cast<std::size_t>(s)].time;
    const double t1 = traj.waypoints()[static_cast<std::size_t>(s) + 1].time;
    const Eigen::VectorXd peak = traj.peak_speed(t0, t1);
    EXPECT_NEAR((peak.array() / limits.array()).maxCoeff(), expected_fraction[s], 0.005)
        << "segment " << s;
    if (s == 0) {
      EXPECT_NEAR(peak[0] / deg(1), 39.0, 0.5);
    }
    if (s == 4) {
      EXPECT_NEAR(peak[3] / deg(1), 26.7, 0.05);
    }
  }
  EXPECT_TRUE(traj.check_speed_limits(limits).empty());
  // "Every axis stays inside its range at every waypoint"; stop cubics cannot overshoot.
  EXPECT_TRUE(traj.check_position_limits(robot.lower_limits(), robot.upper_limits()).empty());
  // With the A1 and A4 limits cut to a tenth, the first segment's A1 (0.32) and the fifth
  // segment's A4 (0.15) fail, both at mid-segment; their other segments stay below 0.03.
  Eigen::VectorXd tight = limits;
  tight[0] *= 0.1;
  tight[3] *= 0.1;
  const std::vector<LimitViolation> v = traj.check_speed_limits(tight);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].joint, 0);
  EXPECT_NEAR(v[0].time, 2.886 / 2, 1e-12);
  EXPECT_EQ(v[1].joint, 3);
  EXPECT_NEAR(v[1].time, (22.792 + 32.042) / 2, 1e-12);
}

TEST(Trajectory, CallerVectorOverloadsMatch) {
  const Trajectory traj(kr120_default_job(), Interpolation::kSpline);
  Eigen::VectorXd q, qdot;
  traj.position(10.0, q);
  traj.velocity(10.0, qdot);
  EXPECT_EQ(q, traj.position(10.0));
  EXPECT_EQ(qdot, traj.velocity(10.0));
  EXPECT_THROW((void)traj.check_speed_limits(vec({1.0})), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim
