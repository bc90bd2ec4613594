#include "sim/cable_run.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "beam/dof_layout.h"
#include "beam/smallest_rotation.h"
#include "job/cable_mesh.h"

namespace wiresim {
namespace {

NewtonSettings newton_settings(const SolverSpec& solver) {
  NewtonSettings settings;
  settings.stabilise = true;  // a cable on a robot should settle in stable equilibria
  settings.max_iterations = solver.max_iterations;
  settings.residual_tolerance = solver.residual_tolerance;
  settings.increment_tolerance = solver.increment_tolerance;
  settings.max_increment_m = solver.max_increment_m.value_or(NewtonSettings::kAutomatic);
  return settings;
}

// The arc lengths the cable at sliding attachment i may take: its travel, or by default up to the
// neighbouring attachments (a cable diameter short of them, so the two never hold one point;
// halfway to a sliding neighbour without travel) and the cable's ends.
std::pair<double, double> travel_span(const CableSpec& spec, size_t i) {
  const std::vector<AttachmentSpec>& all = spec.attachments;
  const AttachmentSpec& a = all[i];
  const double margin = 2.0 * spec.radius_m;
  double lo = 0.0;
  if (a.travel_min_m) {
    lo = a.s_m + *a.travel_min_m;
  } else if (i > 0) {
    const AttachmentSpec& p = all[i - 1];
    const double reach = !is_sliding(p.kind) ? p.s_m
                         : p.travel_max_m    ? p.s_m + *p.travel_max_m
                                             : 0.5 * (p.s_m + a.s_m);
    lo = std::min(reach + margin, 0.5 * (reach + a.s_m));
  }
  double hi = spec.length_m;
  if (a.travel_max_m) {
    hi = a.s_m + *a.travel_max_m;
  } else if (i + 1 < all.size()) {
    const AttachmentSpec& n = all[i + 1];
    const double reach = !is_sliding(n.kind) ? n.s_m
                         : n.travel_min_m    ? n.s_m + *n.travel_min_m
                                             : 0.5 * (n.s_m + a.s_m);
    hi = std::max(reach - margin, 0.5 * (reach + a.s_m));
  }
  return {lo, hi};
}

// A guide's sleeve: two cable diameters, about a guide's length on a robot dress pack.
double guide_sleeve_length(const CableSpec& spec) {
  return 4.0 * spec.radius_m;
}

}  // namespace

CableRun::CableRun(const Job& job, const CableSpec& spec, const Bodies& bodies)
    : spec_(spec), bodies_(bodies), gravity_W_(job.gravity_W.normalized()) {
  const std::optional<double> torsional_stiffness =
      spec.model == CableModelKind::kTorsion
          ? std::optional<double>(cable_torsional_stiffness(spec))
          : std::nullopt;
  model_ = std::make_unique<CableModel>(cable_section(spec), cable_node_s(spec), spec.gauss_points,
                                        AxialStrain::kMinimallyConstrained, torsional_stiffness);
  system_ = std::make_unique<CableSystem>(*model_);
  constraints_ = Constraints(model_->nodes());
  // The mesh has a node at every attachment (job/cable_mesh.h).
  for (const AttachmentSpec& a : spec.attachments) nodes_.push_back(model_->nearest_node(a.s_m));
  targets_.resize(nodes_.size());
  grip_director_A_.resize(nodes_.size());
  for (size_t i = 0; i < spec.attachments.size(); ++i) {
    const AttachmentSpec& a = spec.attachments[i];
    if (a.kind != AttachmentKind::kRetraction) continue;
    const bool last = i + 1 == spec.attachments.size();
    Retraction r;
    r.attachment = i;
    r.carriage_node = last ? model_->nodes() - 1 : 0;
    r.side = last ? 1.0 : -1.0;
    r.pull = loads_.pulls.size();
    RetractionPull pull;
    pull.node = r.carriage_node;
    pull.pull_N = a.pull_N;
    pull.rate_N_m = a.spring_rate_N_m;
    pull.x_mid_m = 0.5 * (a.stroke_min_m + a.stroke_max_m);
    loads_.pulls.push_back(pull);
    retractions_.push_back(r);
  }
  first_ring_.assign(spec.attachments.size(), -1);
  for (size_t i = 0; i < spec.attachments.size(); ++i) {
    const AttachmentSpec& a = spec.attachments[i];
    if (!is_sliding(a.kind)) continue;
    // Plain variables, not a structured binding: clang before 16 cannot capture those.
    const std::pair<double, double> travel = travel_span(spec, i);
    const double lo = travel.first;
    const double hi = travel.second;
    const auto ring = [&](double offset_m) {
      rings_.push_back({i, offset_m, std::max(lo + offset_m, 0.0),
                        std::min(hi + offset_m, spec.length_m), false});
    };
    first_ring_[i] = static_cast<int>(rings_.size());
    const double sleeve_m = guide_sleeve_length(spec);
    if (a.kind == AttachmentKind::kRing) {
      ring(0.0);
    } else if (a.kind == AttachmentKind::kGuide) {
      ring(-0.5 * sleeve_m);
      ring(0.5 * sleeve_m);
    } else {
      // The entrance, and a ring inside the device: at most half the shortest depth the cable
      // reaches inside, so it never meets the carriage. Without that room the entrance holds
      // the tangent at one point.
      const double side = i + 1 == spec.attachments.size() ? 1.0 : -1.0;
      const double depth_m = std::min(sleeve_m, 0.5 * a.stroke_min_m);
      if (depth_m < 0.25 * sleeve_m) {
        ring(0.0);
        rings_.back().holds_direction = true;
      } else {
        ring(0.0);
        ring(side * depth_m);
      }
    }
  }

  const Eigen::Vector3d weight_N_m = spec.weight_per_length_N_m * job.gravity_W.normalized();
  loads_.line_loads.push_back({[weight_N_m](double) { return weight_N_m; }});
  for (const LineLoadSpec& load : spec.line_loads) {
    const Eigen::Vector3d f = load.force_per_length_N_m;
    loads_.line_loads.push_back({[f](double) { return f; }});
  }
  // The mesh has a node at every point load (job/cable_mesh.h).
  for (const PointLoadSpec& load : spec.point_loads) {
    const int node = model_->nearest_node(load.s_m);
    if (load.force_N != Eigen::Vector3d::Zero())
      loads_.point_forces.push_back({node, load.force_N});
    if (load.moment_Nm != Eigen::Vector3d::Zero()) {
      loads_.point_moments.push_back({node, load.moment_Nm});
    }
  }

  const std::vector<const ContactBody*> touched = bodies.for_cable(spec, body_indices_);
  if (!touched.empty()) {
    ContactSettings settings;
    settings.penalty_N_m2 = spec.contact.penalty_N_m2;
    settings.gauss_points =
        spec.contact.gauss_points > 0 ? spec.contact.gauss_points : spec.gauss_points;
    settings.cable_radius_m = spec.radius_m;
    settings.curvature_term = spec.contact.curvature_term;
    settings.smoothing_m = spec.contact.smoothing_m;
    settings.tolerance_m = spec.contact.tolerance_m;
    contact_ = std::make_unique<PenaltyContact>(model_->node_arc_lengths(), settings);
    contact_->set_bodies(touched);
    // A clamp sitting on a link's surface must not fight it: no contact next to attachments
    // (by default on the elements that meet at the attachment's node).
    const std::optional<double> ignore = spec.contact.ignore_near_attachments_m;
    const double slack = 1e-9 * model_->shortest_element_length();
    for (int e = 0; e < model_->elements(); ++e) {
      for (size_t a = 0; a < nodes_.size(); ++a) {
        const bool next_to = e == nodes_[a] - 1 || e == nodes_[a];
        const double s_a = spec.attachments[a].s_m;
        const bool within = ignore && model_->node_s(e) < s_a + *ignore - slack &&
                            model_->node_s(e + 1) > s_a - *ignore + slack;
        if (ignore ? within : next_to) contact_->set_element_active(e, false);
      }
      // Inside a retraction device (as mounted) the cable runs in the device's own channel.
      for (const Retraction& r : retractions_) {
        const int entrance = nodes_[r.attachment];
        const bool inside = r.side > 0.0 ? e >= entrance : e < entrance;
        if (inside) contact_->set_element_active(e, false);
      }
    }
    system_->set_contact(contact_.get());
  }
  newton_ = std::make_unique<NewtonSolver>(*system_, newton_settings(job.solver));
  StepControlSettings step_settings;
  step_settings.max_cutbacks = job.solver.max_cutbacks;
  step_settings.snap_iterations = job.solver.snap_iterations;
  if (!job.solver.follow_path) step_settings.follow_path_after_cutbacks = -1;
  stepper_ = std::make_unique<StepController>(*newton_, model_->dofs(), step_settings);
}

void CableRun::start_straight(const std::vector<AttachmentTarget>& mounted,
                              std::vector<AttachmentTarget>& on_straight) {
  // Horizontal (normal to gravity), towards the last attachment: a horizontal cable under its
  // weight is bent, never compressed, so the weight phase starts on a stable branch.
  const AttachmentTarget& first = mounted.front();
  const Eigen::Vector3d down = gravity_W_;
  Eigen::Vector3d direction = mounted.back().p_W - first.p_W;
  direction -= direction.dot(down) * down;
  if (mounted.size() == 1 && first.tangent_W) {
    // A lone clamp (a free end): straight along its tangent, so the straight cable is already
    // mounted and the loads act on the cable as the clamp holds it.
    direction = *first.tangent_W;
  } else if (direction.norm() < 1e-6 && first.tangent_W) {
    direction = *first.tangent_W - first.tangent_W->dot(down) * down;
  }
  if (direction.norm() < 1e-6) direction = down.unitOrthogonal();
  direction.normalize();
  // Attachments act on their nodes, so the straight cable places them at the nodes' arc lengths.
  const double s0 = model_->node_s(nodes_.front());
  u_ = model_->straight_state(first.p_W - s0 * direction, direction);
  system_->reset_references(u_);
  on_straight.resize(mounted.size());
  for (size_t i = 0; i < mounted.size(); ++i) {
    on_straight[i].p_W = first.p_W + (model_->node_s(nodes_[i]) - s0) * direction;
    if (mounted[i].tangent_W) on_straight[i].tangent_W = direction;
  }
}

void CableRun::grip(const std::vector<AttachmentTarget>& at) {
  if (!model_->torsion()) return;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    if (spec_.attachments[i].kind != AttachmentKind::kClamp) continue;
    const Eigen::Vector3d director_W = system_->nodal_triad(u_, nodes_[i]).col(1);
    grip_director_A_[i] = at[i].R_WA.transpose() * director_W;
  }
}

