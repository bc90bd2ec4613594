#include "contact/segment_closest_points.h"

#include <algorithm>
#include <limits>

namespace wiresim {

// Ericson, Real-Time Collision Detection, 5.1.9: minimise over u first for the clamped v, then
// clamp v for that u, which is exact for the convex quadratic on the unit square.
SegmentClosestPoints segment_closest_points(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                            const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0;
  const Eigen::Vector3d d2 = q1 - q0;
  const Eigen::Vector3d r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  // Relative to the segments' own size: a degenerate one is a point.
  const double tiny = std::numeric_limits<double>::epsilon() * std::max({a, e, r.squaredNorm()});
  double u = 0.0;
  double v = 0.0;
  if (a <= tiny && e <= tiny) {
    // Both points.
  } else if (a <= tiny) {
    v = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      u = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; 0 when parallel
      u = denom > tiny * std::max(a, e) ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      v = (b * u + f) / e;
      if (v < 0.0) {
        v = 0.0;
        u = std::clamp(-c / a, 0.0, 1.0);
      } else if (v > 1.0) {
        v = 1.0;
        u = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  const Eigen::Vector3d gap = (p0 + u * d1) - (q0 + v * d2);
  return {u, v, gap.squaredNorm()};
}

}  // namespace wiresim
