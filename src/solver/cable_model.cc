#include "solver/cable_model.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace wiresim {

namespace {

std::vector<double> uniform_nodes(double length_m, int elements) {
  if (!(length_m > 0.0)) throw std::invalid_argument("cable: length must be positive");
  if (elements < 1) throw std::invalid_argument("cable: at least one element is needed");
  std::vector<double> s(static_cast<size_t>(elements) + 1);
  for (int i = 0; i <= elements; ++i) s[i] = length_m * i / elements;
  return s;
}

}  // namespace

CableModel::CableModel(const Section& section, double length_m, int elements, int gauss_points,
                       AxialStrain axial_strain, std::optional<double> torsional_stiffness_Nm2)
    : CableModel(section, uniform_nodes(length_m, elements), gauss_points, axial_strain,
                 torsional_stiffness_Nm2) {}

CableModel::CableModel(const Section& section, std::vector<double> node_s_m, int gauss_points,
                       AxialStrain axial_strain, std::optional<double> torsional_stiffness_Nm2)
    : section_(section), node_s_(std::move(node_s_m)) {
  if (node_s_.size() < 2 || node_s_.front() != 0.0) {
    throw std::invalid_argument("cable: the nodes must start at s = 0 and make an element");
  }
  length_m_ = node_s_.back();
  shortest_ = length_m_;
  const GaussRule rule = gauss_legendre(gauss_points);
  elements_.reserve(node_s_.size() - 1);
  for (size_t e = 0; e + 1 < node_s_.size(); ++e) {
    const double h = node_s_[e + 1] - node_s_[e];
    if (!(h > 0.0)) throw std::invalid_argument("cable: node arc lengths must increase");
    shortest_ = std::min(shortest_, h);
    elements_.emplace_back(section, h, rule, axial_strain);
  }
  if (torsional_stiffness_Nm2) {
    torsional_stiffness_Nm2_ = *torsional_stiffness_Nm2;
    torsion_elements_.reserve(elements_.size());
    for (int e = 0; e < elements(); ++e) {
      torsion_elements_.emplace_back(section, torsional_stiffness_Nm2_, element_length(e), rule,
                                     axial_strain);
    }
  }
}

int CableModel::nearest_node(double s_m) const {
  const auto above = std::lower_bound(node_s_.begin(), node_s_.end(), s_m);
  if (above == node_s_.begin()) return 0;
  if (above == node_s_.end()) return nodes() - 1;
  const auto below = above - 1;
  return static_cast<int>((s_m - *below <= *above - s_m ? below : above) - node_s_.begin());
}

Eigen::VectorXd CableModel::straight_state(const Vec3& start_W, const Vec3& direction_W) const {
  const Vec3 e = direction_W.normalized();
  Eigen::VectorXd u(dofs());
  for (int i = 0; i < nodes(); ++i) {
    u.segment<3>(position_dof(i)) = start_W + node_s(i) * e;
    u.segment<3>(tangent_dof(i)) = e;
    u[twist_dof(i)] = 0.0;
  }
  return u;
}

}  // namespace wiresim
