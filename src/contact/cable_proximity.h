// Cable-cable clearance: how close the tubes of cables come to each other, and non-neighbouring
// parts of one cable to themselves. wiresim solves each cable alone, so this is detection only:
// a post-processing of converged centre lines that changes nothing in the solve.
#pragma once

#include <limits>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace wiresim {

// One cable as a converged step leaves it: per element the cubic Hermite curve through its nodes
// and nodal tangents (beam/hermite.h), parametrised by the reference arc length s, and the tube of
// radius radius_m around it.
struct TubeCentreline {
  std::span<const Eigen::Vector3d> nodes_W;
  std::span<const Eigen::Vector3d> tangents_W;  // dr/ds at the nodes
  std::span<const double> node_s_m;             // strictly increasing, one per node
  double radius_m = 0.0;
  // Approaches of the cable to itself are reported only when their clearance is below this (m);
  // -infinity: the cable's self-proximity is not searched.
  double self_report_below_m = -std::numeric_limits<double>::infinity();
};

// Parts of one cable closer than this many radii along it are neighbours, never an approach: a
// tube bent to its tightest possible radius (its own radius r, where its inner side pinches to a
// line) has its centre points pi r apart along it exactly 2 r apart in space, so its surfaces
// there just touch; closer along it, even a legal tube overlaps itself in this measure.
inline constexpr double kSelfWindowRadii = 3.14159265358979323846;

// The smallest clearance between two tubes, or between two parts of one tube.
struct TubeProximity {
  int cable_a = 0;  // indices into the input; cable_a < cable_b, or equal: a cable with itself
  int cable_b = 0;
  // Centre-line distance minus both radii: the gap between the surfaces; negative: they overlap
  // that deep.
  double clearance_m = 0.0;
  double s_a_m = 0.0;  // where, along each cable (for a cable with itself s_a_m < s_b_m)
  double s_b_m = 0.0;
  Eigen::Vector3d p_a_W = Eigen::Vector3d::Zero();  // the closest points of the centre lines
  Eigen::Vector3d p_b_W = Eigen::Vector3d::Zero();
};

struct ProximitySettings {
  // Each element's curve is cut into this many pieces of equal arc length; a piece is bounded
  // by its chord inflated by the radius and by the chord's largest distance from the curve
  // (h^2/8 max |r''|, exact for a cubic), so the broad phase is conservative whatever the count.
  // The count matters for the narrow phase: Newton finds the closest points within two pieces,
  // which are unique when the pieces are short against the curves' bend radius and distance;
  // over a whole, strongly curved element (one piece) it may settle in a farther local minimum.
  // An element shorter than its cable's radius is one piece whatever this says.
  int pieces_per_element = 4;
};

// For every pair of cables a < b, one entry: the smallest clearance between their tubes (a BVH
// per cable over its pieces, segment closest points as the first guess, then Newton on both
// Hermite curves within the two pieces, to rounding). Then, for each cable whose self-proximity
// is searched, one entry when some approach of the cable to itself has a clearance below
// self_report_below_m: an approach is a pair of points at least kSelfWindowRadii radii apart
// along the cable where the distance between the centre lines is at a minimum (the connecting
// line normal to the curve at both points, or a point at an end of the cable); the points where
// the neighbour window cuts the cable are not minima of that kind and are never reported.
// Entries are ordered by (cable_a, cable_b). Deterministic. Throws std::invalid_argument for a
// cable with fewer than two nodes, mismatched sizes, non-finite coordinates, or a radius <= 0.
[[nodiscard]] std::vector<TubeProximity> tube_proximities(std::span<const TubeCentreline> cables,
                                                          const ProximitySettings& settings = {});

}  // namespace wiresim
