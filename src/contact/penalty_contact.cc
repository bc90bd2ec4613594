#include "contact/penalty_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "beam/dof_layout.h"

namespace wiresim {
namespace {

constexpr double kMaxCurvatureSoftening = 0.5;

// The penalty energy density e(g) per unit eps and its first two derivatives for a gap g < 0,
// with the smooth onset of width delta (see ContactSettings::smoothing_m).
struct PenaltyLaw {
  double energy;     // e(g) / eps
  double slope;      // e'(g) / eps  (< 0: the line force is -eps * slope)
  double stiffness;  // e''(g) / eps (>= 0)
};

PenaltyLaw penalty_law(double g, double delta) {
  if (delta <= 0.0 || g <= -delta) {
    return {0.5 * g * g + 0.5 * delta * g + delta * delta / 6.0, g + 0.5 * delta, 1.0};
  }
  return {-g * g * g / (6.0 * delta), -g * g / (2.0 * delta), -g / delta};
}

Vec3 position(const ElementVector& q, const HermiteBasis& b) {
  Vec3 r = Vec3::Zero();
  for (int k = 0; k < kHermiteShapes; ++k) r += b.value[k] * q.segment<3>(element_hermite_dof(k));
  return r;
}

}  // namespace

namespace {

std::vector<double> uniform_nodes(int elements, double element_length_m) {
  if (elements < 1) throw std::invalid_argument("contact: at least one element is needed");
  std::vector<double> s(static_cast<size_t>(elements) + 1);
  for (int i = 0; i <= elements; ++i) s[i] = i * element_length_m;
  return s;
}

}  // namespace

PenaltyContact::PenaltyContact(int elements, double element_length_m,
                               const ContactSettings& settings)
    : PenaltyContact(uniform_nodes(elements, element_length_m), settings) {}

PenaltyContact::PenaltyContact(std::vector<double> node_s_m, const ContactSettings& settings)
    : settings_(settings),
      elements_(static_cast<int>(node_s_m.size()) - 1),
      node_s_(std::move(node_s_m)),
      rule_(gauss_legendre(settings.gauss_points)) {
  if (elements_ < 1) throw std::invalid_argument("contact: at least one element is needed");
  if (!(settings.penalty_N_m2 > 0.0))
    throw std::invalid_argument("contact: penalty must be positive");
  if (!(settings.cable_radius_m >= 0.0))
    throw std::invalid_argument("contact: cable radius must be >= 0");
  if (!(settings.tolerance_m >= 0.0) || !std::isfinite(settings.tolerance_m))
    throw std::invalid_argument("contact: tolerance must be >= 0 (0 = pure penalty)");
  candidate_count_.assign(static_cast<size_t>(elements_), 0);
  active_.assign(static_cast<size_t>(elements_), 1);
  basis_.resize(static_cast<size_t>(elements_));
  for (int e = 0; e < elements_; ++e) {
    if (!(element_length(e) > 0.0)) {
      throw std::invalid_argument("contact: node arc lengths must increase");
    }
    for (int g = 0; g < rule_.count; ++g)
      basis_[e][g] = hermite_basis(rule_.points[g], element_length(e));
  }
}

void PenaltyContact::set_bodies(const std::vector<const ContactBody*>& bodies) {
  const bool same_bodies = bodies == bodies_;
  bodies_ = bodies;
  lipschitz_.resize(bodies_.size());
  for (size_t b = 0; b < bodies_.size(); ++b) lipschitz_[b] = bodies_[b]->distance_is_lipschitz();
  body_bounds_.resize(bodies_.size());
  for (size_t b = 0; b < bodies_.size(); ++b) body_bounds_[b] = bodies_[b]->bounds_W();
  candidates_.assign(static_cast<size_t>(elements_) * bodies_.size(), 0);
  std::fill(candidate_count_.begin(), candidate_count_.end(), 0);
  // Kept from step to step (the bodies are the same ones, moved): that is the warm start.
  const size_t hint_count = static_cast<size_t>(elements_) * bodies_.size() * rule_.count;
  if (hints_.size() != hint_count) hints_.assign(hint_count, -1);
  // A memo is only valid for the body it was taken on.
  if (!same_bodies || memos_.size() != hint_count) memos_.assign(hint_count, ProjectionMemo{});
  if (!same_bodies) nearest_point_.assign(bodies_.size(), {-1, 0});
  // The same number of bodies (the same bodies at new poses) keeps the multipliers.
  const size_t points = static_cast<size_t>(elements_) * static_cast<size_t>(rule_.count);
  if (augmented() && multipliers_.size() != points * bodies_.size()) {
    multipliers_.assign(points * bodies_.size(), 0.0);
    saved_multipliers_ = {multipliers_, multipliers_};
    assembled_gaps_.assign(points * bodies_.size(), 0.0);
    element_multiplier_.assign(static_cast<size_t>(elements_), 0.0);
  }
}

void PenaltyContact::forget_projections() {
  std::fill(hints_.begin(), hints_.end(), -1);
  std::fill(memos_.begin(), memos_.end(), ProjectionMemo{});
  std::fill(nearest_point_.begin(), nearest_point_.end(), std::pair<int, int>{-1, 0});
}

void PenaltyContact::update_element_reach() {
  const size_t nb = bodies_.size();
  for (int e = 0; e < elements_; ++e) {
    double largest = 0.0;
    for (int g = 0; g < rule_.count; ++g) {
      for (size_t b = 0; b < nb; ++b) largest = std::max(largest, multiplier(e, g, b));
    }
    element_multiplier_[static_cast<size_t>(e)] = largest;
  }
}

void PenaltyContact::restore_multipliers(size_t slot) {
  if (multipliers_.empty()) return;
  multipliers_ = saved_multipliers_.at(slot);
  update_element_reach();
}

void PenaltyContact::clear_multipliers() {
  std::fill(multipliers_.begin(), multipliers_.end(), 0.0);
  std::fill(element_multiplier_.begin(), element_multiplier_.end(), 0.0);
}

double PenaltyContact::largest_multiplier() const {
  double largest = 0.0;
  for (const double m : element_multiplier_) largest = std::max(largest, m);
  return largest;
}

Vec3 PenaltyContact::gauss_point_W(int e, const ElementVector& q, int g) const {
  return position(q, basis_[e][g]);
}

SurfaceProjection PenaltyContact::project_point(int e, size_t b, int g, const Vec3& p_W) const {
  const size_t i = point_index(e, b, g);
  const SurfaceProjection projection = bodies_[b]->project_near(p_W, hints_[i]);
  if (lipschitz_[b] != 0) memos_[i] = {to_body(b, p_W), projection.signed_distance};
  return projection;
}

double PenaltyContact::distance_lower_bound(int e, size_t b, int g, const Vec3& p_W) const {
  const ProjectionMemo& memo = memos_[point_index(e, b, g)];
  if (memo.signed_distance_m == -std::numeric_limits<double>::infinity())
    return memo.signed_distance_m;
  return memo.signed_distance_m - (to_body(b, p_W) - memo.p_B).norm();
}

double PenaltyContact::surface_gap(int e, const ElementVector& q, size_t b, int g) const {
  return project_point(e, b, g, gauss_point_W(e, q, g)).signed_distance - settings_.cable_radius_m;
}

double PenaltyContact::surface_gap_within(int e, const ElementVector& q, size_t b, int g,
                                          double reach) const {
  const Vec3 p_W = gauss_point_W(e, q, g);
  const double bound = distance_lower_bound(e, b, g, p_W) - settings_.cable_radius_m;
  if (bound > reach) return bound;
  return project_point(e, b, g, p_W).signed_distance - settings_.cable_radius_m;
}

double PenaltyContact::deepest_penetration(const Eigen::VectorXd& u) const {
  double deepest = 0.0;
  for (int e = 0; e < elements_; ++e) {
    if (active_[e] == 0) continue;
    const ElementVector q = u.segment<kElementDofs>(element_first_dof(e));
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
      if (!element_overlaps(e, q, static_cast<int>(bi))) continue;
      for (int g = 0; g < rule_.count; ++g) {
        const double gap = surface_gap_within(e, q, bi, g, 0.0);
        deepest = std::max(deepest, -gap);
      }
    }
  }
  return deepest;
}

