// The discretised cable: mesh, DOF numbering and elements.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "beam/beam_element.h"
#include "beam/dof_layout.h"
#include "beam/gauss_legendre.h"
#include "beam/section.h"
#include "beam/torsion_element.h"

namespace wiresim {

// A cable of reference length L split into elements, DOFs laid out as in beam/dof_layout.h.
// With a torsional stiffness GJ the elements are Kirchhoff rods with torsion (TorsionElement);
// without, the torsion-free rod of the source thesis (BeamElement), whose twist DOFs carry nothing.
// Invariant: node arc lengths 0 = s_0 < s_1 < ... < s_n = L.
class CableModel {
 public:
  // `elements` equal elements.
  CableModel(const Section& section, double length_m, int elements, int gauss_points = 6,
             AxialStrain axial_strain = AxialStrain::kMinimallyConstrained,
             std::optional<double> torsional_stiffness_Nm2 = std::nullopt);
  // Nodes at the given reference arc lengths (a mesh with a node at every clamp, see
  // job/cable_mesh.h). Throws std::invalid_argument unless they increase strictly from 0, or for
  // a torsional stiffness that is not positive.
  CableModel(const Section& section, std::vector<double> node_s_m, int gauss_points = 6,
             AxialStrain axial_strain = AxialStrain::kMinimallyConstrained,
             std::optional<double> torsional_stiffness_Nm2 = std::nullopt);

  // Whether the elements carry torsion (a torsional stiffness was given).
  [[nodiscard]] bool torsion() const { return !torsion_elements_.empty(); }
  // GJ, N m^2; 0 for the torsion-free model.
  [[nodiscard]] double torsional_stiffness() const { return torsional_stiffness_Nm2_; }
  // Element e with torsion; only when torsion().
  [[nodiscard]] const TorsionElement& torsion_element(int e) const { return torsion_elements_[e]; }
  [[nodiscard]] const Section& section() const { return section_; }
  [[nodiscard]] double length() const { return length_m_; }
  [[nodiscard]] int elements() const { return static_cast<int>(elements_.size()); }
  [[nodiscard]] int nodes() const { return elements() + 1; }
  [[nodiscard]] int dofs() const { return cable_dofs(nodes()); }
  [[nodiscard]] double element_length(int e) const { return node_s_[e + 1] - node_s_[e]; }
  [[nodiscard]] double shortest_element_length() const { return shortest_; }
  [[nodiscard]] double mean_element_length() const { return length_m_ / elements(); }
  [[nodiscard]] const BeamElement& element(int e) const { return elements_[e]; }
  // Reference arc length of node i, m.
  [[nodiscard]] double node_s(int node) const { return node_s_[node]; }
  [[nodiscard]] const std::vector<double>& node_arc_lengths() const { return node_s_; }
  // Reference arc length of the point xi of element e, m.
  [[nodiscard]] double element_s(int e, double xi) const {
    return node_s_[e] + 0.5 * (1.0 + xi) * element_length(e);
  }
  // The node nearest to arc length s (the lower one of a tie).
  [[nodiscard]] int nearest_node(double s_m) const;

  // The element nodal vector q (Hermite coefficients x1, t1, x2, t2) of element e in the global
  // state u.
  [[nodiscard]] static ElementVector element_dofs(const Eigen::VectorXd& u, int e) {
    return u.segment<kElementDofs>(element_first_dof(e));
  }

  // The straight, unstressed, untwisted configuration from start_W along unit direction_W.
  [[nodiscard]] Eigen::VectorXd straight_state(const Vec3& start_W, const Vec3& direction_W) const;

 private:
  Section section_;
  double length_m_;
  std::vector<double> node_s_;
  double shortest_;
  std::vector<BeamElement> elements_;
  double torsional_stiffness_Nm2_ = 0.0;
  std::vector<TorsionElement> torsion_elements_;  // empty for the torsion-free model
};

}  // namespace wiresim
