#include "job/cable_mesh.h"

#include <algorithm>
#include <stdexcept>

namespace wiresim {

namespace {

// 0, every attachment's s, L: strictly increasing.
std::vector<double> span_ends(const CableSpec& cable) {
  std::vector<double> breaks{0.0};
  for (const AttachmentSpec& a : cable.attachments) {
    if (a.s_m > breaks.back()) breaks.push_back(a.s_m);
  }
  if (cable.length_m > breaks.back()) breaks.push_back(cable.length_m);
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