bool PenaltyContact::assembled_at(const Eigen::VectorXd& u) const {
  return assembled_elements_ == elements_ && assembled_state_.size() == u.size() &&
         (assembled_state_.array() == u.array()).all();
}

void PenaltyContact::record_gap(int e, int g, size_t b, double gap) const {
  assembled_gaps_[multiplier_index(e, g, b)] = gap;
  assembled_deepest_ = std::max(assembled_deepest_, -gap);
}

void PenaltyContact::record_gaps(const Eigen::VectorXd& u) {
  begin_assembly(u);
  const size_t nb = bodies_.size();
  for (int e = 0; e < elements_; ++e) {
    const ElementVector q = u.segment<kElementDofs>(element_first_dof(e));
    for (int c = 0; c < candidate_count_[e]; ++c) {
      const auto b = static_cast<size_t>(candidates_[e * nb + c]);
      // A point beyond its multiplier's reach keeps none (augment()): a bound is as good.
      for (int g = 0; g < rule_.count; ++g) {
        record_gap(e, g, b,
                   surface_gap_within(e, q, b, g, multiplier(e, g, b) / effective_penalty()));
      }
    }
  }
  assembled_elements_ = elements_;
}

bool PenaltyContact::augment(const Eigen::VectorXd& u) {
  if (!augmented() || penalty_scale_ != 1.0 || multipliers_.empty()) return false;
  // Right after an assembly at u (Newton's case) its gaps are known: no projection is repeated.
  if (!assembled_at(u)) record_gaps(u);
  if (assembled_deepest_ <= settings_.tolerance_m) return false;
  const double eps = effective_penalty();
  const size_t nb = bodies_.size();
  for (int e = 0; e < elements_; ++e) {
    // The candidates are in body order: walk them beside the bodies; a body out of reach has
    // every point farther than lambda / eps, lambda - eps g < 0.
    int c = 0;
    for (size_t b = 0; b < nb; ++b) {
      const bool near =
          c < candidate_count_[e] && static_cast<size_t>(candidates_[e * nb + c]) == b;
      if (near) ++c;
      for (int g = 0; g < rule_.count; ++g) {
        const size_t i = multiplier_index(e, g, b);
        multipliers_[i] = near ? std::max(0.0, multipliers_[i] - eps * assembled_gaps_[i]) : 0.0;
      }
    }
  }
  update_element_reach();
  return true;
}

