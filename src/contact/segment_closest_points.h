// Closest points of two line segments: the narrow phase's first guess between two pieces of
// cable centre line.
#pragma once

#include <Eigen/Core>

namespace wiresim {

struct SegmentClosestPoints {
  double u = 0.0;  // on segment 1: p0 + u (p1 - p0), u in [0, 1]
  double v = 0.0;  // on segment 2: q0 + v (q1 - q0), v in [0, 1]
  double squared_distance = 0.0;
};

// The closest points of segments [p0, p1] and [q0, q1] (either may be a single point). For
// parallel segments, whose closest points are not unique, the pair nearest to p0's end
// (smallest u, then the matching v). Exact to rounding; deterministic.
[[nodiscard]] SegmentClosestPoints segment_closest_points(const Eigen::Vector3d& p0,
                                                          const Eigen::Vector3d& p1,
                                                          const Eigen::Vector3d& q0,
                                                          const Eigen::Vector3d& q1);

}  // namespace wiresim
