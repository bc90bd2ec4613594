#include "job/cable_mesh.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "job/bounds.h"

namespace wiresim {

namespace {

// 0, every attachment's s, every point load's s, L: strictly increasing. A point load closer
// than the loader's smallest spacing (1 µm, bounds::kMinSize_m) to another break shares its node:
// an element that short would only make the stiffness ill-conditioned.
std::vector<double> span_ends(const CableSpec& cable) {
  std::vector<double> breaks{0.0, cable.length_m};
  for (const AttachmentSpec& a : cable.attachments) breaks.push_back(a.s_m);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  std::vector<double> loads;
  for (const PointLoadSpec& p : cable.point_loads) loads.push_back(p.s_m);
  std::sort(loads.begin(), loads.end());
  for (const double s : loads) {
    const auto next = std::lower_bound(breaks.begin(), breaks.end(), s);
    const bool near_next = next != breaks.end() && *next - s < job_detail::bounds::kMinSize_m;
    const bool near_previous =
        next != breaks.begin() && s - *std::prev(next) < job_detail::bounds::kMinSize_m;
    if (!near_next && !near_previous) breaks.insert(next, s);
  }
  return breaks;
}

}  // namespace

std::vector<int> attachment_nodes(const CableSpec& cable, const std::vector<double>& node_s) {
  std::vector<int> nodes;
  for (const AttachmentSpec& a : cable.attachments) {
    nodes.push_back(
        static_cast<int>(std::lower_bound(node_s.begin(), node_s.end(), a.s_m) - node_s.begin()));
  }
  return nodes;
}

int cable_spans(const CableSpec& cable) {
  return static_cast<int>(span_ends(cable).size()) - 1;
}

std::vector<double> cable_node_s(const CableSpec& cable) {
  const std::vector<double> breaks = span_ends(cable);
  const size_t spans = breaks.size() - 1;
  if (cable.elements < static_cast<int>(spans)) {
    throw std::invalid_argument("cable '" + cable.name + "': " + std::to_string(cable.elements) +
                                " element(s) for " + std::to_string(spans) +
                                " spans between its attachments and ends; use more elements");
  }
  // Greedy: each further element goes to the span whose elements are longest now (the first of
  // equals), which minimises the longest element.
  std::vector<int> count(spans, 1);
  for (int extra = cable.elements - static_cast<int>(spans); extra > 0; --extra) {
    size_t longest = 0;
    for (size_t k = 1; k < spans; ++k) {
      const double h_k = (breaks[k + 1] - breaks[k]) / count[k];
      const double h_longest = (breaks[longest + 1] - breaks[longest]) / count[longest];
      if (h_k > h_longest) longest = k;
    }
    ++count[longest];
  }
  std::vector<double> nodes{0.0};
  for (size_t k = 0; k < spans; ++k) {
    for (int i = 1; i < count[k]; ++i) {
      nodes.push_back(breaks[k] + (breaks[k + 1] - breaks[k]) * i / count[k]);
    }
    nodes.push_back(breaks[k + 1]);  // the break itself, exactly
  }
  return nodes;
}

}  // namespace wiresim