void PenaltyContact::update_bounds() {
  for (size_t b = 0; b < bodies_.size(); ++b) body_bounds_[b] = bodies_[b]->bounds_W();
}

Aabb PenaltyContact::element_hull(int e, const ElementVector& q) const {
  // A cubic Hermite segment lies in the convex hull of its Bezier control points
  // x1, x1 + l t1 / 3, x2 - l t2 / 3, x2.
  const double third = element_length(e) / 3.0;
  Aabb box;
  const auto x1 = q.segment<3>(element_hermite_dof(0));
  const auto t1 = q.segment<3>(element_hermite_dof(1));
  const auto x2 = q.segment<3>(element_hermite_dof(2));
  const auto t2 = q.segment<3>(element_hermite_dof(3));
  box.extend(Vec3(x1));
  box.extend(Vec3(x1 + third * t1));
  box.extend(Vec3(x2 - third * t2));
  box.extend(Vec3(x2));
  return box;
}

bool PenaltyContact::element_overlaps(int e, const ElementVector& q, int body) const {
  const Aabb box = element_hull(e, q);
  // Grown by the radius, the box holds the ball of every Gauss point: a body that cannot touch
  // it is farther than the radius (plus the multipliers' reach) from all of them (a mesh checks its
  // BVH, elements that reach into its bounds but not near its surface are common). With multipliers
  // a point presses up to lambda / eps outside the surface.
  const double reach =
      element_multiplier_.empty() ? 0.0 : element_multiplier_[e] / effective_penalty();
  const Aabb grown = box.inflated(settings_.cable_radius_m + reach);
  if (!grown.overlaps(body_bounds_[static_cast<size_t>(body)])) return false;
  // Only Gauss points touch: when the memos show that none of them can have come within reach,
  // the body's own (dearer) test is not needed.
  bool all_beyond = true;
  for (int g = 0; g < rule_.count && all_beyond; ++g) {
    all_beyond = distance_lower_bound(e, static_cast<size_t>(body), g, gauss_point_W(e, q, g)) >
                 settings_.cable_radius_m + reach;
  }
  return !all_beyond && bodies_[static_cast<size_t>(body)]->may_touch(grown);
}