void CableRun::hold_twist(const PhaseSetup& setup, double tau, Constraints& constraints) const {
  if (!model_->torsion()) return;  // its twist rows are decoupled (solver/cable_system.h)
  bool held = false;
  if (setup.roll_fraction) {
    const double fraction = setup.roll_fraction(tau);
    for (size_t i = 0; i < nodes_.size(); ++i) {
      if (!grip_director_A_[i] || !targets_[i].tangent_W) continue;
      const Eigen::Matrix3d& R_WA = targets_[i].R_WA;
      const Eigen::Vector3d tangent_A = R_WA.transpose() * *targets_[i].tangent_W;
      const double roll = fraction * spec_.attachments[i].roll_rad;
      constraints.hold_roll(nodes_[i],
                            R_WA * (rotation_about(tangent_A, roll) * *grip_director_A_[i]));
      held = true;
    }
  }
  // Nothing holds the roll (mounting, or only pins and swivels): the twist is fixed at one node,
  // where no torque can act, so the cable turns freely as a whole but not singularly.
  if (!held) constraints.keep_twist(nodes_.front());
}

void CableRun::set_contact_enabled(bool enabled) {
  system_->set_contact(enabled ? contact_.get() : nullptr);
}

double CableRun::deepest_penetration() {
  if (!contact_) return 0.0;
  contact_->update_bounds();
  std::vector<ContactSample> samples;
  contact_->collect_samples(u_, samples);
  double deepest = 0.0;
  for (const ContactSample& s : samples) deepest = std::max(deepest, -s.gap_m);
  return deepest;
}

