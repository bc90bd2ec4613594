// Prescribed DOFs: clamps, pins and single DOFs, at any node, in any direction.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "beam/beam_element.h"
#include "beam/dof_layout.h"
#include "solver/sliding.h"

namespace wiresim {

// The constraint of one node. Each node's position and tangent are expressed in their own
// orthonormal bases (columns of position_basis / tangent_basis), so a clamp with direction e is
// "tangent components along b1 and b2 are zero, the one along e is free" with basis {e, b1, b2}.
// The bases are local to the node, so the band of the global matrix is kept.
//
// Local DOF k of the node (0 <= k < kDofsPerNode, laid out as in beam/dof_layout.h): position
// components in position_basis, tangent components in tangent_basis, the twist as it is.
// prescribed[k] marks a DOF whose value is value[k] -- for the twist, as twist_hold says.
struct NodeConstraint {
  // How a prescribed twist is held. kValue: alpha = value[kTwistOffset]. kKeep: alpha stays as it
  // is (no increment; the gauge of a cable whose roll nothing holds, which would otherwise turn
  // freely). kDirector: the cross-section turns about the tangent until its first director
  // points along director_W (its part normal to the tangent): a clamp holding the roll. The
  // twist DOF is measured from history data (solver/cable_system.h), so a physical target is
  // the one a moving clamp can give.
  enum class TwistHold { kValue, kKeep, kDirector };
  Mat3 position_basis = Mat3::Identity();
  Mat3 tangent_basis = Mat3::Identity();
  std::array<bool, kDofsPerNode> prescribed{};
  std::array<double, kDofsPerNode> value{};
  // A clamp: Newton starts the step by turning the nodal tangent to the (new) direction,
  // tangent_basis.col(0), keeping its magnitude.
  bool clamp_direction = false;
  TwistHold twist_hold = TwistHold::kValue;
  Vec3 director_W = Vec3::Zero();

  [[nodiscard]] bool any() const {
    for (bool p : prescribed) {
      if (p) return true;
    }
    return false;
  }
};

// Constraints of all nodes of one cable for one step. Reassigned every step when attachments move.
class Constraints {
 public:
  explicit Constraints(int nodes = 0) : nodes_(static_cast<size_t>(nodes)) {}

  [[nodiscard]] int nodes() const { return static_cast<int>(nodes_.size()); }
  [[nodiscard]] const NodeConstraint& node(int i) const { return nodes_[i]; }
  NodeConstraint& node(int i) { return nodes_[i]; }

  // Position p_W and tangent direction direction_W prescribed; tangent magnitude free.
  void clamp(int node, const Vec3& p_W, const Vec3& direction_W);
  // Position prescribed, tangent free.
  void pin(int node, const Vec3& p_W);
  // On the line through p_W along direction_W, free to move along it, tangent direction along it
  // (tangent magnitude free): a cable end on a retraction device's rail.
  void rail(int node, const Vec3& p_W, const Vec3& direction_W);
  // In addition to a clamp (after clamp()): the roll of the cross-section, its first director
  // along director_W (normal to the clamp direction; its tangential part is ignored). Throws
  // std::invalid_argument when director_W is (nearly) along the clamp direction or not finite.
  void hold_roll(int node, const Vec3& director_W);
  // In addition to any constraint: the twist DOF keeps its current value.
  void keep_twist(int node);
  // Node-local DOF `dof` (0 <= dof < kDofsPerNode, e.g. local_tangent_dof(2) for t_z) prescribed,
  // in the node's current bases: call it only for nodes whose bases are the identity (no clamp at
  // that node).
  void fix_dof(int node, int dof, double value);
  // Removes every constraint of the node.
  void release(int node) { nodes_[node] = NodeConstraint{}; }

  // Sliding attachments (solver/sliding.h): the cable passes through these points at arc lengths
  // that are unknowns of the solve. Their number stays fixed over a run once set.
  [[nodiscard]] int sliding_count() const { return static_cast<int>(sliding_.size()); }
  void set_sliding_count(int count) { sliding_.resize(static_cast<size_t>(count)); }
  [[nodiscard]] const SlidingConstraint& sliding(int k) const { return sliding_[k]; }
  SlidingConstraint& sliding(int k) { return sliding_[k]; }

 private:
  std::vector<NodeConstraint> nodes_;
  std::vector<SlidingConstraint> sliding_;
};

// An orthonormal right-handed basis {e, b1, b2} (as matrix columns) with e = direction
// normalised. Deterministic; b1 and b2 only span the plane normal to e, which is all a clamp needs.
Mat3 basis_from_direction(const Vec3& direction);

}  // namespace wiresim