void PenaltyContact::begin_assembly(const Eigen::VectorXd& u) {
  const size_t nb = bodies_.size();
  assembled_state_ = u;  // the same size every time: no allocation after the first
  assembled_elements_ = 0;
  assembled_deepest_ = 0.0;
  for (int e = 0; e < elements_; ++e) {
    int count = 0;
    if (active_[e] != 0) {
      const ElementVector q = u.segment<kElementDofs>(element_first_dof(e));
      for (size_t b = 0; b < nb; ++b) {
        if (element_overlaps(e, q, static_cast<int>(b)))
          candidates_[e * nb + count++] = static_cast<int>(b);
      }
    }
    candidate_count_[e] = count;
  }
}

void PenaltyContact::add_element(int e, const ElementVector& q, ElementVector& residual,
                                 ElementMatrix* tangent) const {
  const size_t nb = bodies_.size();
  const double jacobian = 0.5 * element_length(e);
  const double eps = effective_penalty();
  const double radius = settings_.cable_radius_m;
  ++assembled_elements_;
  for (int c = 0; c < candidate_count_[e]; ++c) {
    const int body_index = candidates_[e * nb + c];
    for (int g = 0; g < rule_.count; ++g) {
      const HermiteBasis& b = basis_[e][g];
      const auto body = static_cast<size_t>(body_index);
      // The multiplier shifts the gap the penalty law sees (ContactSettings::tolerance_m).
      const double shift = multiplier(e, g, body) / eps;
      const Vec3 p_W = position(q, b);
      const double bound = distance_lower_bound(e, body, g, p_W) - radius;
      if (bound > shift) {  // cannot press: no force, and a bound serves augment() as the gap
        if (!assembled_gaps_.empty()) record_gap(e, g, body, bound);
        continue;
      }
      const SurfaceProjection proj = project_point(e, body, g, p_W);
      const double gap = proj.signed_distance - radius - shift;
      if (!assembled_gaps_.empty()) record_gap(e, g, body, proj.signed_distance - radius);
      if (gap >= 0.0) continue;
      const double w = rule_.weights[g] * jacobian * eps;
      const Vec3& n = proj.normal_W;
      const PenaltyLaw law = penalty_law(gap, settings_.smoothing_m);
      for (int k = 0; k < kHermiteShapes; ++k)
        residual.segment<3>(element_hermite_dof(k)) += (w * law.slope * b.value[k]) * n;
      if (tangent == nullptr) continue;
      Mat3 stiffness = law.stiffness * n * n.transpose();
      if (settings_.curvature_term) {
        // The exact term gap * dn/dr softens the tangential directions by |gap| / rho; once a
        // point is deeper than about half its distance rho to the feature's centre this would
        // make the point's stiffness indefinite and Newton's direction useless. There the term
        // is capped (|gap| / rho <= 1/2): only the convergence rate far from the solution
        // changes, never the solution. The trace bounds the largest curvature of convex features.
        const double curvature = proj.dnormal_dp_W.trace();
        const double factor =
            curvature > 0.0 ? std::max(law.slope, -kMaxCurvatureSoftening / curvature) : law.slope;
        stiffness += factor * proj.dnormal_dp_W;
      }
      stiffness *= w;
      for (int k = 0; k < kHermiteShapes; ++k) {
        for (int m = 0; m < kHermiteShapes; ++m) {
          tangent->block<3, 3>(element_hermite_dof(k), element_hermite_dof(m)) +=
              (b.value[k] * b.value[m]) * stiffness;
        }
      }
    }
  }
}

double PenaltyContact::energy(const Eigen::VectorXd& u) const {
  double total = 0.0;
  for (int e = 0; e < elements_; ++e) {
    if (active_[e] == 0) continue;
    const double jacobian = 0.5 * element_length(e);
    const ElementVector q = u.segment<kElementDofs>(element_first_dof(e));
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
      if (!element_overlaps(e, q, static_cast<int>(bi))) continue;
      for (int g = 0; g < rule_.count; ++g) {
        const double shift = multiplier(e, g, bi) / effective_penalty();
        const double gap = surface_gap_within(e, q, bi, g, shift) - shift;
        if (gap < 0.0) {
          total += effective_penalty() * rule_.weights[g] * jacobian *
                   penalty_law(gap, settings_.smoothing_m).energy;
        }
      }
    }
  }
  return total;
}

