#include "contact/bvh.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace wiresim {

Bvh::Bvh(const std::vector<Aabb>& boxes) {
  if (boxes.empty()) throw std::invalid_argument("Bvh: no primitives");
  if (boxes.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 2)) {
    throw std::invalid_argument("Bvh: too many primitives");
  }
  std::vector<Eigen::Vector3d> centres;
  centres.reserve(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Aabb& b = boxes[i];
    if (b.empty() || !b.lo.allFinite() || !b.hi.allFinite()) {
      throw std::invalid_argument("Bvh: box of primitive " + std::to_string(i) +
                                  " is empty or not finite");
    }
    centres.push_back(b.center());
  }
  primitives_.resize(boxes.size());
  std::iota(primitives_.begin(), primitives_.end(), 0);
  nodes_.reserve(2 * boxes.size() / kLeafSize + 1);
  build(boxes, centres, 0, static_cast<int>(boxes.size()), 1);
  // Median split bounds the depth by ~log2(n); this guards the fixed traversal stack anyway.
  if (depth_ >= kStackSize) throw std::logic_error("Bvh: tree deeper than the traversal stack");
}

int Bvh::build(const std::vector<Aabb>& boxes, const std::vector<Eigen::Vector3d>& centres,
               int first, int count, int depth) {
  depth_ = std::max(depth_, depth);
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb box;
  Aabb centre_box;
  for (int k = first; k < first + count; ++k) {
    box.extend(boxes[primitives_[k]]);
    centre_box.extend(centres[primitives_[k]]);
  }
  nodes_[index].box = box;
  if (count <= kLeafSize) {
    nodes_[index].right_or_first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  centre_box.extent().maxCoeff(&axis);
  const int half = count / 2;
  const auto begin = primitives_.begin() + first;
  std::nth_element(begin, begin + half, begin + count,
                   [&](int i, int j) { return centres[i][axis] < centres[j][axis]; });
  build(boxes, centres, first, half, depth + 1);  // lands at index + 1
  const int right = build(boxes, centres, first + half, count - half, depth + 1);
  nodes_[index].right_or_first = right;
  return index;
}

bool Bvh::overlaps_leaf(const Aabb& box) const {
  if (nodes_.empty()) return false;
  std::array<std::int32_t, kStackSize> stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!node.box.overlaps(box)) continue;
    if (node.count > 0) return true;
    const std::int32_t self = static_cast<std::int32_t>(&node - nodes_.data());
    // At most depth + 1 entries: each level pushes two and pops one.
    stack[top++] = node.right_or_first;
    stack[top++] = self + 1;
  }
  return false;
}

}  // namespace wiresim
