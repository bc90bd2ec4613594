#include "contact/cable_proximity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "beam/hermite.h"
#include "contact/aabb.h"
#include "contact/bvh.h"
#include "contact/segment_closest_points.h"

namespace wiresim {
namespace {

using Eigen::Vector3d;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Newton on the two curves: the pieces are short and nearly straight, so a few steps reach
// rounding; more would only mean a degenerate (parallel) pair whose distance is already exact.
constexpr int kNewtonSteps = 16;
// An approach of a cable to itself is a critical point of the distance: the connecting line is
// normal to both tangents there (to rounding after Newton). This cosine separates it from the
// window's edge, where the line runs along the cable.
constexpr double kNormalCosine = 1e-4;

struct CurvePoint {
  Vector3d r;    // position
  Vector3d dr;   // dr/ds
  Vector3d d2r;  // d2r/ds2
};

// The centre line of element e at reference arc length s.
CurvePoint curve_at(const TubeCentreline& c, int e, double s_m) {
  const double s0 = c.node_s_m[e];
  const double l = c.node_s_m[e + 1] - s0;
  const HermiteBasis b = hermite_basis(2.0 * (s_m - s0) / l - 1.0, l);
  const Vector3d* q[kHermiteShapes] = {&c.nodes_W[e], &c.tangents_W[e], &c.nodes_W[e + 1],
                                       &c.tangents_W[e + 1]};
  CurvePoint p{Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()};
  for (int k = 0; k < kHermiteShapes; ++k) {
    p.r += b.value[k] * *q[k];
    p.dr += b.d_ds[k] * *q[k];
    p.d2r += b.d2_ds2[k] * *q[k];
  }
  return p;
}

// A piece of one element's curve: its chord and how far the curve strays from it.
struct Piece {
  Vector3d p0_W;
  Vector3d p1_W;
  double s0_m = 0.0;
  double s1_m = 0.0;
  int element = 0;
  double deviation_m = 0.0;  // the curve lies within this of the chord (and the chord of it)
};

struct Tube {
  const TubeCentreline* line = nullptr;
  std::vector<Piece> pieces;
  std::vector<Aabb> boxes;
  Bvh bvh;
};

void check(const TubeCentreline& c, size_t index) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("tube_proximities: cable " + std::to_string(index) + ": " + what);
  };
  if (c.nodes_W.size() < 2) fail("fewer than two nodes");
  if (c.tangents_W.size() != c.nodes_W.size() || c.node_s_m.size() != c.nodes_W.size()) {
    fail("nodes, tangents and node arc lengths differ in number");
  }
  if (!(c.radius_m > 0.0) || !std::isfinite(c.radius_m)) fail("radius must be positive");
  for (size_t i = 0; i < c.nodes_W.size(); ++i) {
    if (!c.nodes_W[i].allFinite() || !c.tangents_W[i].allFinite() ||
        !std::isfinite(c.node_s_m[i])) {
      fail("a node, tangent or arc length is not finite");
    }
    if (i > 0 && !(c.node_s_m[i] > c.node_s_m[i - 1])) fail("node arc lengths not increasing");
  }
}

Tube make_tube(const TubeCentreline& c, int pieces_per_element) {
  Tube t;
  t.line = &c;
  const int elements = static_cast<int>(c.nodes_W.size()) - 1;
  t.pieces.reserve(static_cast<size_t>(elements * pieces_per_element));
  t.boxes.reserve(t.pieces.capacity());
  for (int e = 0; e < elements; ++e) {
    const double s0 = c.node_s_m[e];
    const double l = c.node_s_m[e + 1] - s0;
    // An element shorter than the radius is already short against every bend the tube can make
    // without overlapping itself: one piece (a fine mesh would otherwise make the tree walk meet
    // sixteen times the pairs for nothing).
    const int pieces = l < c.radius_m ? 1 : pieces_per_element;
    CurvePoint a = curve_at(c, e, s0);
    double from_m = s0;
    for (int k = 1; k <= pieces; ++k) {
      const double s1 = k == pieces ? c.node_s_m[e + 1] : s0 + l * k / pieces;
      const CurvePoint b = curve_at(c, e, s1);
      Piece piece;
      piece.p0_W = a.r;
      piece.p1_W = b.r;
      piece.s0_m = from_m;
      piece.s1_m = s1;
      piece.element = e;
      from_m = s1;
      // r'' of a cubic is linear in s, so its largest norm on the piece is at an end.
      const double h = s1 - piece.s0_m;
      piece.deviation_m = 0.125 * h * h * std::max(a.d2r.norm(), b.d2r.norm());
      Aabb box;
      box.extend(a.r);
      box.extend(b.r);
      t.boxes.push_back(box.inflated(c.radius_m + piece.deviation_m));
      t.pieces.push_back(piece);
      a = b;
    }
  }
  t.bvh = Bvh(t.boxes);
  return t;
}

