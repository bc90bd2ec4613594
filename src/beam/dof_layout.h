// The layout of a cable's DOF vector: the only place that knows what a node's DOFs are. Every
// room that sizes or indexes a state, residual or tangent derives it from here, so adding a DOF
// to the node changes this file and nothing else's arithmetic.
#pragma once

#include <Eigen/Core>

namespace wiresim {

// Node-major: node i owns the kDofsPerNode consecutive DOFs from node_first_dof(i): its position
// x_i (m) at kPositionOffset and its tangent t_i = dr/ds (unitless) at kTangentOffset, three
// global components each, and its twist alpha_i (rad, the roll of the cross-section about t_i,
// beam/material_triad.h) at kTwistOffset. Element e (nodes e, e+1) touches the kElementDofs
// consecutive DOFs from element_first_dof(e), so a cable's global tangent has half-bandwidth
// kHalfBandwidth whatever its length. Compile-time, so element vectors and matrices stay
// fixed-size (no heap). The torsion-free element (BeamElement) leaves the twist rows zero; the
// system holds them (solver/cable_system.h).
inline constexpr int kDofsPerNode = 7;
inline constexpr int kPositionOffset = 0;
inline constexpr int kTangentOffset = 3;
inline constexpr int kTwistOffset = 6;
inline constexpr int kNodesPerElement = 2;
inline constexpr int kElementDofs = kNodesPerElement * kDofsPerNode;
inline constexpr int kHalfBandwidth = kElementDofs - 1;

// Node-local index (0 <= index < kDofsPerNode) of component axis (0, 1, 2 = x, y, z) of the
// position or the tangent.
constexpr int local_position_dof(int axis = 0) {
  return kPositionOffset + axis;
}
constexpr int local_tangent_dof(int axis = 0) {
  return kTangentOffset + axis;
}
constexpr int local_twist_dof() {
  return kTwistOffset;
}
// Whether node-local DOF k is a position or a tangent component, or the twist.
constexpr bool is_position_dof(int k) {
  return k >= kPositionOffset && k < kPositionOffset + 3;
}
constexpr bool is_tangent_dof(int k) {
  return k >= kTangentOffset && k < kTangentOffset + 3;
}
constexpr bool is_twist_dof(int k) {
  return k == kTwistOffset;
}

// Global index of node-local DOF k of node `node`.
constexpr int node_dof(int node, int k) {
  return kDofsPerNode * node + k;
}
// Global index of the first DOF of node `node`, and of component axis of its position / tangent.
constexpr int node_first_dof(int node) {
  return node_dof(node, 0);
}
constexpr int position_dof(int node, int axis = 0) {
  return node_dof(node, local_position_dof(axis));
}
constexpr int tangent_dof(int node, int axis = 0) {
  return node_dof(node, local_tangent_dof(axis));
}
constexpr int twist_dof(int node) {
  return node_dof(node, kTwistOffset);
}
// DOFs of a cable of `nodes` nodes.
constexpr int cable_dofs(int nodes) {
  return kDofsPerNode * nodes;
}

// Global index of the first DOF of element e: its element vector is the kElementDofs DOFs from
// there (node e's, then node e+1's).
constexpr int element_first_dof(int e) {
  return node_first_dof(e);
}
// Index in the element vector of the Hermite coefficient k of beam/hermite.h (0, 1, 2, 3 = x1,
// t1, x2, t2): the first of its three components.
constexpr int element_hermite_dof(int k) {
  return kDofsPerNode * (k / 2) + (k % 2 == 0 ? kPositionOffset : kTangentOffset);
}
// Index in the element vector of the twist of element node `node` (0 or 1).
constexpr int element_twist_dof(int node) {
  return kDofsPerNode * node + kTwistOffset;
}

// Element nodal vector and matrices, and a node's block of a matrix.
using ElementVector = Eigen::Matrix<double, kElementDofs, 1>;
using ElementMatrix = Eigen::Matrix<double, kElementDofs, kElementDofs>;
using NodeMatrix = Eigen::Matrix<double, kDofsPerNode, kDofsPerNode>;

static_assert(kPositionOffset + 3 <= kDofsPerNode && kTangentOffset + 3 <= kDofsPerNode);
static_assert(kPositionOffset + 3 <= kTangentOffset || kTangentOffset + 3 <= kPositionOffset);
static_assert(kTwistOffset < kDofsPerNode && !is_position_dof(kTwistOffset) &&
              !is_tangent_dof(kTwistOffset));

}  // namespace wiresim
