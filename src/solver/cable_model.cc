#include "solver/cable_model.h"

#include <stdexcept>

namespace wiresim {

CableModel::CableModel(const Section& section, double length_m, int elements, int gauss_points,
                       AxialStrain axial_strain)
    : section_(section), length_m_(length_m) {
  if (!(length_m > 0.0)) throw std::invalid_argument("cable: length must be positive");
  if (elements < 1) throw std::invalid_argument("cable: at least one element is needed");
  const GaussRule rule = gauss_legendre(gauss_points);
  elements_.reserve(static_cast<size_t>(elements));
  for (int e = 0; e < elements; ++e) elements_.emplace_back(section, length_m / elements, rule, axial_strain);
}

Eigen::VectorXd CableModel::straight_state(const Vec3& start_W, const Vec3& direction_W) const {
  const Vec3 e = direction_W.normalized();
  Eigen::VectorXd u(dofs());
  for (int i = 0; i < nodes(); ++i) {
    u.segment<3>(kDofsPerNode * i) = start_W + node_s(i) * e;
    u.segment<3>(kDofsPerNode * i + 3) = e;
  }
  return u;
}

}  // namespace wiresim
