#include "robot/trajectory.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace wiresim {
namespace {

struct Extreme {
  double value = 0.0;
  double u = 0.0;  // Local time where it occurs.
};

// Largest |c1 + 2 c2 u + 3 c3 u^2| on [ua, ub]: a parabola peaks at an end or at its vertex.
Extreme peak_abs_speed(const Eigen::RowVector4d& c, double ua, double ub) {
  auto speed = [&c](double u) { return std::abs(c[1] + 2.0 * c[2] * u + 3.0 * c[3] * u * u); };
  Extreme best{speed(ua), ua};
  auto consider = [&](double u) {
    const double s = speed(u);
    if (s > best.value) best = {s, u};
  };
  consider(ub);
  if (c[3] != 0.0) {
    const double vertex = -c[2] / (3.0 * c[3]);
    if (vertex > ua && vertex < ub) consider(vertex);
  }
  return best;
}

// Minimum and maximum of the cubic on [ua, ub]: at an end or where qdot = 0.
std::pair<Extreme, Extreme> cubic_range(const Eigen::RowVector4d& c, double ua, double ub) {
  auto value = [&c](double u) { return c[0] + u * (c[1] + u * (c[2] + u * c[3])); };
  Extreme lo{value(ua), ua}, hi = lo;
  auto consider = [&](double u) {
    if (!(u > ua && u <= ub)) return;
    const double v = value(u);
    if (v < lo.value) lo = {v, u};
    if (v > hi.value) hi = {v, u};
  };
  consider(ub);
  // Roots of 3 c3 u^2 + 2 c2 u + c1.
  const double qa = 3.0 * c[3], qb = 2.0 * c[2], qc = c[1];
  if (qa == 0.0) {
    if (qb != 0.0) consider(-qc / qb);
  } else {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      const double root = std::sqrt(disc);
      consider((-qb + root) / (2.0 * qa));
      consider((-qb - root) / (2.0 * qa));
    }
  }
  return {lo, hi};
}

void require_size(const Eigen::VectorXd& v, int n, const char* what) {
  if (v.size() != n) {
    std::ostringstream out;
    out << "Trajectory: " << what << " has " << v.size() << " entries, expected " << n;
    throw std::invalid_argument(out.str());
  }
}

}  // namespace

std::vector<std::string> validate_waypoints(const std::vector<Waypoint>& waypoints) {
  std::vector<std::string> errors;
  if (waypoints.empty()) {
    errors.emplace_back("a trajectory needs at least one waypoint");
    return errors;
  }
  const Eigen::Index n = waypoints.front().q.size();
  if (n == 0) errors.emplace_back("waypoint 0 has no joint values");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Waypoint& w = waypoints[i];
    std::ostringstream out;
    if (!std::isfinite(w.time)) {
      out << "waypoint " << i << ": time is not finite";
    } else if (i > 0 && std::isfinite(waypoints[i - 1].time) && !(w.time > waypoints[i - 1].time)) {
      out << "waypoint " << i << ": time " << w.time << " s is not after the previous waypoint's "
          << waypoints[i - 1].time << " s (times must increase strictly)";
    }
    if (!out.str().empty()) errors.push_back(out.str());
    out.str("");
    if (w.q.size() != n) {
      out << "waypoint " << i << ": has " << w.q.size() << " joint values, waypoint 0 has " << n;
    } else if (!w.q.allFinite()) {
      out << "waypoint " << i << ": joint values are not all finite";
    }
    if (!out.str().empty()) errors.push_back(out.str());
  }
  return errors;
}

Trajectory::Trajectory(std::vector<Waypoint> waypoints, Interpolation interpolation)
    : waypoints_(std::move(waypoints)), interpolation_(interpolation) {
  const std::vector<std::string> errors = validate_waypoints(waypoints_);
  if (!errors.empty()) {
    std::string message = "Trajectory: invalid waypoints:";
    for (const std::string& e : errors) message += "\n  " + e;
    throw std::invalid_argument(message);
  }
  num_joints_ = static_cast<int>(waypoints_.front().q.size());
  coeffs_.resize(waypoints_.size() - 1);
  if (interpolation_ == Interpolation::kStop || waypoints_.size() <= 2) {
    build_stop();
  } else {
    build_spline();
  }
}

