// The discrete equilibrium equations of one cable: residual and tangent of its total energy.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "beam/material_triad.h"
#include "solver/band_matrix.h"
#include "solver/cable_model.h"
#include "solver/loads.h"

namespace wiresim {

class PenaltyContact;

// Where save_references() keeps a copy of the history: the step controller's (the state a failed
// sub-step returns to) and, nested inside a step, the path follower's (its last path point).
enum class HistorySlot { kStep = 0, kPath = 1 };

// Residual r(u) = F_internal(u) + F_contact(u) + F_moment(u) - F_dead, the gradient of the total
// potential energy() of the cable at the current loads and body poses; tangent K(u) = dr/du,
// symmetric, half-bandwidth kHalfBandwidth. All in global coordinates; constraints are the solver's
// business.
//
// Twist: with a torsion model the state's twist DOFs are measured from per-node reference triads
// (beam/material_triad.h), history data kept here. They start as the twist-free frame of a state
// (reset_references) and move with the tangents (update_references, which changes no physical
// triad); a caller that restores an earlier state restores them too (save_references,
// restore_references). For the torsion-free model the twist rows are decoupled: a spring
// EI / h alpha^2 / 2 per node that holds every twist DOF at 0 (where the states start), so they
// never move and change none of the other rows.
//
// Point moments: the torsion-free model keeps the tangent law of solver/loads.h. The torsion model
// applies the triad law of solver/triad_moment.h: potential -|M| psi, psi the twist about the
// moment's axis of Lambda Lambda_0^T, Lambda_0 the node's triad in the state given to
// reset_references (the identity before the first call), i.e. the moment is exactly M in the
// start state. psi is continued past +-pi by tracking: update_references (every Newton
// iteration) unwraps it against its last tracked value, and save/restore_references keep it with
// the reference triads. set_loads keeps the tracking while the moments' nodes and directions stay
// (a load factor changes only their size) and starts it afresh otherwise.
class CableSystem {
 public:
  explicit CableSystem(const CableModel& model);

  [[nodiscard]] const CableModel& model() const { return model_; }

  // Reference triads: the twist-free frame along u (node 0's director normal to its tangent,
  // carried from node to node by smallest rotation), with every twist DOF of u set to 0.
  void reset_references(Eigen::VectorXd& u);
  // Moves every reference triad to the current nodal tangent of u (no allocation). Throws
  // std::domain_error for a tangent that turned antiparallel to its reference since the last call.
  void update_references(const Eigen::VectorXd& u);
  // Also the contact's augmented-Lagrangian multipliers, history data like the triads.
  void save_references(HistorySlot slot = HistorySlot::kStep);
  void restore_references(HistorySlot slot = HistorySlot::kStep);
  [[nodiscard]] const std::vector<ReferenceTriad>& references() const { return references_; }
  // The physical cross-section triad of node i (columns: unit tangent, directors d1, d2), for the
  // torsion model; the twist-free frame of reset_references for the torsion-free one.
  [[nodiscard]] Mat3 nodal_triad(const Eigen::VectorXd& u, int node) const;

  // Loads at load factor `factor`. Integrates the dead loads once, so Newton iterations within a
  // step only read them. Call it before every step whose loads change.
  void set_loads(const Loads& loads, double factor);
  // Contact term, or nullptr for none. The object must outlive its use here.
  void set_contact(PenaltyContact* contact) { contact_ = contact; }
  [[nodiscard]] PenaltyContact* contact() const { return contact_; }

  // Residual into residual (sized dofs()); tangent into tangent when not null. Never allocates.
  void assemble(const Eigen::VectorXd& u, Eigen::VectorXd& residual, SymmetricBandMatrix* tangent);

  // Total potential energy, J (for tests and line searches).
  [[nodiscard]] double energy(const Eigen::VectorXd& u) const;

  // Consistent nodal load vector of the dead loads at the current factor.
  [[nodiscard]] const Eigen::VectorXd& dead_load() const { return dead_load_; }

 private:
  // The spring of the torsion-free model's twist DOFs, N m / rad.
  [[nodiscard]] double decoupled_twist_stiffness() const;
  // psi of moment k of the triad law, unwrapped against its tracked value when there is one.
  [[nodiscard]] double moment_angle(const Eigen::VectorXd& u, size_t k) const;

  const CableModel& model_;
  Eigen::VectorXd dead_load_;
  std::vector<PointMoment> moments_;                             // scaled by the load factor
  std::vector<RetractionPull> pulls_;                            // scaled by the load factor
  std::vector<ReferenceTriad> references_;                       // per node
  std::array<std::vector<ReferenceTriad>, 2> saved_references_;  // per HistorySlot
  // Triad law (torsion model): Lambda_0 per node, the unscaled moments, their unit axes and signed
  // sizes at the current factor, and the tracked psi per moment (NaN: not yet tracked).
  std::vector<Mat3> initial_triads_;
  std::vector<PointMoment> unscaled_moments_;
  std::vector<Vec3> moment_axes_;
  std::vector<double> moment_sizes_;
  std::vector<double> moment_angles_;
  std::array<std::vector<double>, 2> saved_moment_angles_;
  PenaltyContact* contact_ = nullptr;
};

}  // namespace wiresim
