#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "beam/hermite.h"
#include "contact/cable_proximity.h"

namespace wiresim {
namespace {

using Eigen::Vector3d;

// A cable's centre line as nodes and nodal tangents of a curve r(s) given with dr/ds.
struct TestCable {
  std::vector<Vector3d> nodes;
  std::vector<Vector3d> tangents;
  std::vector<double> node_s;
  double radius = 0.01;
  double self_below = -std::numeric_limits<double>::infinity();

  [[nodiscard]] TubeCentreline line() const {
    return {nodes, tangents, node_s, radius, self_below};
  }
};

TestCable sampled(const std::vector<double>& node_s, double radius,
                  const std::function<Vector3d(double)>& r,
                  const std::function<Vector3d(double)>& dr) {
  TestCable c;
  c.node_s = node_s;
  c.radius = radius;
  for (double s : node_s) {
    c.nodes.push_back(r(s));
    c.tangents.push_back(dr(s));
  }
  return c;
}

std::vector<double> uniform(double length, int elements) {
  std::vector<double> s;
  for (int i = 0; i <= elements; ++i) s.push_back(length * i / elements);
  return s;
}

// A straight cable from a to b, `elements` equal elements, s from 0 at a.
TestCable straight(const Vector3d& a, const Vector3d& b, int elements, double radius) {
  const double length = (b - a).norm();
  const Vector3d t = (b - a) / length;
  return sampled(
      uniform(length, elements), radius, [&](double s) -> Vector3d { return a + s * t; },
      [&](double) -> Vector3d { return t; });
}

std::vector<TubeProximity> proximities(const std::vector<TestCable>& cables,
                                       const ProximitySettings& settings = {}) {
  std::vector<TubeCentreline> lines;
  for (const TestCable& c : cables) lines.push_back(c.line());
  return tube_proximities(lines, settings);
}

TEST(CableProximity, StraightCablesCrossingAtRightAnglesAtAKnownOffset) {
  // Seven elements each: the crossing is inside an element, not on a node.
  const double offset = 0.137;
  const TestCable a = straight({-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 7, 0.01);
  const TestCable b = straight({0.3, -0.5, offset}, {0.3, 1.5, offset}, 7, 0.02);
  const std::vector<TubeProximity> found = proximities({a, b});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].cable_a, 0);
  EXPECT_EQ(found[0].cable_b, 1);
  EXPECT_NEAR(found[0].clearance_m, offset - 0.03, 1e-9);
  EXPECT_NEAR(found[0].s_a_m, 1.3, 1e-9);
  EXPECT_NEAR(found[0].s_b_m, 0.5, 1e-9);
  EXPECT_LT((found[0].p_a_W - Vector3d(0.3, 0.0, 0.0)).norm(), 1e-9);
  EXPECT_LT((found[0].p_b_W - Vector3d(0.3, 0.0, offset)).norm(), 1e-9);
}

TEST(CableProximity, OverlappingCablesReportTheDepthAsANegativeClearance) {
  const TestCable a = straight({-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 5, 0.02);
  const TestCable b = straight({0.1, -1.0, 0.005}, {0.1, 1.0, 0.005}, 6, 0.015);
  const std::vector<TubeProximity> found = proximities({a, b});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].clearance_m, 0.005 - 0.035, 1e-9);  // 30 mm deep
  EXPECT_NEAR(found[0].s_a_m, 1.1, 1e-9);
  EXPECT_NEAR(found[0].s_b_m, 1.0, 1e-9);
}

TEST(CableProximity, ParallelCablesAtAKnownDistance) {
  // Side by side over part of their length, at a distance of 0.08 in the direction (0, 0.6, 0.8).
  const Vector3d normal(0.0, 0.6, 0.8);
  const TestCable a = straight({0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 8, 0.01);
  const TestCable b = straight(Vector3d(1.2, 0.0, 0.0) + 0.08 * normal,
                               Vector3d(3.0, 0.0, 0.0) + 0.08 * normal, 5, 0.025);
  const std::vector<TubeProximity> found = proximities({a, b});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].clearance_m, 0.08 - 0.035, 1e-9);
  // Not unique: any point of the common stretch, as long as the two points face each other.
  EXPECT_GE(found[0].s_a_m, 1.2 - 1e-9);
  EXPECT_NEAR(found[0].s_a_m - 1.2, found[0].s_b_m, 1e-9);
}

