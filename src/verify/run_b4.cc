// B4: a beam twisted around a rigid cylinder into a helix (thesis 5.4.2, app. B).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "contact/cylinder.h"
#include "contact/penalty_contact.h"
#include "robot/slerp.h"
#include "solver/cable_system.h"
#include "solver/newton.h"
#include "solver/step_control.h"
#include "verify/beam_measures.h"
#include "verify/contact_cases.h"

namespace wiresim {
B4Row run_b4(int elements, int steps, bool curvature_term) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kLength = 5.0;
  constexpr double kBeamRadius = 0.01;
  constexpr double kCylinderRadius = 0.01;
  constexpr double kGap0 = -0.1 * kBeamRadius;
  const double r = kBeamRadius + kCylinderRadius + kGap0;  // centreline distance from the axis
  const double h = std::sqrt(std::pow(kLength / (2.0 * kPi), 2) - r * r);
  const Section section = Section::circular(1.0e9, kBeamRadius);
  const double ei = section.bending_stiffness_Nm2;
  // The line force a torsion-free rod needs to stay on this helix is EI kappa tau^2 toward the
  // axis (kappa = r/c^2, tau = h/c^2, c^2 = h^2 + r^2); the penalty makes -eps g0 equal to it.
  const double penalty = -ei * h * h * r / (std::pow(h * h + r * r, 3) * kGap0);

  const CableModel model(section, kLength, elements);
  CableSystem system(model);
  Cylinder cylinder(Vec3(-1.0, 0.0, 0.0), Vec3(kLength + 1.0, 0.0, 0.0), kCylinderRadius);
  ContactSettings settings;
  settings.penalty_N_m2 = penalty;
  settings.cable_radius_m = kBeamRadius;
  settings.curvature_term = curvature_term;
  PenaltyContact contact(model.node_arc_lengths(), settings);
  contact.set_bodies({&cylinder});
  system.set_contact(&contact);
  system.set_loads(Loads{}, 1.0);

  NewtonSettings newton_settings;
  NewtonSolver newton(system, newton_settings);
  StepController stepper(newton, model.dofs());
  Constraints constraints(model.nodes());
  const Vec3 start_W(0.0, r, 0.0);
  const Vec3 helix_tangent = Vec3(h, 0.0, r).normalized();  // at phi = 0 and at phi = 2 pi
  Eigen::VectorXd u = model.straight_state(start_W, Vec3::UnitX());
  const StepSetup setup = [&](double tau, Constraints& c) {
    const double phi = 2.0 * kPi * tau;
    const Vec3 tangent = slerp(Vec3::UnitX(), helix_tangent, tau);
    const Vec3 end_W(kLength + (2.0 * kPi * h - kLength) * tau, r * std::cos(phi),
                     r * std::sin(phi));
    c.clamp(0, start_W, tangent);
    c.clamp(elements, end_W, tangent);
  };
  setup(0.0, constraints);

  B4Row row;
  row.elements = elements;
  row.steps = steps;
  row.converged = true;
  for (int k = 1; k <= steps; ++k) {
    const StepOutcome step =
        stepper.advance(u, double(k - 1) / steps, double(k) / steps, setup, constraints);
    row.newton_iterations += step.iterations;
    row.cutbacks += step.cutbacks;
    if (!step.converged) {
      row.converged = false;
      break;
    }
  }
  const auto helix = [&](double s) {
    const double phi = 2.0 * kPi * s / kLength;
    return Vec3(h * phi, r * std::cos(phi), r * std::sin(phi));
  };
  // u_max: the largest distance between the helix and the straight start, sampled finely.
  double u_max = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double s = kLength * i / 1000.0;
    u_max = std::max(u_max, (helix(s) - (start_W + Vec3(s, 0.0, 0.0))).norm());
  }
  row.l2_error = relative_l2_error(model, u, helix, u_max);
  std::vector<ContactSample> samples;
  contact.collect_samples(u, samples);
  for (const ContactSample& sample : samples) {
    row.max_penetration_error =
        std::max(row.max_penetration_error, std::abs(sample.gap_m - kGap0) / std::abs(kGap0));
  }
  return row;
}

}  // namespace wiresim