StepOutcome CableRun::advance(double from, double to, const PhaseSetup& setup) {
  const StepSetup step_setup = [&](double tau, Constraints& constraints) {
    if (setup.move_world) setup.move_world(tau);
    if (contact_) {
      contact_->update_bounds();
      contact_->set_penalty_scale(setup.penalty_scale ? setup.penalty_scale(tau) : 1.0);
    }
    setup.targets(tau, targets_);
    for (size_t i = 0; i < nodes_.size(); ++i) {
      constraints.release(nodes_[i]);
      if (sliding_ && is_sliding(spec_.attachments[i].kind)) continue;
      if (targets_[i].tangent_W) {
        constraints.clamp(nodes_[i], targets_[i].p_W, *targets_[i].tangent_W);
      } else {
        constraints.pin(nodes_[i], targets_[i].p_W);
      }
    }
    if (sliding_) {
      for (size_t k = 0; k < rings_.size(); ++k) {
        set_sliding_constraint(k, constraints.sliding(static_cast<int>(k)));
      }
    }
    // The carriage runs on the device's rail, the entrance's axis, and the device pulls it in.
    for (const Retraction& r : retractions_) {
      const AttachmentTarget& entrance = targets_[r.attachment];
      // The rail holds the end's tangent along the cable's direction (towards larger s), the
      // pull acts into the device: beyond the last attachment, before the first.
      const Eigen::Vector3d along = entrance.tangent_W->normalized();
      const Eigen::Vector3d axis = r.side * along;
      constraints.rail(r.carriage_node, entrance.p_W, along);
      loads_.pulls[r.pull].origin_W = entrance.p_W;
      loads_.pulls[r.pull].axis_W = axis;
    }
    hold_twist(setup, tau, constraints);
    load_factor_ = setup.load_factor ? setup.load_factor(tau) : 1.0;
    system_->set_loads(loads_, load_factor_);
  };
  if (setup.sliding && !sliding_ && !rings_.empty()) start_sliding();
  return stepper_->advance(u_, from, to, step_setup, constraints_);
}