void Trajectory::set_hermite(int s, const Eigen::VectorXd& v0, const Eigen::VectorXd& v1) {
  const Waypoint& a = waypoints_[static_cast<std::size_t>(s)];
  const Waypoint& b = waypoints_[static_cast<std::size_t>(s) + 1];
  const double h = b.time - a.time;
  const Eigen::VectorXd slope = (b.q - a.q) / h;
  Cubics& c = coeffs_[static_cast<std::size_t>(s)];
  c.resize(num_joints_, 4);
  c.col(0) = a.q;
  c.col(1) = v0;
  c.col(2) = (3.0 * slope - 2.0 * v0 - v1) / h;
  c.col(3) = (-2.0 * slope + v0 + v1) / (h * h);
}

void Trajectory::build_stop() {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(num_joints_);
  for (int s = 0; s < num_segments(); ++s) set_hermite(s, zero, zero);
}

void Trajectory::build_spline() {
  // Knot velocities v_1..v_{m-1} from C2 continuity at interior knots, v_0 = v_m = 0:
  //   h_{i} v_{i-1} + 2 (h_{i-1} + h_i) v_i + h_{i-1} v_{i+1}
  //     = 3 (h_i (q_i - q_{i-1}) / h_{i-1} + h_{i-1} (q_{i+1} - q_i) / h_i),
  // with h_i = t_{i+1} - t_i: diagonally dominant and tridiagonal, so the Thomas algorithm
  // (no pivoting) is stable. All joints share the matrix and are solved together.
  const std::size_t m = waypoints_.size() - 1;
  auto q = [this](std::size_t i) -> const Eigen::VectorXd& { return waypoints_[i].q; };
  auto h = [this](std::size_t i) { return waypoints_[i + 1].time - waypoints_[i].time; };
  // Forward sweep: row i becomes v_i + c[i] v_{i+1} = v[i].
  std::vector<double> c(m + 1, 0.0);
  std::vector<Eigen::VectorXd> v(m + 1, Eigen::VectorXd::Zero(num_joints_));
  for (std::size_t i = 1; i < m; ++i) {
    const double sub = h(i), diag = 2.0 * (h(i - 1) + h(i)), super = h(i - 1);
    const Eigen::VectorXd rhs =
        3.0 * (h(i) * (q(i) - q(i - 1)) / h(i - 1) + h(i - 1) * (q(i + 1) - q(i)) / h(i));
    const double pivot = diag - sub * c[i - 1];  // c[0] = 0 and v[0] = 0: the clamped end.
    c[i] = super / pivot;
    v[i] = (rhs - sub * v[i - 1]) / pivot;
  }
  // Back substitution; v[m] = 0 is the other clamped end.
  for (std::size_t i = m - 1; i >= 1; --i) v[i] -= c[i] * v[i + 1];
  for (std::size_t s = 0; s < m; ++s) set_hermite(static_cast<int>(s), v[s], v[s + 1]);
}

int Trajectory::segment_at(double t) const {
  // First waypoint strictly after t, among waypoints 1..m; its segment ends there.
  const auto it = std::upper_bound(waypoints_.begin() + 1, waypoints_.end() - 1, t,
                                   [](double time, const Waypoint& w) { return time < w.time; });
  return static_cast<int>(it - waypoints_.begin()) - 1;
}

Eigen::VectorXd Trajectory::position(double t) const {
  Eigen::VectorXd q;
  position(t, q);
  return q;
}

void Trajectory::position(double t, Eigen::VectorXd& q) const {
  if (num_segments() == 0 || !(t > start_time())) {
    q = waypoints_.front().q;
    return;
  }
  if (t >= end_time()) {
    q = waypoints_.back().q;
    return;
  }
  const int s = segment_at(t);
  const double u = t - waypoints_[static_cast<std::size_t>(s)].time;
  const Cubics& c = coeffs_[static_cast<std::size_t>(s)];
  q = c.col(0) + u * (c.col(1) + u * (c.col(2) + u * c.col(3)));
}