TEST(CableProximity, CurvedHermiteCableAgainstAStraightOne) {
  // The parabola y = x^2 (z = 0) for x in [-2, 2], parametrised by s = x + 2: a cubic Hermite
  // curve reproduces it exactly. The line x = 0, y = 2 along z is nearest to it where
  // x^2 = 2 - 1/2, at distance sqrt(1.5 + 0.25).
  const TestCable parabola = sampled(
      {0.0, 0.7, 1.5, 2.6, 3.3, 4.0}, 0.01,
      [](double s) -> Vector3d {
        return {s - 2.0, (s - 2.0) * (s - 2.0), 0.0};
      },
      [](double s) -> Vector3d {
        return {1.0, 2.0 * (s - 2.0), 0.0};
      });
  const TestCable line = straight({0.0, 2.0, -1.0}, {0.0, 2.0, 1.0}, 3, 0.02);
  const std::vector<TubeProximity> found = proximities({parabola, line});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].clearance_m, std::sqrt(1.75) - 0.03, 1e-9);
  EXPECT_NEAR(std::abs(found[0].s_a_m - 2.0), std::sqrt(1.5), 1e-7);
  EXPECT_NEAR(found[0].s_b_m, 1.0, 1e-7);
}

// One cable that runs along x at z = 0, turns in a wide loop and comes back along -y at
// z = height, crossing over its first part at (0, 0).
TestCable looped_cable(double height, double radius) {
  TestCable c;
  c.radius = radius;
  const auto add = [&](double s, const Vector3d& r, const Vector3d& t) {
    c.node_s.push_back(s);
    c.nodes.push_back(r);
    c.tangents.push_back(t);
  };
  for (int i = 0; i <= 4; ++i) add(0.5 * i, {-1.0 + 0.5 * i, 0.0, 0.0}, Vector3d::UnitX());
  // The loop: two elements through (1.6, 1.6, h/2) back to (0, 1, h) heading -y (lengths are
  // the curve's parameter, the loop need not be an arc-length parametrisation).
  add(3.5, {1.6, 1.6, 0.5 * height}, Vector3d(-0.7, 0.7, 0.0));
  add(5.0, {0.0, 1.0, height}, -Vector3d::UnitY());
  for (int i = 1; i <= 4; ++i) add(5.0 + 0.5 * i, {0.0, 1.0 - 0.5 * i, height}, -Vector3d::UnitY());
  return c;
}

TEST(CableProximity, LoopedCableCrossingOverItselfAtAKnownHeight) {
  TestCable c = looped_cable(0.09, 0.01);
  c.self_below = 1.0;
  const std::vector<TubeProximity> found = proximities({c});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].cable_a, 0);
  EXPECT_EQ(found[0].cable_b, 0);
  EXPECT_NEAR(found[0].clearance_m, 0.09 - 0.02, 1e-9);
  EXPECT_NEAR(found[0].s_a_m, 1.0, 1e-9);  // (0, 0, 0) on the first part
  EXPECT_NEAR(found[0].s_b_m, 6.0, 1e-9);  // (0, 0, h) on the way back
}

TEST(CableProximity, SelfProximityIsReportedOnlyBelowItsThreshold) {
  TestCable c = looped_cable(0.09, 0.01);
  c.self_below = 0.069;  // the crossing's clearance is 0.07: not below
  EXPECT_TRUE(proximities({c}).empty());
  c.self_below = 0.071;
  EXPECT_EQ(proximities({c}).size(), 1u);
  c.self_below = -std::numeric_limits<double>::infinity();  // not searched
  EXPECT_TRUE(proximities({c}).empty());
}