void CableRun::set_sliding_constraint(size_t k, SlidingConstraint& c) const {
  const SlidingRing& ring = rings_[k];
  const AttachmentTarget& target = targets_[ring.attachment];
  c.holds_direction = ring.holds_direction;
  c.p_W = target.p_W;
  if (target.tangent_W) {
    c.axis_W = target.tangent_W->normalized();
    c.p_W += ring.offset_m * c.axis_W;
  }
  c.s_min_m = ring.s_min_m;
  c.s_max_m = ring.s_max_m;
}

double CableRun::sliding_arc_length(size_t a) const {
  const std::vector<SlidingUnknowns>& x = newton_->sliding();
  const int k = first_ring_[a];
  if (spec_.attachments[a].kind == AttachmentKind::kGuide) return 0.5 * (x[k].s_m + x[k + 1].s_m);
  return x[k].s_m;
}

void CableRun::start_sliding() {
  // The supports' reactions at the converged state are what the multipliers hold at the same
  // state: -lambda is the support force. A sleeve's two rings share the clamp's force and carry
  // its moment as a couple; a point guide's direction rows carry the tangent rows' reaction along
  // its normals (solver/sliding.h).
  std::vector<NodeReaction> reactions;
  newton_->reactions(u_, constraints_, reactions);
  const Eigen::VectorXd& residual = newton_->residual();
  std::vector<SlidingUnknowns> unknowns;
  for (size_t k = 0; k < rings_.size(); ++k) {
    const SlidingRing& ring = rings_[k];
    const int node = nodes_[ring.attachment];
    SlidingUnknowns x;
    x.s_m = model_->node_s(node) + ring.offset_m;
    Vec3 force_N = Vec3::Zero();
    Vec3 moment_Nm = Vec3::Zero();
    for (const NodeReaction& r : reactions) {
      if (r.node != node) continue;
      force_N = r.force_N;
      moment_Nm = r.moment_Nm;
    }
    const int first = first_ring_[ring.attachment];
    const bool sleeve = first + 1 < static_cast<int>(rings_.size()) &&
                        rings_[first + 1].attachment == ring.attachment;
    if (sleeve && targets_[ring.attachment].tangent_W) {
      // Rings at offsets a and b along t: F_a + F_b = F, and the moment about the point,
      // t x (a F_a + b F_b) = M, is met by a F_a + b F_b = M x t.
      const Vec3 t = targets_[ring.attachment].tangent_W->normalized();
      const double a = rings_[first].offset_m;
      const double b = rings_[first + 1].offset_m;
      const Vec3 f_b = (moment_Nm.cross(t) - a * force_N) / (b - a);
      force_N = static_cast<int>(k) == first ? Vec3(force_N - f_b) : f_b;
    }
    x.multiplier.head<3>() = -force_N;
    if (ring.holds_direction && targets_[ring.attachment].tangent_W) {
      const Mat3 basis = basis_from_direction(*targets_[ring.attachment].tangent_W);
      const Vec3 tangent_row = residual.segment<3>(tangent_dof(node));
      x.multiplier[3] = -basis.col(1).dot(tangent_row);
      x.multiplier[4] = -basis.col(2).dot(tangent_row);
    }
    unknowns.push_back(x);
  }
  constraints_.set_sliding_count(static_cast<int>(unknowns.size()));
  newton_->set_sliding(unknowns);
  sliding_ = true;
}