Eigen::VectorXd Trajectory::velocity(double t) const {
  Eigen::VectorXd qdot;
  velocity(t, qdot);
  return qdot;
}

void Trajectory::velocity(double t, Eigen::VectorXd& qdot) const {
  if (num_segments() == 0 || !(t >= start_time()) || !(t <= end_time())) {
    qdot.setZero(num_joints_);
    return;
  }
  const int s = segment_at(t);
  const double u = t - waypoints_[static_cast<std::size_t>(s)].time;
  const Cubics& c = coeffs_[static_cast<std::size_t>(s)];
  qdot = c.col(1) + u * (2.0 * c.col(2) + 3.0 * u * c.col(3));
}

Eigen::VectorXd Trajectory::peak_speed(double t_a, double t_b) const {
  Eigen::VectorXd peak = Eigen::VectorXd::Zero(num_joints_);
  const double a = std::max(t_a, start_time());
  const double b = std::min(t_b, end_time());
  if (num_segments() == 0 || !(a < b)) return peak;
  for (int s = segment_at(a); s < num_segments(); ++s) {
    const double t0 = waypoints_[static_cast<std::size_t>(s)].time;
    const double t1 = waypoints_[static_cast<std::size_t>(s) + 1].time;
    if (t0 >= b) break;
    const double ua = std::max(a, t0) - t0;
    const double ub = std::min(b, t1) - t0;
    for (int j = 0; j < num_joints_; ++j) {
      const Eigen::RowVector4d c = coeffs_[static_cast<std::size_t>(s)].row(j);
      peak[j] = std::max(peak[j], peak_abs_speed(c, ua, ub).value);
    }
  }
  return peak;
}

std::vector<LimitViolation> Trajectory::check_speed_limits(const Eigen::VectorXd& max_speed) const {
  require_size(max_speed, num_joints_, "speed-limit vector");
  std::vector<LimitViolation> violations;
  for (int s = 0; s < num_segments(); ++s) {
    const double t0 = waypoints_[static_cast<std::size_t>(s)].time;
    const double h = waypoints_[static_cast<std::size_t>(s) + 1].time - t0;
    for (int j = 0; j < num_joints_; ++j) {
      const Extreme e = peak_abs_speed(coeffs_[static_cast<std::size_t>(s)].row(j), 0.0, h);
      if (e.value > max_speed[j]) {
        violations.push_back({LimitViolation::Kind::kSpeed, j, e.value, max_speed[j], t0 + e.u});
      }
    }
  }
  return violations;
}

std::vector<LimitViolation> Trajectory::check_position_limits(const Eigen::VectorXd& lower,
                                                              const Eigen::VectorXd& upper) const {
  require_size(lower, num_joints_, "lower-limit vector");
  require_size(upper, num_joints_, "upper-limit vector");
  std::vector<LimitViolation> violations;
  auto check = [&](int j, const Extreme& lo, const Extreme& hi, double t0) {
    if (lo.value < lower[j]) {
      violations.push_back({LimitViolation::Kind::kBelowLower, j, lo.value, lower[j], t0 + lo.u});
    }
    if (hi.value > upper[j]) {
      violations.push_back({LimitViolation::Kind::kAboveUpper, j, hi.value, upper[j], t0 + hi.u});
    }
  };
  if (num_segments() == 0) {
    const Waypoint& w = waypoints_.front();
    for (int j = 0; j < num_joints_; ++j) {
      const Extreme e{w.q[j], 0.0};
      check(j, e, e, w.time);
    }
    return violations;
  }
  for (int s = 0; s < num_segments(); ++s) {
    const double t0 = waypoints_[static_cast<std::size_t>(s)].time;
    const double h = waypoints_[static_cast<std::size_t>(s) + 1].time - t0;
    for (int j = 0; j < num_joints_; ++j) {
      const auto [lo, hi] = cubic_range(coeffs_[static_cast<std::size_t>(s)].row(j), 0.0, h);
      check(j, lo, hi, t0);
    }
  }
  return violations;
}

}  // namespace wiresim
