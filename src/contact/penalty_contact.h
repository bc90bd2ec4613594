// Penalty contact of a cable's Gauss points with rigid bodies (GPTAS, thesis ch. 5).
#pragma once

#include <array>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "beam/beam_element.h"
#include "beam/gauss_legendre.h"
#include "contact/contact_body.h"

namespace wiresim {

struct ContactSettings {
  double penalty_N_m2 = 1e6;  // epsilon_c: line force per metre of penetration
  int gauss_points = 6;       // per element; >= 2 integrates a constant gap exactly
  double cable_radius_m = 0.0;
  // Keep the surface-curvature term <g> dn/dr of the tangent (exact Newton). Off reproduces the
  // thesis' approximate tangent, for comparison only.
  bool curvature_term = true;
  // Width of a smooth onset of the penalty, m (0 = the thesis' law, force eps * <g>). Over the
  // first `smoothing_m` of penetration the line force grows quadratically, eps g^2 / (2 delta),
  // then linearly, eps (-g - delta/2): the force and its stiffness are continuous, so a Gauss
  // point entering or leaving contact no longer makes Newton jump. Deeper points see the gap
  // shifted by delta / 2.
  double smoothing_m = 0.0;
  // Augmented Lagrangian (0 = off: pure penalty, the thesis' law). When > 0, every contact Gauss
  // point carries a multiplier lambda (N/m) and presses with the force of the penalty law at the
  // shifted gap g - lambda / eps: eps <lambda / eps - g> for the linear law. Uzawa updates
  // lambda <- <lambda - eps g> (augment()) until the deepest penetration is at most this, m, so
  // the converged gap no longer depends on the penalty.
  double tolerance_m = 0.0;
};

// One contact Gauss point that presses on a body (gap < 0; with the augmented Lagrangian, gap <
// lambda / eps, so a point may press from just outside the surface).
struct ContactSample {
  int element = 0;
  int gauss_point = 0;
  double s_m = 0.0;             // reference arc length along the cable
  double gap_m = 0.0;           // (r - x_M) . n - R, negative = penetration
  double line_force_N_m = 0.0;  // >= 0, pressing the cable out of the body
  double weight_m = 0.0;        // the point's share of the arc length: sum weight * line force
                                // * normal is the total force of the body on the cable, N
  int body = 0;                 // index into the body list
  Vec3 point_W = Vec3::Zero();  // closest point on the body surface
  Vec3 normal_W = Vec3::Zero();
};

// Penalty energy Pi_c = epsilon_c / 2 * sum_bodies int <g>^2 ds, <g> = min(g, 0), with its
// gradient and exact Hessian, element by element. A broad phase keeps, per element, only the
// bodies whose bounds overlap the element's (Bezier hull of the Hermite segment grown by the
// cable radius), so no Gauss point is projected on a far body.
class PenaltyContact {
 public:
  // A cable of `elements` equal elements of element_length_m.
  PenaltyContact(int elements, double element_length_m, const ContactSettings& settings);
  // A cable whose nodes sit at these reference arc lengths (strictly increasing).
  PenaltyContact(std::vector<double> node_s_m, const ContactSettings& settings);

  [[nodiscard]] const ContactSettings& settings() const { return settings_; }

  // The bodies at their current poses; they must outlive their use. Sizes the broad-phase table
  // (the only allocation); call once per step, after the poses are set.
  void set_bodies(const std::vector<const ContactBody*>& bodies);
  [[nodiscard]] const std::vector<const ContactBody*>& bodies() const { return bodies_; }
  // Re-reads the bodies' world bounds after their poses changed (a robot link moved). Never
  // allocates, so a step's setup can call it at every cutback.
  void update_bounds();

  // Scales the penalty (0 < scale <= 1): a homotopy that switches contact on gradually, e.g.
  // together with the weight, when the cable starts out overlapping a body.
  void set_penalty_scale(double scale) { penalty_scale_ = scale; }
  [[nodiscard]] double penalty_scale() const { return penalty_scale_; }