void PenaltyContact::collect_samples(const Eigen::VectorXd& u,
                                     std::vector<ContactSample>& out) const {
  for (int e = 0; e < elements_; ++e) {
    if (active_[e] == 0) continue;
    const ElementVector q = u.segment<kElementDofs>(element_first_dof(e));
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
      if (!element_overlaps(e, q, static_cast<int>(bi))) continue;
      for (int g = 0; g < rule_.count; ++g) {
        const Vec3 p_W = gauss_point_W(e, q, g);
        const double shift = multiplier(e, g, bi) / effective_penalty();
        if (distance_lower_bound(e, bi, g, p_W) - settings_.cable_radius_m > shift) continue;
        const SurfaceProjection proj = project_point(e, bi, g, p_W);
        const double gap = proj.signed_distance - settings_.cable_radius_m;
        const double shifted = gap - shift;
        if (shifted >= 0.0) continue;
        ContactSample sample;
        sample.element = e;
        sample.gauss_point = g;
        sample.s_m = node_s_[e] + 0.5 * (1.0 + rule_.points[g]) * element_length(e);
        sample.gap_m = gap;
        sample.line_force_N_m =
            -effective_penalty() * penalty_law(shifted, settings_.smoothing_m).slope;
        sample.weight_m = 0.5 * element_length(e) * rule_.weights[g];
        sample.body = static_cast<int>(bi);
        sample.point_W = proj.point_W;
        sample.normal_W = proj.normal_W;
        out.push_back(sample);
      }
    }
  }
}

namespace {

// Distance between two boxes (0 when they overlap); infinite bounds are fine.
double box_distance(const Aabb& a, const Aabb& b) {
  const Eigen::Array3d gap =
      (a.lo.array() - b.hi.array()).max(b.lo.array() - a.hi.array()).max(0.0);
  return gap.matrix().norm();
}

}  // namespace

void PenaltyContact::clearances(const Eigen::VectorXd& u, std::vector<double>& gap_m,
                                std::vector<double>& s_m) const {
  const size_t nb = bodies_.size();
  gap_m.assign(nb, std::numeric_limits<double>::infinity());
  s_m.assign(nb, 0.0);
  std::vector<std::pair<double, int>> order;  // lower bound of the gap, element
  order.reserve(static_cast<size_t>(elements_));
  std::vector<Aabb> hulls(static_cast<size_t>(elements_));
  for (int e = 0; e < elements_; ++e)
    hulls[e] = element_hull(e, u.segment<kElementDofs>(element_first_dof(e)));
  nearest_point_.resize(nb, {-1, 0});
  for (size_t bi = 0; bi < nb; ++bi) {
    const Aabb bounds = bodies_[bi]->bounds_W();
    // The gap of the point nearest at the last call bounds the minimum from the start, so the
    // memos skip nearly every other point. Only points that cannot be the minimum are skipped:
    // the result, and which of equally near points it names, stay those of the plain search.
    double limit = std::numeric_limits<double>::infinity();
    const auto [e0, g0] = nearest_point_[bi];
    if (e0 >= 0 && e0 < elements_ && active_[e0] != 0)
      limit = surface_gap(e0, u.segment<kElementDofs>(element_first_dof(e0)), bi, g0);
    order.clear();
    for (int e = 0; e < elements_; ++e) {
      if (active_[e] == 0) continue;
      // Apart from the body's bounds, the box distance bounds the gap from below; within them a
      // point may lie deep inside the solid, which nothing bounds.
      const double apart_m = box_distance(hulls[e], bounds);
      order.emplace_back(apart_m > 0.0 ? apart_m - settings_.cable_radius_m
                                       : -std::numeric_limits<double>::infinity(),
                         e);
    }
    std::sort(order.begin(), order.end());
    for (const auto& [bound, e] : order) {
      if (bound >= gap_m[bi]) break;
      const ElementVector q = u.segment<kElementDofs>(element_first_dof(e));
      for (int g = 0; g < rule_.count; ++g) {
        const double reach = std::min(gap_m[bi], limit);
        const double gap = surface_gap_within(e, q, bi, g, reach);
        if (gap > reach) continue;  // perhaps only a bound: in any case not the minimum
        if (gap < gap_m[bi]) {
          gap_m[bi] = gap;
          s_m[bi] = node_s_[e] + 0.5 * (1.0 + rule_.points[g]) * element_length(e);
          nearest_point_[bi] = {e, g};
        }
      }
    }
  }
}

double PenaltyContact::smallest_feature_size() const {
  double smallest = std::numeric_limits<double>::infinity();
  for (const ContactBody* body : bodies_) smallest = std::min(smallest, body->feature_size());
  return smallest;
}

}  // namespace wiresim
