// Bounding-volume hierarchy for the nearest-primitive search of a triangle mesh, and for the
// near pairs of two sets of primitives (the pieces of two cables' tubes).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "contact/aabb.h"

namespace wiresim {

struct BvhHit {
  int primitive = -1;  // -1: nothing nearer than the initial bound
  double squared_distance = std::numeric_limits<double>::infinity();
};

// An AABB tree built once over primitive boxes by median split along the longest axis of the
// box centres. Median split halves the count per level, so the depth is at most
// ceil(log2(n / kLeafSize)) + 1 and a fixed traversal stack suffices: queries never allocate.
class Bvh {
 public:
  static constexpr int kLeafSize = 4;
  static constexpr int kStackSize = 64;

  Bvh() = default;
  // Throws std::invalid_argument if boxes is empty or a box is empty or not finite.
  explicit Bvh(const std::vector<Aabb>& boxes);

  // The primitive nearest to p, given squared_distance(i) = squared distance from p to primitive
  // i. Best-first: the nearer child is descended first and a subtree is skipped when the
  // distance to its box is not below the best so far, so a query touches O(log n) leaves.
  // A start (a primitive already evaluated, e.g. the one found for a nearby point before) bounds
  // the search from the first box on; it is kept unless a primitive is strictly nearer.
  template <typename SquaredDistance>
  [[nodiscard]] BvhHit nearest(const Eigen::Vector3d& p, SquaredDistance&& squared_distance,
                               BvhHit start = {}) const;

  // Calls visit(i, j) for every pair of a primitive i of this tree and a primitive j of `other`
  // in leaves whose boxes are at most sqrt(squared_bound()) apart (0: overlapping). bound() is
  // read again before every descent, so a visitor that finds nearer pairs shrinks the search.
  // With &other == this each unordered pair of distinct primitives is visited once (i != j, in
  // either order). Deterministic order; never allocates.
  template <typename SquaredBound, typename Visit>
  void visit_near_pairs(const Bvh& other, SquaredBound&& squared_bound, Visit&& visit) const;

  // Whether box overlaps the box of some leaf (the boxes of at most kLeafSize primitives): false
  // means no primitive's box overlaps it. Never allocates.
  [[nodiscard]] bool overlaps_leaf(const Aabb& box) const;

  [[nodiscard]] const Aabb& bounds() const { return nodes_.front().box; }
  [[nodiscard]] int node_count() const { return static_cast<int>(nodes_.size()); }
  [[nodiscard]] int depth() const { return depth_; }

  // Squared distance from p to the box (0 inside): the lower bound that prunes a subtree.
  [[nodiscard]] static double squared_distance_to_box(const Eigen::Vector3d& p, const Aabb& box) {
    return (box.lo - p).cwiseMax(p - box.hi).cwiseMax(0.0).squaredNorm();
  }
  // Squared distance between two boxes (0 when they overlap).
  [[nodiscard]] static double squared_distance_between(const Aabb& a, const Aabb& b) {
    return (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0).squaredNorm();
  }

 private:
  // count > 0: leaf holding primitives_[first, first + count). count == 0: internal node whose
  // left child follows it and whose right child is at index `right` (depth-first layout).
  struct Node {
    Aabb box;
    std::int32_t right_or_first = 0;
    std::int32_t count = 0;
  };

  int build(const std::vector<Aabb>& boxes, const std::vector<Eigen::Vector3d>& centres, int first,
            int count, int depth);

  std::vector<Node> nodes_;
  std::vector<int> primitives_;
  int depth_ = 0;
};

template <typename SquaredDistance>
BvhHit Bvh::nearest(const Eigen::Vector3d& p, SquaredDistance&& squared_distance,
                    BvhHit start) const {
  BvhHit best = start;
  if (nodes_.empty()) return best;
  struct Entry {
    std::int32_t node;
    double bound;
  };
  std::array<Entry, kStackSize> stack;
  int top = 0;
  stack[top++] = {0, squared_distance_to_box(p, nodes_[0].box)};
  while (top > 0) {
    const Entry entry = stack[--top];
    // The best may have improved since this entry was pushed.
    if (entry.bound >= best.squared_distance) continue;
    const Node& node = nodes_[entry.node];
    if (node.count > 0) {
      for (int k = node.right_or_first; k < node.right_or_first + node.count; ++k) {
        const int primitive = primitives_[k];
        const double d2 = squared_distance(primitive);
        if (d2 < best.squared_distance) best = {primitive, d2};
      }
      continue;
    }
    Entry near{entry.node + 1, squared_distance_to_box(p, nodes_[entry.node + 1].box)};
    Entry far{node.right_or_first, squared_distance_to_box(p, nodes_[node.right_or_first].box)};
    if (far.bound < near.bound) std::swap(near, far);
    // Pushed last, popped first. At most depth + 1 entries are ever on the stack.
    if (far.bound < best.squared_distance) stack[top++] = far;
    if (near.bound < best.squared_distance) stack[top++] = near;
  }
  return best;
}

template <typename SquaredBound, typename Visit>
void Bvh::visit_near_pairs(const Bvh& other, SquaredBound&& squared_bound, Visit&& visit) const {
  if (nodes_.empty() || other.nodes_.empty()) return;
  const bool self = &other == this;
  struct Entry {
    std::int32_t a;
    std::int32_t b;
  };
  // A pop pushes two entries one level down one tree, or (a node with itself) three entries one
  // level down both: depth + other depth + 1 entries suffice (both depths < kStackSize).
  std::array<Entry, 4 * kStackSize + 1> stack;
  int top = 0;
  stack[top++] = {0, 0};
  while (top > 0) {
    const Entry entry = stack[--top];
    const Node& a = nodes_[entry.a];
    const Node& b = other.nodes_[entry.b];
    if (squared_distance_between(a.box, b.box) > squared_bound()) continue;
    if (self && entry.a == entry.b) {
      if (a.count > 0) {
        for (int i = a.right_or_first; i < a.right_or_first + a.count; ++i) {
          for (int j = i + 1; j < a.right_or_first + a.count; ++j) {
            visit(primitives_[i], primitives_[j]);
          }
        }
        continue;
      }
      const std::int32_t left = entry.a + 1;
      const std::int32_t right = a.right_or_first;
      stack[top++] = {left, right};
      stack[top++] = {right, right};
      stack[top++] = {left, left};
      continue;
    }
    if (a.count > 0 && b.count > 0) {
      for (int i = a.right_or_first; i < a.right_or_first + a.count; ++i) {
        for (int j = b.right_or_first; j < b.right_or_first + b.count; ++j) {
          visit(primitives_[i], other.primitives_[j]);
        }
      }
      continue;
    }
    // Descend the larger box (the leaf never), so both trees shrink at the same pace.
    const bool split_a =
        b.count > 0 || (a.count == 0 && a.box.extent().sum() >= b.box.extent().sum());
    Entry near = split_a ? Entry{entry.a + 1, entry.b} : Entry{entry.a, entry.b + 1};
    Entry far = split_a ? Entry{a.right_or_first, entry.b} : Entry{entry.a, b.right_or_first};
    const auto distance = [&](const Entry& e) {
      return squared_distance_between(nodes_[e.a].box, other.nodes_[e.b].box);
    };
    if (distance(far) < distance(near)) std::swap(near, far);
    stack[top++] = far;
    stack[top++] = near;  // popped first
  }
}

}  // namespace wiresim
