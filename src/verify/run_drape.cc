// A cable draped over a body under a line load: the mesh-vs-analytic cylinder comparison and the
// sphere balance check of `wiresim verify mesh`.
#include <algorithm>
#include <cmath>
#include <memory>

#include "contact/cylinder.h"
#include "contact/mesh_shapes.h"
#include "contact/penalty_contact.h"
#include "contact/sphere.h"
#include "contact/triangle_mesh.h"
#include "solver/cable_system.h"
#include "solver/newton.h"
#include "solver/step_control.h"
#include "verify/beam_measures.h"
#include "verify/contact_cases.h"

namespace wiresim {
namespace {

constexpr double kLength = 1.0;        // m, from x = -0.5 to 0.5
constexpr double kCableRadius = 0.01;  // m
constexpr double kBodyRadius = 0.1;    // m, centred on the origin
constexpr double kLoad = 20.0;         // N/m along -y
constexpr double kPenalty = 1.0e6;     // N/m^2
constexpr int kElements = 32;
constexpr int kLoadSteps = 10;

struct Drape {
  Eigen::VectorXd u;
  Vec3 contact_force_N = Vec3::Zero();
  Vec3 reaction_force_N = Vec3::Zero();
  double max_penetration_m = 0.0;
  int iterations = 0;
  bool converged = true;
};

// The cable starts straight and touching the top of the body, pinned at both ends at that
// height; the load is ramped in kLoadSteps steps.
Drape drape_over(const ContactBody& body, const CableModel& model) {
  CableSystem system(model);
  Loads loads;
  loads.line_loads.push_back({[](double) { return Vec3(0.0, -kLoad, 0.0); }});
  ContactSettings settings;
  settings.penalty_N_m2 = kPenalty;
  settings.cable_radius_m = kCableRadius;
  PenaltyContact contact(model.node_arc_lengths(), settings);
  contact.set_bodies({&body});
  system.set_contact(&contact);
  NewtonSettings newton_settings;
  NewtonSolver newton(system, newton_settings);
  StepController stepper(newton, model.dofs());
  const double top = kBodyRadius + kCableRadius;
  Constraints constraints(model.nodes());
  constraints.pin(0, Vec3(-0.5 * kLength, top, 0.0));
  constraints.pin(model.elements(), Vec3(0.5 * kLength, top, 0.0));
  const StepSetup setup = [&](double factor, Constraints&) { system.set_loads(loads, factor); };

  Drape drape;
  drape.u = model.straight_state(Vec3(-0.5 * kLength, top, 0.0), Vec3::UnitX());
  for (int k = 1; k <= kLoadSteps && drape.converged; ++k) {
    const StepOutcome step = stepper.advance(drape.u, double(k - 1) / kLoadSteps,
                                             double(k) / kLoadSteps, setup, constraints);
    drape.iterations += step.iterations;
    drape.converged = step.converged;
  }
  std::vector<ContactSample> samples;
  contact.collect_samples(drape.u, samples);
  for (const ContactSample& sample : samples) {
    drape.contact_force_N += sample.weight_m * sample.line_force_N_m * sample.normal_W;
    drape.max_penetration_m = std::max(drape.max_penetration_m, -sample.gap_m);
  }
  std::vector<NodeReaction> reactions;
  newton.reactions(drape.u, constraints, reactions);
  for (const NodeReaction& reaction : reactions) drape.reaction_force_N += reaction.force_N;
  return drape;
}

}  // namespace

MeshRow run_mesh_vs_cylinder(int facets) {
  const CableModel model(Section::circular(5.0e7, kCableRadius), kLength, kElements);
  const Vec3 p0(0.0, 0.0, -0.2);
  const Vec3 p1(0.0, 0.0, 0.2);
  const Cylinder cylinder(p0, p1, kBodyRadius);
  const TriangleMesh prism(make_cylinder_mesh(p0, p1, kBodyRadius, facets));
  const Drape exact = drape_over(cylinder, model);
  const Drape meshed = drape_over(prism, model);

  const Vec3 start(-0.5 * kLength, kBodyRadius + kCableRadius, 0.0);
  double u_max = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double s = kLength * i / 200.0;
    u_max = std::max(u_max, (position_at(model, exact.u, s) - (start + Vec3(s, 0.0, 0.0))).norm());
  }
  MeshRow row;
  row.facets = facets;
  row.converged = exact.converged && meshed.converged;
  row.difference = relative_l2_error(
      model, meshed.u, [&](double s) { return position_at(model, exact.u, s); }, u_max);
  row.contact_force_analytic_N = exact.contact_force_N.norm();
  row.contact_force_mesh_N = meshed.contact_force_N.norm();
  row.newton_iterations_mesh = meshed.iterations;
  return row;
}

SphereRow run_sphere_press() {
  const CableModel model(Section::circular(5.0e7, kCableRadius), kLength, kElements);
  const Sphere sphere(Vec3::Zero(), kBodyRadius);
  const Drape drape = drape_over(sphere, model);
  const Vec3 load_N(0.0, -kLoad * kLength, 0.0);
  SphereRow row;
  row.converged = drape.converged;
  row.contact_force_N = drape.contact_force_N.norm();
  row.reaction_sum_N = drape.reaction_force_N.norm();
  row.load_N = load_N.norm();
  row.balance_error =
      (drape.contact_force_N + drape.reaction_force_N + load_N).norm() / load_N.norm();
  row.max_penetration_m = drape.max_penetration_m;
  row.newton_iterations = drape.iterations;
  return row;
}

}  // namespace wiresim
