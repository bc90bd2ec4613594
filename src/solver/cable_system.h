// The discrete equilibrium equations of one cable: residual and tangent of its total energy.
#pragma once

#include <Eigen/Core>

#include "solver/band_matrix.h"
#include "solver/cable_model.h"
#include "solver/loads.h"

namespace wiresim {

class PenaltyContact;

// Residual r(u) = F_internal(u) + F_contact(u) + F_moment(u) - F_dead, the gradient of the total
// potential energy() of the cable at the current loads and body poses; tangent K(u) = dr/du,
// symmetric, half-bandwidth kHalfBandwidth. All in global coordinates; constraints are the solver's
// business.
class CableSystem {
 public:
  explicit CableSystem(const CableModel& model);

  [[nodiscard]] const CableModel& model() const { return model_; }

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
  const CableModel& model_;
  Eigen::VectorXd dead_load_;
  std::vector<PointMoment> moments_;  // scaled by the load factor
  PenaltyContact* contact_ = nullptr;
};

}  // namespace wiresim
