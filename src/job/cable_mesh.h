// The finite-element mesh of a cable: where its nodes are.
#pragma once

#include <vector>

#include "job/job.h"

namespace wiresim {

// Reference arc lengths of the cable's nodes, 0 ... length: a node at every attachment's s
// (where the clamp acts, exactly) and at every point load's s (where it acts, exactly; within
// 1 µm of another such node it shares that node), and the job's element count spread over the
// spans between them so that the longest element is as short as it can be (elements are as even
// as the attachments and loads allow). Throws std::invalid_argument naming the cable when there
// are fewer elements than spans.
[[nodiscard]] std::vector<double> cable_node_s(const CableSpec& cable);

// The node of every attachment (in the cable's order) in a mesh from cable_node_s().
[[nodiscard]] std::vector<int> attachment_nodes(const CableSpec& cable,
                                                const std::vector<double>& node_s);

// The number of spans the attachments and point loads cut the cable into (free ends included):
// the fewest elements a mesh can have.
[[nodiscard]] int cable_spans(const CableSpec& cable);

}  // namespace wiresim
