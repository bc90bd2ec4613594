// The discretised cable: mesh, DOF numbering and elements.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "beam/beam_element.h"
#include "beam/dof_layout.h"
#include "beam/gauss_legendre.h"
#include "beam/section.h"

namespace wiresim {

// A cable of reference length length_m split into `elements` equal elements, DOFs laid out as in
// beam/dof_layout.h.
class CableModel {
 public:
  CableModel(const Section& section, double length_m, int elements, int gauss_points = 6,
             AxialStrain axial_strain = AxialStrain::kMinimallyConstrained);

  [[nodiscard]] const Section& section() const { return section_; }
  [[nodiscard]] double length() const { return length_m_; }
  [[nodiscard]] int elements() const { return static_cast<int>(elements_.size()); }
  [[nodiscard]] int nodes() const { return elements() + 1; }
  [[nodiscard]] int dofs() const { return kDofsPerNode * nodes(); }
  [[nodiscard]] double element_length() const { return length_m_ / elements(); }
  [[nodiscard]] const BeamElement& element(int e) const { return elements_[e]; }
  // Reference arc length of node i, m.
  [[nodiscard]] double node_s(int node) const { return node * element_length(); }
  // Reference arc length of the point xi of element e, m.
  [[nodiscard]] double element_s(int e, double xi) const {
    return (e + 0.5 * (1.0 + xi)) * element_length();
  }

  // The element nodal vector q = [x1, t1, x2, t2] of element e in the global state u.
  [[nodiscard]] static Vec12 element_dofs(const Eigen::VectorXd& u, int e) {
    return u.segment<12>(kDofsPerNode * e);
  }

  // The straight, unstressed configuration from start_W along unit direction_W.
  [[nodiscard]] Eigen::VectorXd straight_state(const Vec3& start_W, const Vec3& direction_W) const;

 private:
  Section section_;
  double length_m_;
  std::vector<BeamElement> elements_;
};

}  // namespace wiresim
