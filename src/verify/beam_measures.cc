#include "verify/beam_measures.h"

#include <algorithm>
#include <cmath>

namespace wiresim {

Vec3 position_at(const CableModel& model, const Eigen::VectorXd& u, double s_m) {
  const std::vector<double>& nodes = model.node_arc_lengths();
  const int e = std::clamp(
      static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), s_m) - nodes.begin()) - 1, 0,
      model.elements() - 1);
  const double h = model.element_length(e);
  const double xi = 2.0 * (s_m - model.node_s(e)) / h - 1.0;
  return interpolate_position(CableModel::element_dofs(u, e), hermite_basis(xi, h));
}

double relative_l2_error(const CableModel& model, const Eigen::VectorXd& u,
                         const std::function<Vec3(double s_m)>& reference, double u_max_m) {
  const GaussRule rule = gauss_legendre(10);
  double sum = 0.0;
  for (int e = 0; e < model.elements(); ++e) {
    const double h = model.element_length(e);
    const ElementVector q = CableModel::element_dofs(u, e);
    for (int g = 0; g < rule.count; ++g) {
      const double s = model.element_s(e, rule.points[g]);
      const Vec3 diff = interpolate_position(q, hermite_basis(rule.points[g], h)) - reference(s);
      sum += rule.weights[g] * 0.5 * h * diff.squaredNorm();
    }
  }
  return std::sqrt(sum / model.length()) / u_max_m;
}

}  // namespace wiresim
