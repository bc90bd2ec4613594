// Joint-space motion q(t) through timed waypoints, piecewise cubic (thesis 6.2.3).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "robot/limit_violation.h"

namespace wiresim {

struct Waypoint {
  double time = 0.0;  // s.
  Eigen::VectorXd q;  // Joint values, rad / m.
};

enum class Interpolation {
  // Each segment is a cubic with zero velocity at both ends: the robot stops at every waypoint
  // (the default KR 120 job, docs/robots.md 1.6). Peak speed 1.5 dq/dt at mid-segment.
  kStop,
  // One C2 cubic spline through all waypoints, at rest at the first and the last (clamped).
  kSpline,
};

// Every problem with the waypoint list, one readable sentence each; empty when usable. Usable
// means: at least one waypoint (a single one holds the pose), every q of the same, non-zero size,
// all values finite, times strictly increasing.
[[nodiscard]] std::vector<std::string> validate_waypoints(const std::vector<Waypoint>& waypoints);

// Immutable and thread-safe after construction. Outside [start_time, end_time] the trajectory
// holds its end values with zero velocity.
class Trajectory {
 public:
  // Throws std::invalid_argument listing every validate_waypoints() error.
  Trajectory(std::vector<Waypoint> waypoints, Interpolation interpolation);

  [[nodiscard]] int num_joints() const { return num_joints_; }
  [[nodiscard]] int num_segments() const { return static_cast<int>(waypoints_.size()) - 1; }
  [[nodiscard]] double start_time() const { return waypoints_.front().time; }
  [[nodiscard]] double end_time() const { return waypoints_.back().time; }
  [[nodiscard]] const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  [[nodiscard]] Interpolation interpolation() const { return interpolation_; }

  // q(t), rad / m. The overload with `q` writes into a caller vector (no allocation once sized).
  [[nodiscard]] Eigen::VectorXd position(double t) const;
  void position(double t, Eigen::VectorXd& q) const;
  // qdot(t), rad/s / m/s; zero outside the time range.
  [[nodiscard]] Eigen::VectorXd velocity(double t) const;
  void velocity(double t, Eigen::VectorXd& qdot) const;

  // max |qdot_j| over [t_a, t_b] for every joint j, exact (qdot is piecewise quadratic). The
  // interval is clipped to the time range; returns zeros if it is empty.
  [[nodiscard]] Eigen::VectorXd peak_speed(double t_a, double t_b) const;

  // Per segment and joint, the peak |qdot| if it exceeds max_speed[j], with the time it occurs.
  // Ordered by segment, then joint. Throws std::invalid_argument on a size mismatch.
  [[nodiscard]] std::vector<LimitViolation> check_speed_limits(
      const Eigen::VectorXd& max_speed) const;

  // Per segment and joint, the extreme q if it leaves [lower, upper] (a spline may overshoot
  // between waypoints), with its time. Same ordering and errors as check_speed_limits.
  [[nodiscard]] std::vector<LimitViolation> check_position_limits(
      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) const;

 private:
  // Segment s covers [t_s, t_{s+1}]; in local time u = t - t_s joint j is
  // c0 + c1 u + c2 u^2 + c3 u^3 with coefficients coeffs_[s].row(j).
  using Cubics = Eigen::Matrix<double, Eigen::Dynamic, 4>;

  [[nodiscard]] int segment_at(double t) const;
  void build_stop();
  void build_spline();
  void set_hermite(int s, const Eigen::VectorXd& v0, const Eigen::VectorXd& v1);

  std::vector<Waypoint> waypoints_;
  Interpolation interpolation_;
  int num_joints_ = 0;
  std::vector<Cubics> coeffs_;
};

}  // namespace wiresim
