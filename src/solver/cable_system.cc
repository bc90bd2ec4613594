#include "solver/cable_system.h"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "beam/dof_layout.h"
#include "contact/penalty_contact.h"
#include "solver/triad_moment.h"

namespace wiresim {
namespace {

// Angle of t about axis, measured in the plane normal to the axis, and its first and second
// derivatives with respect to t. phi = atan2(t.u2, t.u1) for an orthonormal {u1, u2, axis}.
struct AxisAngle {
  double phi;
  Vec3 gradient;
  Mat3 hessian;
};

AxisAngle axis_angle(const Vec3& t, const Vec3& axis_unit) {
  Eigen::Index k = 0;
  axis_unit.cwiseAbs().minCoeff(&k);
  const Vec3 u1 = axis_unit.cross(Vec3::Unit(k)).normalized();
  const Vec3 u2 = axis_unit.cross(u1);
  const double p = t.dot(u1);
  const double q = t.dot(u2);
  const double rho2 = p * p + q * q;
  AxisAngle a{};
  a.phi = std::atan2(q, p);
  if (rho2 == 0.0) {  // tangent along the axis: the angle is undefined; no stiffness
    a.gradient.setZero();
    a.hessian.setZero();
    return a;
  }
  a.gradient = (p * u2 - q * u1) / rho2;
  const Mat3 sym = u1 * u2.transpose() + u2 * u1.transpose();
  const Mat3 diff = u1 * u1.transpose() - u2 * u2.transpose();
  a.hessian = ((q * q - p * p) * sym + 2.0 * p * q * diff) / (rho2 * rho2);
  return a;
}

}  // namespace

CableSystem::CableSystem(const CableModel& model)
    : model_(model),
      dead_load_(Eigen::VectorXd::Zero(model.dofs())),
      references_(static_cast<size_t>(model.nodes()), ReferenceTriad{Vec3::UnitX(), Vec3::UnitY()}),
      saved_references_{references_, references_},
      initial_triads_(static_cast<size_t>(model.nodes()), Mat3::Identity()) {}

double CableSystem::decoupled_twist_stiffness() const {
  return model_.section().bending_stiffness_Nm2 / model_.mean_element_length();
}

void CableSystem::reset_references(Eigen::VectorXd& u) {
  Vec3 director = Vec3::Zero();
  for (int i = 0; i < model_.nodes(); ++i) {
    const Vec3 unit = u.segment<3>(tangent_dof(i)).normalized();
    if (i == 0 || !smallest_rotation_defined(references_[i - 1].tangent_W, unit)) {
      director = unit.unitOrthogonal();
    } else {
      director = transported_reference(unit, references_[i - 1]).director_W;
    }
    references_[i] = {unit, director};
    u[twist_dof(i)] = 0.0;
    initial_triads_[i] = triad_matrix(references_[i]);
  }
  saved_references_ = {references_, references_};
  moment_angles_.assign(moment_angles_.size(), std::numeric_limits<double>::quiet_NaN());
  saved_moment_angles_ = {moment_angles_, moment_angles_};
}

void CableSystem::save_references(HistorySlot slot) {
  const auto k = static_cast<size_t>(slot);
  saved_references_[k] = references_;
  saved_moment_angles_[k] = moment_angles_;
  if (contact_ != nullptr) contact_->save_multipliers(k);
}

void CableSystem::restore_references(HistorySlot slot) {
  const auto k = static_cast<size_t>(slot);
  references_ = saved_references_[k];
  moment_angles_ = saved_moment_angles_[k];
  if (contact_ != nullptr) contact_->restore_multipliers(k);
}

void CableSystem::update_references(const Eigen::VectorXd& u) {
  if (!model_.torsion()) return;
  for (int i = 0; i < model_.nodes(); ++i) {
    references_[i] = transported_reference(u.segment<3>(tangent_dof(i)), references_[i]);
  }
  for (size_t k = 0; k < moment_angles_.size(); ++k) moment_angles_[k] = moment_angle(u, k);
}

double CableSystem::moment_angle(const Eigen::VectorXd& u, size_t k) const {
  const int node = unscaled_moments_[k].node;
  const Mat3 rotation = nodal_triad(u, node) * initial_triads_[node].transpose();
  const double psi = twist_angle_about<double>(rotation, moment_axes_[k]);
  return std::isnan(moment_angles_[k]) ? psi : unwrapped_near(psi, moment_angles_[k]);
}

Mat3 CableSystem::nodal_triad(const Eigen::VectorXd& u, int node) const {
  const double twist = model_.torsion() ? u[twist_dof(node)] : 0.0;
  return wiresim::nodal_triad(u.segment<3>(tangent_dof(node)), twist, references_[node]);
}

void CableSystem::set_loads(const Loads& loads, double factor) {
  dead_load_.setZero();
  for (const LineLoad& load : loads.line_loads) {
    for (int e = 0; e < model_.elements(); ++e) {
      const BeamElement& element = model_.element(e);
      const GaussRule& rule = element.rule();
      const double jacobian = 0.5 * element.length();
      for (int g = 0; g < rule.count; ++g) {
        const HermiteBasis& b = element.basis_at_gauss_point(g);
        const Vec3 f = load.force_per_length_N_m(model_.element_s(e, rule.points[g]));
        for (int k = 0; k < kHermiteShapes; ++k) {
          dead_load_.segment<3>(element_first_dof(e) + element_hermite_dof(k)) +=
              factor * rule.weights[g] * jacobian * b.value[k] * f;
        }
      }
    }
  }
  for (const PointForce& force : loads.point_forces) {
    dead_load_.segment<3>(position_dof(force.node)) += factor * force.force_N;
  }
  moments_ = loads.point_moments;
  for (PointMoment& m : moments_) m.moment_Nm *= factor;
  pulls_ = loads.pulls;
  for (RetractionPull& pull : pulls_) {
    pull.pull_N *= factor;
    pull.rate_N_m *= factor;
  }
  // Triad law: same nodes and directions keep the tracked angles.
  bool same = loads.point_moments.size() == unscaled_moments_.size();
  for (size_t k = 0; same && k < unscaled_moments_.size(); ++k) {
    const PointMoment& now = loads.point_moments[k];
    const PointMoment& before = unscaled_moments_[k];
    same = now.node == before.node &&
           (now.moment_Nm.norm() == 0.0) == (before.moment_Nm.norm() == 0.0) &&
           now.moment_Nm.cross(before.moment_Nm).norm() <=
               1e-14 * now.moment_Nm.norm() * before.moment_Nm.norm() &&
           now.moment_Nm.dot(before.moment_Nm) >= 0.0;
  }
  if (!same) {
    unscaled_moments_ = loads.point_moments;
    moment_axes_.clear();
    for (const PointMoment& m : unscaled_moments_) {
      const double size = m.moment_Nm.norm();
      moment_axes_.push_back(size > 0.0 ? Vec3(m.moment_Nm / size) : Vec3::UnitX());
    }
    moment_angles_.assign(unscaled_moments_.size(), std::numeric_limits<double>::quiet_NaN());
    saved_moment_angles_ = {moment_angles_, moment_angles_};
  }
  moment_sizes_.clear();
  for (const PointMoment& m : loads.point_moments)
    moment_sizes_.push_back(factor * m.moment_Nm.norm());
}

void CableSystem::assemble(const Eigen::VectorXd& u, Eigen::VectorXd& residual,
                           SymmetricBandMatrix* tangent) {
  residual = -dead_load_;
  if (tangent != nullptr) tangent->set_zero();
  if (contact_ != nullptr) contact_->begin_assembly(u);
  ElementVector r_e;
  ElementMatrix k_e;
  const bool torsion = model_.torsion();
  for (int e = 0; e < model_.elements(); ++e) {
    const ElementVector q = CableModel::element_dofs(u, e);
    if (torsion) {
      model_.torsion_element(e).internal_force(q, {references_[e], references_[e + 1]}, r_e,
                                               tangent != nullptr ? &k_e : nullptr);
    } else {
      model_.element(e).internal_force(q, r_e, tangent != nullptr ? &k_e : nullptr);
    }
    if (contact_ != nullptr) contact_->add_element(e, q, r_e, tangent != nullptr ? &k_e : nullptr);
    residual.segment<kElementDofs>(element_first_dof(e)) += r_e;
    if (tangent != nullptr) tangent->add_block(element_first_dof(e), k_e);
  }
  if (!torsion) {
    const double stiffness = decoupled_twist_stiffness();
    for (int i = 0; i < model_.nodes(); ++i) {
      residual[twist_dof(i)] += stiffness * u[twist_dof(i)];
      if (tangent != nullptr) tangent->add(twist_dof(i), twist_dof(i), stiffness);
    }
  }
  for (const RetractionPull& pull : pulls_) {
    const int x0 = position_dof(pull.node);
    const double x = pull.depth(u.segment<3>(x0));
    residual.segment<3>(x0) -= pull.force(x) * pull.axis_W;  // dV/dr = -F(x) axis
    if (tangent != nullptr) {
      tangent->add_block(x0, (pull.rate_N_m * pull.axis_W * pull.axis_W.transpose()).eval());
    }
  }
  if (torsion) {
    for (size_t k = 0; k < moment_sizes_.size(); ++k) {
      if (moment_sizes_[k] == 0.0) continue;
      const int node = unscaled_moments_[k].node;
      const int t0 = tangent_dof(node);
      const TriadMomentAngle a =
          triad_moment_angle(u.segment<3>(t0), u[twist_dof(node)], references_[node],
                             initial_triads_[node], moment_axes_[k], tangent != nullptr);
      residual.segment<3>(t0) -= moment_sizes_[k] * a.gradient.head<3>();
      residual[twist_dof(node)] -= moment_sizes_[k] * a.gradient[3];
      if (tangent != nullptr) tangent->add_block(t0, (-moment_sizes_[k] * a.hessian).eval());
    }
    return;
  }
  for (const PointMoment& m : moments_) {
    const double magnitude = m.moment_Nm.norm();
    if (magnitude == 0.0) continue;
    const int t0 = tangent_dof(m.node);
    const AxisAngle a = axis_angle(u.segment<3>(t0), m.moment_Nm / magnitude);
    residual.segment<3>(t0) -= magnitude * a.gradient;
    if (tangent != nullptr) tangent->add_block(t0, (-magnitude * a.hessian).eval());
  }
}

double CableSystem::energy(const Eigen::VectorXd& u) const {
  double total = -dead_load_.dot(u);
  for (int e = 0; e < model_.elements(); ++e) {
    const ElementVector q = CableModel::element_dofs(u, e);
    total += model_.torsion()
                 ? model_.torsion_element(e).energy(q, {references_[e], references_[e + 1]})
                 : model_.element(e).energy(q);
  }
  if (!model_.torsion()) {
    const double stiffness = decoupled_twist_stiffness();
    for (int i = 0; i < model_.nodes(); ++i)
      total += 0.5 * stiffness * u[twist_dof(i)] * u[twist_dof(i)];
  }
  if (contact_ != nullptr) total += contact_->energy(u);
  for (const RetractionPull& pull : pulls_) {
    total += pull.potential(pull.depth(u.segment<3>(position_dof(pull.node))));
  }
  if (model_.torsion()) {
    for (size_t k = 0; k < moment_sizes_.size(); ++k) {
      if (moment_sizes_[k] != 0.0) total -= moment_sizes_[k] * moment_angle(u, k);
    }
    return total;
  }
  for (const PointMoment& m : moments_) {
    const double magnitude = m.moment_Nm.norm();
    if (magnitude == 0.0) continue;
    total -= magnitude * axis_angle(u.segment<3>(tangent_dof(m.node)), m.moment_Nm / magnitude).phi;
  }
  return total;
}

}  // namespace wiresim