TEST(CableProximity, UShapedCableLegsAtAKnownDistance) {
  // Legs along x at y = 0 and y = d, joined by a half circle of radius d / 2 (eight Hermite
  // elements with the circle's tangents: the cubics stay within 1e-6 d of the circle).
  const double d = 0.2;
  const double r = 0.01;
  TestCable c;
  c.radius = r;
  c.self_below = 1.0;
  const auto add = [&](double s, const Vector3d& p, const Vector3d& t) {
    c.node_s.push_back(s);
    c.nodes.push_back(p);
    c.tangents.push_back(t);
  };
  for (int i = 0; i <= 5; ++i) add(0.2 * i, {0.2 * i, 0.0, 0.0}, Vector3d::UnitX());
  const double half = 0.5 * d;
  for (int k = 1; k <= 8; ++k) {
    const double phi = std::numbers::pi * k / 8;  // from the bottom leg's end round to the top
    add(1.0 + half * phi, {1.0 + half * std::sin(phi), half - half * std::cos(phi), 0.0},
        {std::cos(phi), std::sin(phi), 0.0});
  }
  const double s_top = c.node_s.back();
  for (int i = 1; i <= 5; ++i) add(s_top + 0.2 * i, {1.0 - 0.2 * i, d, 0.0}, -Vector3d::UnitX());
  const std::vector<TubeProximity> found = proximities({c});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].clearance_m, d - 2.0 * r, 1e-6 * d);
  // The two points face each other across the legs or the bend, never neighbours.
  EXPECT_GT(found[0].s_b_m - found[0].s_a_m, kSelfWindowRadii * r);
  EXPECT_NEAR((found[0].p_b_W - found[0].p_a_W).norm(), d, 1e-6 * d);
}

TEST(CableProximity, NeighbouringPartsOfAStraightOrGentlyBentCableAreNoApproach) {
  // However high the threshold, a cable that never turns back has no approach to itself: the
  // window's edge, where parts pi r apart along the cable are pi r apart in space, is not one.
  TestCable line = straight({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 10, 0.05);
  line.self_below = 100.0;
  EXPECT_TRUE(proximities({line}).empty());
  const double bend = 2.0;  // a quarter circle of radius 2 m
  TestCable arc = sampled(
      uniform(0.5 * std::numbers::pi * bend, 12), 0.05,
      [&](double s) -> Vector3d {
        return {bend * std::sin(s / bend), bend * (1 - std::cos(s / bend)), 0};
      },
      [&](double s) -> Vector3d {
        return {std::cos(s / bend), std::sin(s / bend), 0};
      });
  arc.self_below = 100.0;
  EXPECT_TRUE(proximities({arc}).empty());
}

// A smooth random space curve: a random walk of directions, tangents their smoothed mean.
TestCable random_cable(std::mt19937& rng, int elements, double radius) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TestCable c;
  c.radius = radius;
  Vector3d p(u(rng), u(rng), u(rng));
  Vector3d t = Vector3d(u(rng), u(rng), u(rng)).normalized();
  double s = 0.0;
  for (int i = 0; i <= elements; ++i) {
    c.node_s.push_back(s);
    c.nodes.push_back(p);
    c.tangents.push_back(t);
    const double l = 0.1 + 0.2 * (u(rng) + 1.0);
    const Vector3d next_t = (t + 0.8 * Vector3d(u(rng), u(rng), u(rng))).normalized();
    p += 0.5 * l * (t + next_t);
    t = next_t;
    s += l;
  }
  return c;
}

Vector3d point_on(const TestCable& c, int e, double xi) {
  const double l = c.node_s[e + 1] - c.node_s[e];
  const HermiteBasis b = hermite_basis(xi, l);
  return b.value[0] * c.nodes[e] + b.value[1] * c.tangents[e] + b.value[2] * c.nodes[e + 1] +
         b.value[3] * c.tangents[e + 1];
}

// The smallest centre-line distance by dense sampling of both curves: no tree, no Newton.
double brute_force_distance(const TestCable& a, const TestCable& b, int samples) {
  std::vector<Vector3d> pa;
  std::vector<Vector3d> pb;
  for (int e = 0; e + 1 < static_cast<int>(a.nodes.size()); ++e) {
    for (int k = 0; k <= samples; ++k) pa.push_back(point_on(a, e, -1.0 + 2.0 * k / samples));
  }
  for (int e = 0; e + 1 < static_cast<int>(b.nodes.size()); ++e) {
    for (int k = 0; k <= samples; ++k) pb.push_back(point_on(b, e, -1.0 + 2.0 * k / samples));
  }
  double best = std::numeric_limits<double>::infinity();
  for (const Vector3d& x : pa) {
    for (const Vector3d& y : pb) best = std::min(best, (x - y).squaredNorm());
  }
  return std::sqrt(best);
}