  // Forgets where every Gauss point was last projected and which was nearest to each body (hints,
  // memos and the clearances' start: caches that only make projections fewer or cheaper):
  // results never depend on them.
  void forget_projections();

  // Elements excluded from contact, e.g. next to a clamp that sits on a body's surface.
  void set_element_active(int element, bool active) { active_[element] = active ? 1 : 0; }

  // Broad phase for the state u (node-major layout of beam/dof_layout.h). Never allocates.
  void begin_assembly(const Eigen::VectorXd& u);
  // Adds element e's contact force to residual and, when not null, its stiffness to tangent.
  // Uses the broad phase of the last begin_assembly().
  void add_element(int e, const ElementVector& q, ElementVector& residual,
                   ElementMatrix* tangent) const;

  // Augmented Lagrangian (settings().tolerance_m > 0; see ContactSettings::tolerance_m).
  [[nodiscard]] bool augmented() const { return settings_.tolerance_m > 0.0; }
  // Deepest penetration (m, >= 0) of the active elements' Gauss points into the bodies at u.
  [[nodiscard]] double deepest_penetration(const Eigen::VectorXd& u) const;
  // One Uzawa update at u when augmented, the penalty at full scale and the deepest penetration
  // above the tolerance: lambda <- <lambda - eps g> at every Gauss point and body; returns whether
  // it updated. Never allocates. The multipliers stay from step to step (a warm start).
  bool augment(const Eigen::VectorXd& u);
  // Multipliers as history data: a step that is cut back restores those of the converged state.
  // Two copies (slot 0 or 1), for the solver's nested saves (HistorySlot, solver/cable_system.h).
  void save_multipliers(size_t slot) { saved_multipliers_.at(slot) = multipliers_; }
  void restore_multipliers(size_t slot);
  void clear_multipliers();
  // Largest multiplier, N/m (0 for pure penalty).
  [[nodiscard]] double largest_multiplier() const;

  // Clearance at u: per body, the smallest gap (distance of the cable surface, negative inside)
  // over the active elements' Gauss points, and the arc length where it is; +infinity when the
  // cable has no active element. Elements whose bounds are farther than the best gap found are
  // skipped, so a far body costs a few projections.
  void clearances(const Eigen::VectorXd& u, std::vector<double>& gap_m,
                  std::vector<double>& s_m) const;

  // Penalty energy at u, J (does its own broad phase).
  [[nodiscard]] double energy(const Eigen::VectorXd& u) const;
  // Every Gauss point in contact at u, appended to out.
  void collect_samples(const Eigen::VectorXd& u, std::vector<ContactSample>& out) const;

  // Smallest feature size of the bodies (increment limiting), +infinity without bodies.
  [[nodiscard]] double smallest_feature_size() const;