struct Closest {
  double distance_m = kInfinity;  // between the centre lines
  double s_a_m = 0.0;
  double s_b_m = 0.0;
  CurvePoint a;
  CurvePoint b;
};

// The closest points of the curves of pieces pa (tube a) and pb (tube b): from the chords'
// closest points, projected Newton on f = |r_a(s_a) - r_b(s_b)|^2 / 2 over the two pieces'
// arc-length intervals. A step that would not lower f is halved; the Gauss-Newton matrix stands
// in where the Hessian is not positive definite (far from the curves' common normal). Where the
// box of the two intervals cuts a joint step short without lowering f, one Newton step along
// each variable alone follows (in one variable clamping never turns a descent into an ascent).
Closest refine(const TubeCentreline& ca, const Piece& pa, const TubeCentreline& cb, const Piece& pb,
               const SegmentClosestPoints& start) {
  Closest x;
  x.s_a_m = pa.s0_m + start.u * (pa.s1_m - pa.s0_m);
  x.s_b_m = pb.s0_m + start.v * (pb.s1_m - pb.s0_m);
  x.a = curve_at(ca, pa.element, x.s_a_m);
  x.b = curve_at(cb, pb.element, x.s_b_m);
  double f = 0.5 * (x.a.r - x.b.r).squaredNorm();
  const double tolerance = 1e-14 * std::max(pa.s1_m - pa.s0_m, pb.s1_m - pb.s0_m);
  // Moves by `step` (halved until f does not grow); how far it moved, or -1 if it did not.
  const auto move = [&](Eigen::Vector2d step) {
    for (int halving = 0; halving < 8; ++halving, step *= 0.5) {
      const double sa = std::clamp(x.s_a_m + step[0], pa.s0_m, pa.s1_m);
      const double sb = std::clamp(x.s_b_m + step[1], pb.s0_m, pb.s1_m);
      const CurvePoint a = curve_at(ca, pa.element, sa);
      const CurvePoint b = curve_at(cb, pb.element, sb);
      const double f_new = 0.5 * (a.r - b.r).squaredNorm();
      if (f_new > f) continue;
      const double moved = std::max(std::abs(sa - x.s_a_m), std::abs(sb - x.s_b_m));
      x.s_a_m = sa;
      x.s_b_m = sb;
      x.a = a;
      x.b = b;
      f = f_new;
      return moved;
    }
    return -1.0;
  };
  for (int iteration = 0; iteration < kNewtonSteps; ++iteration) {
    const Vector3d d = x.a.r - x.b.r;
    const Eigen::Vector2d g(x.a.dr.dot(d), -x.b.dr.dot(d));
    const double cross = -x.a.dr.dot(x.b.dr);
    Eigen::Matrix2d gn;
    gn << x.a.dr.squaredNorm(), cross, cross, x.b.dr.squaredNorm();
    Eigen::Matrix2d h = gn;
    h(0, 0) += d.dot(x.a.d2r);
    h(1, 1) -= d.dot(x.b.d2r);
    const bool positive = h(0, 0) > 0.0 && h(1, 1) > 0.0 && h.determinant() > 0.0;
    const Eigen::Matrix2d m = positive ? h : gn;
    const double damping = 1e-12 * (m(0, 0) + m(1, 1)) + 1e-300;
    // A variable at a bound whose gradient pushes it outwards stays there: Newton on the other.
    const bool fix_a = (x.s_a_m <= pa.s0_m && g[0] > 0.0) || (x.s_a_m >= pa.s1_m && g[0] < 0.0);
    const bool fix_b = (x.s_b_m <= pb.s0_m && g[1] > 0.0) || (x.s_b_m >= pb.s1_m && g[1] < 0.0);
    if (fix_a && fix_b) break;
    Eigen::Vector2d joint;
    if (fix_a || fix_b) {
      const int k = fix_a ? 1 : 0;
      joint = Eigen::Vector2d::Zero();
      joint[k] = -g[k] / std::max(h(k, k) > 0.0 ? h(k, k) : gn(k, k), damping);
    } else {
      joint = -(m + damping * Eigen::Matrix2d::Identity()).ldlt().solve(g);
    }
    if (move(joint) > tolerance) continue;
    // Each variable alone (the other's gradient re-evaluated after the first moved).
    const double moved_a = move({-g[0] / std::max(m(0, 0), damping), 0.0});
    const Vector3d d_b = x.a.r - x.b.r;
    const double moved_b =
        move({0.0, x.b.dr.dot(d_b) / std::max(x.b.dr.squaredNorm() - d_b.dot(x.b.d2r) > 0.0
                                                  ? x.b.dr.squaredNorm() - d_b.dot(x.b.d2r)
                                                  : x.b.dr.squaredNorm(),
                                              damping)});
    if (!(std::max(moved_a, moved_b) > tolerance)) break;
  }
  x.distance_m = std::sqrt(2.0 * f);
  return x;
}

// Whether the closest points x of one cable with itself are an approach (see the header): at
// each point the connecting line is normal to the curve, or the point is an end of the cable.
bool is_approach(const TubeCentreline& c, const Closest& x) {
  const Vector3d d = x.b.r - x.a.r;
  const double n = d.norm();
  if (n == 0.0) return true;  // the centre line crosses itself
  const double length = c.node_s_m.back();
  const auto normal_or_end = [&](const CurvePoint& p, double s) {
    if (s <= c.node_s_m.front() || s >= length) return true;
    const double t = p.dr.norm();
    return t == 0.0 || std::abs(d.dot(p.dr)) <= kNormalCosine * n * t;
  };
  return normal_or_end(x.a, x.s_a_m) && normal_or_end(x.b, x.s_b_m);
}

// A pair of pieces that may hold the smallest clearance, by the bound of its chords.
struct Candidate {
  double lower_m = 0.0;  // no point of the two curves is closer than this (minus the radii)
  int i = 0;
  int j = 0;
};

// Whether, for pieces a and b of one cable with b further along it, the distance between their
// curves grows away from the pieces' near ends everywhere on them (d/ds_a < 0, d/ds_b > 0): then
// the pair holds no critical point of the distance, so no approach, and its smallest distance is
// the near corner, which the pair next to it towards the other piece has too. On a bent cable
// just beyond the neighbour window, that is nearly every pair the walk meets, and refining them
// grew with the square of the mesh. Bounds: a point of a piece lies within its chord's length
// plus its deviation of either chord end; the unit tangent stays within sin(theta) <= 8 dev /
// |chord| of the chord's direction (r' varies by h max|r''| = 8 dev / h over the piece).
bool grows_away_from_near_ends(const Piece& a, const Piece& b) {
  const Vector3d chord_a = a.p1_W - a.p0_W;
  const Vector3d chord_b = b.p1_W - b.p0_W;
  const double length_a = chord_a.norm(), length_b = chord_b.norm();
  if (!(length_a > 0.0) || !(length_b > 0.0)) return false;
  const Vector3d d = b.p0_W - a.p1_W;  // near end of a to near end of b
  const double reach = length_a + a.deviation_m + length_b + b.deviation_m;
  const double far = d.norm() + reach;
  const auto grows = [&](const Vector3d& chord, double length, double deviation) {
    const double sin_turn = 8.0 * deviation / length;
    if (!(sin_turn < 1.0)) return false;
    const double cos_turn = std::sqrt(1.0 - sin_turn * sin_turn);
    return cos_turn * (d.dot(chord) / length - reach) - sin_turn * far > 0.0;
  };
  return grows(chord_a, length_a, a.deviation_m) && grows(chord_b, length_b, b.deviation_m);
}

// The smallest clearance between tubes a and b (the same tube: its approaches to itself),
// starting from `below`: only clearances below it are taken.
//
// Two different tubes in two passes, so that Newton runs on a handful of piece pairs however
// much of the two cables lies close: the tree walk bounds each pair by its chords (the curves
// are within the pieces' deviations of them, so chord distance -/+ both deviations bounds the
// curves' distance from below and above) and keeps the pairs whose lower bound is below the
// best upper bound; then the pairs are refined in order of their lower bound until that bound
// exceeds the best refined clearance. A cable with itself cannot use upper bounds (an approach
// is only known to be one once refined) and refines every pair that may beat the best.
void search(const Tube& a, const Tube& b, int index_a, int index_b, double below,
            std::vector<Candidate>& candidates, std::vector<TubeProximity>& out) {
  const bool self = &a == &b;
  const double radii = a.line->radius_m + b.line->radius_m;
  const double window_m = kSelfWindowRadii * a.line->radius_m;
  double best = below;  // refined clearance (self), or the best upper bound (pass 1)
  TubeProximity found;
  bool any = false;
  const auto bound = [&] {
    const double gap = std::max(best, 0.0);
    return gap * gap;
  };
  const auto take = [&](const Closest& x) {
    best = x.distance_m - radii;
    any = true;
    found = {index_a, index_b, best, x.s_a_m, x.s_b_m, x.a.r, x.b.r};
  };
  candidates.clear();
  a.bvh.visit_near_pairs(b.bvh, bound, [&](int i, int j) {
    const Piece* pa = &a.pieces[i];
    const Piece* pb = &b.pieces[j];
    if (self) {
      if (pb->s0_m < pa->s0_m) std::swap(pa, pb);
      // Every pair of points of the two pieces is within the window (the cheapest test first:
      // each piece's neighbours along the cable always overlap it).
      if (pb->s1_m - pa->s0_m < window_m) return;
    }
    if (Bvh::squared_distance_between(a.boxes[i], b.boxes[j]) > bound()) return;
    const SegmentClosestPoints chords =
        segment_closest_points(pa->p0_W, pa->p1_W, pb->p0_W, pb->p1_W);
    const double chord_m = std::sqrt(chords.squared_distance);
    const double deviation_m = pa->deviation_m + pb->deviation_m;
    if (chord_m - deviation_m - radii >= best) return;
    if (!self) {
      candidates.push_back({chord_m - deviation_m - radii, i, j});
      best = std::min(best, chord_m + deviation_m - radii);
      return;
    }
    if (grows_away_from_near_ends(*pa, *pb)) return;
    const Closest x = refine(*a.line, *pa, *b.line, *pb, chords);
    if (!(x.distance_m - radii < best)) return;
    if (std::abs(x.s_b_m - x.s_a_m) < window_m || !is_approach(*a.line, x)) return;
    take(x);
  });
  if (!self) {
    // The walk's order decides nothing: ties in the bound go by piece indices.
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
      return x.lower_m != y.lower_m ? x.lower_m < y.lower_m : (x.i != y.i ? x.i < y.i : x.j < y.j);
    });
    best = below;
    for (const Candidate& c : candidates) {
      if (c.lower_m >= best) break;
      const Piece& pa = a.pieces[c.i];
      const Piece& pb = b.pieces[c.j];
      const Closest x = refine(*a.line, pa, *b.line, pb,
                               segment_closest_points(pa.p0_W, pa.p1_W, pb.p0_W, pb.p1_W));
      if (x.distance_m - radii < best) take(x);
    }
  }
  if (!any) return;
  if (self && found.s_b_m < found.s_a_m) {
    std::swap(found.s_a_m, found.s_b_m);
    std::swap(found.p_a_W, found.p_b_W);
  }
  out.push_back(found);
}

}  // namespace

std::vector<TubeProximity> tube_proximities(std::span<const TubeCentreline> cables,
                                            const ProximitySettings& settings) {
  if (settings.pieces_per_element < 1) {
    throw std::invalid_argument("tube_proximities: pieces_per_element must be at least 1");
  }
  std::vector<Tube> tubes;
  tubes.reserve(cables.size());
  for (size_t c = 0; c < cables.size(); ++c) {
    check(cables[c], c);
    tubes.push_back(make_tube(cables[c], settings.pieces_per_element));
  }
  std::vector<TubeProximity> out;
  std::vector<Candidate> candidates;  // reused by every pair
  const int n = static_cast<int>(tubes.size());
  for (int a = 0; a < n; ++a) {
    const double self_below = cables[a].self_report_below_m;
    if (self_below > -kInfinity) search(tubes[a], tubes[a], a, a, self_below, candidates, out);
    for (int b = a + 1; b < n; ++b) search(tubes[a], tubes[b], a, b, kInfinity, candidates, out);
  }
  return out;
}

}  // namespace wiresim