// A helix of radius 0.1 m and pitch 0.05 m, three turns, sampled exactly at `elements` nodes.
TestCable helix(int elements) {
  const double radius = 0.1, pitch = 0.05,
               turn = std::hypot(2.0 * std::numbers::pi * radius, pitch);
  const double k = 2.0 * std::numbers::pi / turn;  // angle per unit arc length
  return sampled(
      uniform(3.0 * turn, elements), 0.01,
      [&](double s) -> Vector3d {
        return {radius * std::cos(k * s), radius * std::sin(k * s), pitch * s / turn};
      },
      [&](double s) -> Vector3d {
        return {-radius * k * std::sin(k * s), radius * k * std::cos(k * s), pitch / turn};
      });
}

TEST(CableProximity, AFineMeshFindsTheSameApproachAsACoarseOne) {
  // On a fine mesh nearly every pair the tree meets beyond the neighbour window is bent away
  // from the window (the distance grows away from its near ends) and is skipped unrefined; the
  // approach of one coil to the next must still be found, as on the coarse mesh.
  TestCable coarse = helix(60);
  TestCable fine = helix(1200);
  coarse.self_below = fine.self_below = 1.0;
  const std::vector<TubeProximity> a = proximities({coarse});
  const std::vector<TubeProximity> b = proximities({fine});
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  // Coils 0.05 m apart along the axis, tubes 0.02 m thick: about 0.03 m of clearance.
  EXPECT_GT(b[0].clearance_m, 0.02);
  EXPECT_LT(b[0].clearance_m, 0.05 - 0.02 + 1e-9);
  EXPECT_NEAR(b[0].clearance_m, a[0].clearance_m, 1e-6);
}

TEST(CableProximity, TreeSearchEqualsBruteForceOnRandomCables) {
  std::mt19937 rng(18);
  for (int trial = 0; trial < 12; ++trial) {
    const std::vector<TestCable> cables = {random_cable(rng, 6, 0.01), random_cable(rng, 8, 0.02),
                                           random_cable(rng, 5, 0.015)};
    const std::vector<TubeProximity> found = proximities(cables);
    ASSERT_EQ(found.size(), 3u);  // (0, 1), (0, 2), (1, 2)
    int k = 0;
    for (int a = 0; a < 3; ++a) {
      for (int b = a + 1; b < 3; ++b, ++k) {
        SCOPED_TRACE(::testing::Message() << "trial " << trial << ", cables " << a << ", " << b);
        EXPECT_EQ(found[k].cable_a, a);
        EXPECT_EQ(found[k].cable_b, b);
        const double radii = cables[a].radius + cables[b].radius;
        const double brute = brute_force_distance(cables[a], cables[b], 300) - radii;
        // The tree's points are points of the curves: never farther apart than the true
        // minimum, which dense sampling overestimates by less than 1e-5 here.
        EXPECT_LE(found[k].clearance_m, brute + 1e-12);
        EXPECT_NEAR(found[k].clearance_m, brute, 1e-5);
        EXPECT_NEAR((found[k].p_a_W - found[k].p_b_W).norm() - radii, found[k].clearance_m, 1e-12);
      }
    }
    // The same input, the same bits.
    const std::vector<TubeProximity> again = proximities(cables);
    for (size_t i = 0; i < found.size(); ++i) {
      EXPECT_EQ(again[i].clearance_m, found[i].clearance_m);
      EXPECT_EQ(again[i].s_a_m, found[i].s_a_m);
    }
    // Twice as many pieces: smaller boxes, the same minimum.
    const std::vector<TubeProximity> finer = proximities(cables, ProximitySettings{8});
    for (size_t i = 0; i < found.size(); ++i) {
      EXPECT_NEAR(finer[i].clearance_m, found[i].clearance_m, 1e-9);
    }
  }
}

TEST(CableProximity, RejectsACableItCannotRead) {
  TestCable a = straight({0, 0, 0}, {1, 0, 0}, 2, 0.01);
  TestCable b = a;
  b.radius = 0.0;
  EXPECT_THROW((void)proximities({a, b}), std::invalid_argument);
  b = a;
  b.nodes[1].x() = std::nan("");
  EXPECT_THROW((void)proximities({a, b}), std::invalid_argument);
  b = a;
  b.tangents.pop_back();
  EXPECT_THROW((void)proximities({a, b}), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim
