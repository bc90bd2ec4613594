// t4, Greenhill twist buckling: a rod clamped at both ends (positions and cross-section frames
// held) whose far end is turned about the axis by phi. The straight twisted rod is an equilibrium
// for every phi, but it loses stability at the torque T_cr = mu EI / L, tan(mu/2) = mu/2 (the
// first non-zero root; both ends clamped): phi_cr = mu EI / GJ. wiresim must see this as the first
// negative pivot of the free tangent's LDL^T on the straight branch (NewtonReport::
// negative_eigenvalues), and past it, with the stabilised Newton and a small imperfection, leave
// the straight branch for a stable buckled shape.
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "beam/dof_layout.h"
#include "beam/smallest_rotation.h"
#include "solver/newton.h"
#include "solver/step_control.h"
#include "verify/torsion_cases.h"
#include "verify/verify_case.h"

namespace wiresim {

namespace {

constexpr double kLength = 1.0, kEI = 1.0, kGJ = 0.7, kEA = 1e4;
// A director target further than pi/2 from the current one is ambiguous; pi/4 leaves room.
constexpr double kMaxTurnPerStep = 0.25 * std::numbers::pi;

// The twisted rod: turned from 0 to phi in equal steps of at most kMaxTurnPerStep, optionally
// under a lateral imperfection force at midspan.
struct TwistedRod {
  CableModel model;
  CableSystem system{model};
  NewtonSolver newton;
  StepController stepper;
  Constraints constraints{model.nodes()};
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  int iterations = 0;
  int cutbacks = 0;
  int negative_eigenvalues = -1;  // of the last converged step

  TwistedRod(int elements, bool stabilise)
      : model(Section::from_stiffness(kEA, kEI, 0.01), kLength, elements, 6,
              AxialStrain::kMinimallyConstrained, kGJ),
        newton(system, settings(stabilise)),
        stepper(newton, model.dofs(), step_settings()) {
    system.reset_references(u);
  }

  static NewtonSettings settings(bool stabilise) {
    NewtonSettings s;
    s.stabilise = stabilise;  // off: stay on the (unstable) straight branch to count its pivots
    s.max_iterations = 60;
    return s;
  }
  static StepControlSettings step_settings() {
    StepControlSettings s;
    s.snap_iterations = 500;  // only used with stabilise: the jump off the straight branch
    return s;
  }

  // Turns the far clamp from phi_from to phi_to; false when a step fails.
  bool turn(double phi_from, double phi_to) {
    const int elements = model.elements();
    const StepSetup setup = [&](double phi, Constraints& c) {
      c.clamp(0, Vec3::Zero(), Vec3::UnitX());
      c.hold_roll(0, Vec3::UnitY());
      c.clamp(elements, Vec3(kLength, 0.0, 0.0), Vec3::UnitX());
      c.hold_roll(elements, rotation_about(Vec3::UnitX(), phi) * Vec3::UnitY());
    };
    const int steps =
        std::max(1, static_cast<int>(std::ceil((phi_to - phi_from) / kMaxTurnPerStep)));
    for (int k = 1; k <= steps; ++k) {
      const double a = phi_from + (phi_to - phi_from) * (k - 1) / steps;
      const double b = phi_from + (phi_to - phi_from) * k / steps;
      const StepOutcome step = stepper.advance(u, a, b, setup, constraints);
      iterations += step.iterations;
      cutbacks += step.cutbacks;
      if (!step.converged) return false;
      negative_eigenvalues = step.last.negative_eigenvalues;
    }
    return true;
  }

  [[nodiscard]] double max_deflection() const {
    double d = 0.0;
    for (int i = 0; i < model.nodes(); ++i) {
      d = std::max(d, u.segment<2>(position_dof(i, 1)).norm() / kLength);
    }
    return d;
  }