SectionSample CableRun::sample(int e, double xi, double twist_before_rad) const {
  const ElementVector q = CableModel::element_dofs(u_, e);
  const BeamPoint p = model_->element(e).evaluate(q, xi);
  SectionSample s;
  s.s_m = model_->element_s(e, xi);
  s.axial_strain = p.axial_strain;
  s.curvature_1_m = p.curvature_W.norm();
  s.axial_force_N = p.axial_force_N;
  s.bending_moment_Nm = p.bending_moment_Nm;
  s.bend_radius_m = p.bend_radius_m;
  s.stress_axial_Pa = p.axial_stress_Pa;
  s.stress_bending_Pa = p.bending_stress_Pa;
  s.stress_max_Pa = p.max_stress_Pa;
  if (!model_->torsion()) return s;
  const ElementReferenceTriads references{system_->references()[e], system_->references()[e + 1]};
  const TorsionElement& element = model_->torsion_element(e);
  const TorsionPoint t = element.evaluate(q, references, xi);
  s.twist_angle_rad = twist_before_rad + element.twist_from_start(q, references, xi);
  s.twist_rate_radpm = t.twist_curvature_radpm;
  s.torque_Nm = t.torque_Nm;
  // Shear at the surface of the equivalent solid circle: tau = T R / J, J = 2 I.
  const Section& section = model_->section();
  s.stress_shear_Pa =
      std::abs(t.torque_Nm) * section.outer_radius_m / (2.0 * section.second_moment_m4);
  s.stress_max_Pa =
      std::sqrt(p.max_stress_Pa * p.max_stress_Pa + 3.0 * s.stress_shear_Pa * s.stress_shear_Pa);
  return s;
}