 private:
  bool element_overlaps(int e, const ElementVector& q, int body) const;
  // Bezier hull of element e's centre line (see element_overlaps).
  [[nodiscard]] Aabb element_hull(int e, const ElementVector& q) const;
  // The multiplier of Gauss point g of element e on body b, N/m.
  [[nodiscard]] size_t multiplier_index(int e, int g, size_t b) const {
    return (static_cast<size_t>(e) * static_cast<size_t>(rule_.count) + static_cast<size_t>(g)) *
               bodies_.size() +
           b;
  }
  [[nodiscard]] double multiplier(int e, int g, size_t b) const {
    return multipliers_.empty() ? 0.0 : multipliers_[multiplier_index(e, g, b)];
  }
  [[nodiscard]] double effective_penalty() const { return settings_.penalty_N_m2 * penalty_scale_; }
  // Per element, the largest multiplier over its points and bodies.
  void update_element_reach();
  // Whether the last begin_assembly() was at u and every element was added since.
  [[nodiscard]] bool assembled_at(const Eigen::VectorXd& u) const;
  // The true gap of a candidate point into the assembly's record, and the whole record at u.
  void record_gap(int e, int g, size_t b, double gap) const;
  void record_gaps(const Eigen::VectorXd& u);
  [[nodiscard]] double element_length(int e) const { return node_s_[e + 1] - node_s_[e]; }
  // Gauss point g of element e (element state q), in W.
  [[nodiscard]] Vec3 gauss_point_W(int e, const ElementVector& q, int g) const;
  // That point, p_W, projected on body b, warm-started by its hint; leaves its memo.
  [[nodiscard]] SurfaceProjection project_point(int e, size_t b, int g, const Vec3& p_W) const;
  // The gap of the cable's surface at Gauss point g (distance minus the radius, negative inside).
  [[nodiscard]] double surface_gap(int e, const ElementVector& q, size_t b, int g) const;
  // The gap when it may be at most `reach`; otherwise a lower bound of it above `reach`, from the
  // point's memo, without projecting (a point that cannot press, or cannot be the nearest).
  [[nodiscard]] double surface_gap_within(int e, const ElementVector& q, size_t b, int g,
                                          double reach) const;
  // A lower bound of the signed distance of p_W (Gauss point g of element e) to body b, from
  // where the point was last projected (ContactBody::distance_is_lipschitz); -infinity if none.
  [[nodiscard]] double distance_lower_bound(int e, size_t b, int g, const Vec3& p_W) const;
  // Index of Gauss point g of element e on body b in hints_ and memos_.
  [[nodiscard]] size_t point_index(int e, size_t b, int g) const {
    return (static_cast<size_t>(e) * bodies_.size() + b) * static_cast<size_t>(rule_.count) +
           static_cast<size_t>(g);
  }
  [[nodiscard]] Vec3 to_body(size_t b, const Vec3& p_W) const {
    const Eigen::Isometry3d& X_WB = bodies_[b]->pose();
    return X_WB.linear().transpose() * (p_W - X_WB.translation());
  }

  // Where a Gauss point was, in the body's frame B, when it was last projected on the body, and
  // its signed distance there. The distance of a Lipschitz body changes by at most the distance
  // moved, which bounds it without projecting: most points of a candidate element are far from
  // the surface, and between Newton iterations they move little.
  struct ProjectionMemo {
    Vec3 p_B = Vec3::Zero();
    double signed_distance_m = -std::numeric_limits<double>::infinity();  // none yet
  };

  ContactSettings settings_;
  double penalty_scale_ = 1.0;
  int elements_;
  std::vector<double> node_s_;
  GaussRule rule_;
  std::vector<std::array<HermiteBasis, GaussRule::kMaxPoints>> basis_;  // per element
  std::vector<const ContactBody*> bodies_;
  std::vector<Aabb> body_bounds_;
  std::vector<int> candidates_;       // elements_ x bodies_ table
  std::vector<int> candidate_count_;  // per element
  std::vector<char> active_;
  // Per element, body and Gauss point, the feature its last projection found: a cache that only
  // speeds up the next one (evaluation is therefore not thread-safe).
  mutable std::vector<int> hints_;
  // Per element, body and Gauss point, as hints_ (only for Lipschitz bodies; a cache as well).
  mutable std::vector<ProjectionMemo> memos_;
  std::vector<char> lipschitz_;  // per body, its distance_is_lipschitz()
  // Per body, the Gauss point (element, point) nearest to it at the last clearances() call.
  mutable std::vector<std::pair<int, int>> nearest_point_;
  // Augmented Lagrangian: elements_ x points x bodies_ multipliers (N/m), their saved copy, and
  // per element the largest of them (the broad phase grows the element by it over eps).
  std::vector<double> multipliers_;
  std::array<std::vector<double>, 2> saved_multipliers_;  // per slot
  std::vector<double> element_multiplier_;
  // The last assembly: its state, how many elements were added, the true gap (without the
  // multiplier's shift) of every candidate point, as multipliers_, and the deepest penetration.
  Eigen::VectorXd assembled_state_;
  mutable int assembled_elements_ = 0;
  mutable std::vector<double> assembled_gaps_;
  mutable double assembled_deepest_ = 0.0;
};

}  // namespace wiresim