  [[nodiscard]] NodeReaction far_reaction() const {
    std::vector<NodeReaction> reactions;
    newton.reactions(u, constraints, reactions);
    for (const NodeReaction& r : reactions) {
      if (r.node == model.elements()) return r;
    }
    return {};
  }
};

// Negative pivots of the straight rod turned by phi (-1 when a step fails).
int straight_negative_eigenvalues(int elements, double phi) {
  TwistedRod rod(elements, false);
  return rod.turn(0.0, phi) ? rod.negative_eigenvalues : -1;
}

}  // namespace

double greenhill_mu() {
  // The first positive root of tan x = x, i.e. of sin x - x cos x, by Newton from 4.5.
  double x = 4.5;
  for (int i = 0; i < 50; ++i) x -= (std::sin(x) - x * std::cos(x)) / (x * std::sin(x));
  return 2.0 * x;
}

TwistBucklingRow run_t4_critical(int elements) {
  TwistBucklingRow row;
  row.elements = elements;
  row.phi_reference = greenhill_mu() * kEI / kGJ;
  // Bracket: turn in quarter turns of pi/4 until the first negative pivot.
  double stable = 0.0, unstable = 0.0;
  {
    TwistedRod rod(elements, false);
    for (double phi = kMaxTurnPerStep; phi < 3.0 * row.phi_reference; phi += kMaxTurnPerStep) {
      ++row.probes;
      if (!rod.turn(phi - kMaxTurnPerStep, phi)) return row;
      if (rod.negative_eigenvalues != 0) {
        unstable = phi;
        row.negative_eigenvalues_past = rod.negative_eigenvalues;
        break;
      }
      stable = phi;
    }
  }
  if (unstable == 0.0) return row;
  // Bisect, each probe a fresh rod turned from 0 (no history to restore).
  while (unstable - stable > kT4Bracket * stable) {
    const double mid = 0.5 * (stable + unstable);
    const int negative = straight_negative_eigenvalues(elements, mid);
    ++row.probes;
    if (negative < 0) return row;
    if (negative > 0) row.negative_eigenvalues_past = negative;
    (negative == 0 ? stable : unstable) = mid;
  }
  row.converged = true;
  row.phi_critical = 0.5 * (stable + unstable);
  row.bracket_relative = (unstable - stable) / row.phi_critical;
  row.relative_error = std::abs(row.phi_critical - row.phi_reference) / row.phi_reference;
  return row;
}

BuckledRow run_t4_buckled(int elements, double factor) {
  BuckledRow row;
  row.elements = elements;
  row.factor = factor;
  const double phi = factor * greenhill_mu() * kEI / kGJ;
  TwistedRod rod(elements, true);
  // The imperfection: 1e-4 EI / L^2 along y at midspan, enough to pick a buckling direction.
  Loads imperfection;
  imperfection.point_forces.push_back(
      {elements / 2, Vec3(0.0, 1e-4 * kEI / (kLength * kLength), 0.0)});
  // It stays on: the buckled shape of the perfect rod may turn freely about the axis (turning the
  // whole shape about it and rolling every section back by the same angle changes no energy and
  // meets both clamps), a zero eigenvalue whose sign round-off decides. The small load fixes the
  // shape's direction, so "stable" means what it should.
  rod.system.set_loads(imperfection, 1.0);
  row.converged = rod.turn(0.0, phi);
  row.newton_iterations = rod.iterations;
  row.cutbacks = rod.cutbacks;
  row.negative_eigenvalues = rod.negative_eigenvalues;
  row.max_deflection = rod.max_deflection();
  const NodeReaction far = rod.far_reaction();
  row.torque_Nm = far.torque_Nm;
  row.end_force_N = far.force_N.x();
  row.torque_straight_Nm = kGJ * phi / kLength;
  row.negative_eigenvalues_straight = straight_negative_eigenvalues(elements, phi);
  return row;
}

CaseResult verify_t4() {
  CaseResult result{"t4", true, {}, {}};
  nlohmann::json rows = nlohmann::json::array();
  const double mu = greenhill_mu();
  std::string table = fmt::format(
      "t4 Greenhill twist buckling: L = 1, EI = 1, GJ = 0.7, EA = 1e4, both ends clamped; "
      "phi_cr = mu EI/GJ = {:.8f} (mu = {:.8f})\n",
      mu * kEI / kGJ, mu);
  table += fmt::format("{:>9} {:>14} {:>10} {:>10} {:>7} {:>11}\n", "elements", "phi_cr found",
                       "rel error", "bracket", "probes", "neg pivots");
  double error_16 = 0.0, error_32 = 0.0;
  for (const int elements : {8, 16, 32}) {
    const TwistBucklingRow row = run_t4_critical(elements);
    if (elements == 16) error_16 = row.relative_error;
    if (elements == 32) error_32 = row.relative_error;
    // 8 elements is printed to show the convergence; the bound is on the finer meshes.
    const bool bounded = elements >= 16;
    const bool ok = row.converged && (!bounded || row.relative_error <= kT4Tolerance);
    result.passed = result.passed && ok;
    rows.push_back({{"elements", elements},
                    {"phi_critical", row.phi_critical},
                    {"phi_reference", row.phi_reference},
                    {"relative_error", row.relative_error},
                    {"bounded", bounded},
                    {"bracket_relative", row.bracket_relative},
                    {"probes", row.probes},
                    {"negative_eigenvalues_past", row.negative_eigenvalues_past},
                    {"converged", row.converged}});
    table += fmt::format("{:>9} {:>14.8f} {:>10.2e} {:>10.1e} {:>7} {:>11}{}\n", elements,
                         row.phi_critical, row.relative_error, row.bracket_relative, row.probes,
                         row.negative_eigenvalues_past,
                         ok ? (bounded ? "" : "  (not bounded)") : "  FAIL");
  }
  // The element's order for the critical twist (printed, not bounded: the bound is on the error).
  const double order = std::log2(error_16 / error_32);
  table += fmt::format("observed order of phi_cr between 16 and 32 elements: {:.2f}\n", order);
  const BuckledRow buckled = run_t4_buckled(16, 1.2);
  const bool buckled_ok = buckled.converged && buckled.negative_eigenvalues == 0 &&
                          buckled.negative_eigenvalues_straight > 0 &&
                          buckled.max_deflection >= kT4MinimumDeflection;
  result.passed = result.passed && buckled_ok;
  table += fmt::format(
      "past it, 16 elements, phi = {:.1f} phi_cr, stabilised Newton: converged {}, negative "
      "pivots {} (straight branch: {}), max deflection {:.4f} L (required >= {:.3f}), torque "
      "{:.5f} (straight {:.5f}), axial end force {:.4f}, {} iterations, {} cutbacks{}\n",
      buckled.factor, buckled.converged, buckled.negative_eigenvalues,
      buckled.negative_eigenvalues_straight, buckled.max_deflection, kT4MinimumDeflection,
      buckled.torque_Nm, buckled.torque_straight_Nm, buckled.end_force_N, buckled.newton_iterations,
      buckled.cutbacks, buckled_ok ? "" : "  FAIL");
  result.json = {{"case", "t4"},
                 {"rows", rows},
                 {"mu", mu},
                 {"order", order},
                 {"tolerance", kT4Tolerance},
                 {"buckled",
                  {{"elements", buckled.elements},
                   {"factor", buckled.factor},
                   {"converged", buckled.converged},
                   {"negative_eigenvalues", buckled.negative_eigenvalues},
                   {"negative_eigenvalues_straight", buckled.negative_eigenvalues_straight},
                   {"max_deflection", buckled.max_deflection},
                   {"minimum_deflection", kT4MinimumDeflection},
                   {"torque", buckled.torque_Nm},
                   {"torque_straight", buckled.torque_straight_Nm},
                   {"end_force", buckled.end_force_N},
                   {"newton_iterations", buckled.newton_iterations},
                   {"cutbacks", buckled.cutbacks}}},
                 {"passed", result.passed}};
  result.text = table;
  return result;
}

}  // namespace wiresim