CableStepResult CableRun::snapshot(const StepOutcome& outcome) const {
  CableStepResult out;
  const int n = model_->nodes();
  out.nodes_W.reserve(n);
  out.tangents_W.reserve(n);
  for (int i = 0; i < n; ++i) {
    out.nodes_W.emplace_back(u_.segment<3>(position_dof(i)));
    out.tangents_W.emplace_back(u_.segment<3>(tangent_dof(i)));
  }
  std::vector<NodeReaction> reactions;
  newton_->reactions(u_, constraints_, reactions);
  for (size_t a = 0; a < nodes_.size(); ++a) {
    const AttachmentSpec& spec = spec_.attachments[a];
    ReactionResult r;
    r.attachment = spec.name;
    Vec3 t_hat = u_.segment<3>(tangent_dof(nodes_[a])).normalized();
    SlidingResult slide;
    slide.attachment = spec.name;
    slide.s_m = spec.s_m;
    if (sliding_ && is_sliding(spec.kind)) {
      // The attachment's force and moment (about its point) are its rings'.
      const AttachmentTarget& target = targets_[a];
      slide.stop_force_N = 0.0;
      t_hat = Vec3::Zero();
      for (size_t k = first_ring_[a]; k < rings_.size() && rings_[k].attachment == a; ++k) {
        const SlidingTerms& t = newton_->sliding_terms()[k];
        const SlidingUnknowns& x = newton_->sliding()[k];
        const SlidingConstraint& c = constraints_.sliding(static_cast<int>(k));
        const Vec3 force_N = -t.multiplier_effective.head<3>();
        r.force_N += force_N;
        r.moment_Nm += (c.p_W - target.p_W).cross(force_N);
        if (c.holds_direction) {
          const Mat3 basis = basis_from_direction(c.axis_W);
          const Vec3 tangent_row = -(t.multiplier_effective[3] * basis.col(1) +
                                     t.multiplier_effective[4] * basis.col(2));
          r.moment_Nm += t.tangent_W.cross(tangent_row);
        }
        t_hat += t.tangent_W.normalized();
        if (x.stop != 0) {
          slide.stop = x.stop;
          slide.stop_force_N += std::abs(t.residual_sigma) / t.tangent_W.norm();
        }
      }
      t_hat.normalize();
      slide.s_m = sliding_arc_length(a);
    } else {
      for (const NodeReaction& reaction : reactions) {
        if (reaction.node != nodes_[a]) continue;
        r.force_N = reaction.force_N;
        r.moment_Nm = reaction.moment_Nm;
        r.torque_Nm = reaction.torque_Nm;
      }
    }
    for (const Retraction& retraction : retractions_) {
      if (retraction.attachment != a) continue;
      const RetractionPull& pull = loads_.pulls[retraction.pull];
      slide.retraction = true;
      slide.stroke_m = pull.depth(u_.segment<3>(position_dof(retraction.carriage_node)));
      slide.pull_N = load_factor_ * pull.force(slide.stroke_m);
    }
    if (is_sliding(spec.kind)) {
      slide.slip_m = slide.s_m - spec.s_m;
      slide.normal_force_N = (r.force_N - r.force_N.dot(t_hat) * t_hat).norm();
      out.sliding.push_back(slide);
    }
    out.reactions.push_back(r);
  }
  if (contact_ && system_->contact() != nullptr) {
    std::vector<ContactSample> samples;
    contact_->collect_samples(u_, samples);
    for (const ContactSample& s : samples) {
      ContactResult c;
      c.element = s.element;
      c.gauss_point = s.gauss_point;
      c.s_m = s.s_m;
      c.gap_m = s.gap_m;
      c.line_force_N_m = s.line_force_N_m;
      c.weight_m = s.weight_m;
      c.body = bodies_.body(body_indices_[s.body]).name();
      c.point_W = s.point_W;
      c.normal_W = s.normal_W;
      out.contact.push_back(c);
    }
  }
  if (contact_) {
    std::vector<double> gaps;
    std::vector<double> where;
    contact_->clearances(u_, gaps, where);
    for (size_t b = 0; b < gaps.size(); ++b) {
      out.clearance.push_back({bodies_.body(body_indices_[b]).name(), gaps[b], where[b]});
    }
  }
  double twist_rad = 0.0;  // at node e
  for (int e = 0; e < model_->elements(); ++e) {
    for (int k = 0; k < kSectionSamplesPerElement; ++k) {
      out.sections.push_back(sample(e, -1.0 + 2.0 * k / kSectionSamplesPerElement, twist_rad));
    }
    const SectionSample end = sample(e, 1.0, twist_rad);
    twist_rad = end.twist_angle_rad;
    if (e + 1 == model_->elements()) out.sections.push_back(end);
  }
  out.iterations = outcome.iterations;
  out.cutbacks = outcome.cutbacks;
  out.augmentations = outcome.augmentations;
  out.snap_throughs = outcome.snap_throughs;
  out.negative_eigenvalues = outcome.last.negative_eigenvalues;
  out.indefinite_iterations = outcome.indefinite_iterations;
  out.followed_paths = outcome.followed_paths;
  out.bifurcations = outcome.bifurcations;
  out.bifurcation_from = outcome.critical_from;
  out.bifurcation_to = outcome.critical_to;
  return out;
}

}  // namespace wiresim
