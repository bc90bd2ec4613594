// t1, pure torsion: a straight rod clamped at both ends with the roll held, the far clamp turned
// about the axis by phi. Nothing bends, so the rod stays straight and carries the uniform torque
// GJ phi / L (equal and opposite at the clamps) and its twist is phi -- also past half and full
// turns, which the twist DOFs reach only through the reference triads carried step by step.
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "beam/smallest_rotation.h"
#include "solver/newton.h"
#include "solver/step_control.h"
#include "verify/torsion_cases.h"
#include "verify/verify_case.h"

namespace wiresim {

namespace {

// The twist from the first clamp to the second: the integral of kappa_3 along the rod (rad).
double twist_along(const CableModel& model, const CableSystem& system, const Eigen::VectorXd& u) {
  double twist = 0.0;
  for (int e = 0; e < model.elements(); ++e) {
    const ElementReferenceTriads references{system.references()[e], system.references()[e + 1]};
    twist +=
        model.torsion_element(e).twist_from_start(CableModel::element_dofs(u, e), references, 1.0);
  }
  return twist;
}

}  // namespace

PureTorsionRow run_t1(double phi) {
  constexpr double kLength = 1.3, kEI = 1.5, kGJ = 0.9, kEA = 1e4;
  constexpr int kElements = 8;
  const CableModel model(Section::from_stiffness(kEA, kEI, 0.01), kLength, kElements, 6,
                         AxialStrain::kMinimallyConstrained, kGJ);
  CableSystem system(model);
  NewtonSettings settings;
  settings.residual_tolerance = 1e-12;  // the bound is 1e-10 of the torque
  settings.increment_tolerance = 1e-12;
  NewtonSolver newton(system, settings);
  StepController stepper(newton, model.dofs());
  Constraints constraints(model.nodes());
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  system.reset_references(u);
  const StepSetup setup = [&](double tau, Constraints& c) {
    c.clamp(0, Vec3::Zero(), Vec3::UnitX());
    c.hold_roll(0, Vec3::UnitY());
    c.clamp(kElements, Vec3(kLength, 0.0, 0.0), Vec3::UnitX());
    c.hold_roll(kElements, rotation_about(Vec3::UnitX(), tau * phi) * Vec3::UnitY());
  };

  PureTorsionRow row;
  row.phi = phi;
  // Steps of at most a quarter turn: a director target further than pi/2 away is ambiguous.
  row.steps = static_cast<int>(std::ceil(phi / (0.25 * std::numbers::pi)));
  row.converged = true;
  for (int k = 1; k <= row.steps && row.converged; ++k) {
    const StepOutcome step =
        stepper.advance(u, double(k - 1) / row.steps, double(k) / row.steps, setup, constraints);
    row.newton_iterations += step.iterations;
    row.converged = step.converged;
  }
  std::vector<NodeReaction> reactions;
  newton.reactions(u, constraints, reactions);
  for (const NodeReaction& r : reactions) {
    if (r.node == 0) row.torque_near_Nm = r.torque_Nm;
    if (r.node == kElements) row.torque_far_Nm = r.torque_Nm;
  }
  row.torque_exact_Nm = kGJ * phi / kLength;
  row.torque_error = std::max(std::abs(row.torque_far_Nm - row.torque_exact_Nm),
                              std::abs(row.torque_near_Nm + row.torque_exact_Nm)) /
                     row.torque_exact_Nm;
  row.twist = twist_along(model, system, u);
  row.twist_error = std::abs(row.twist - phi) / phi;
  return row;
}

CaseResult verify_t1() {
  CaseResult result{"t1", true, {}, {}};
  nlohmann::json rows = nlohmann::json::array();
  std::string table =
      "t1 pure torsion: L = 1.3, EI = 1.5, GJ = 0.9, EA = 1e4, 8 elements, far clamp turned by "
      "phi\n";
  table +=
      fmt::format("{:>9} {:>6} {:>7} {:>13} {:>13} {:>13} {:>10} {:>12} {:>10}\n", "phi", "steps",
                  "iters", "T far", "T near", "GJ phi/L", "T error", "twist", "tw error");
  const double pi = std::numbers::pi;
  for (const double phi : {0.4, 2.5, pi + 0.5, 2.0 * pi + 1.0, 4.0 * pi + 0.3}) {
    const PureTorsionRow row = run_t1(phi);
    const bool ok =
        row.converged && row.torque_error <= kT1Tolerance && row.twist_error <= kT1Tolerance;
    result.passed = result.passed && ok;
    rows.push_back({{"phi", phi},
                    {"steps", row.steps},
                    {"newton_iterations", row.newton_iterations},
                    {"converged", row.converged},
                    {"torque_far", row.torque_far_Nm},
                    {"torque_near", row.torque_near_Nm},
                    {"torque_exact", row.torque_exact_Nm},
                    {"torque_error", row.torque_error},
                    {"twist", row.twist},
                    {"twist_error", row.twist_error}});
    table += fmt::format(
        "{:>9.4f} {:>6} {:>7} {:>13.10f} {:>13.10f} {:>13.10f} {:>10.1e} {:>12.9f} {:>10.1e}{}\n",
        phi, row.steps, row.newton_iterations, row.torque_far_Nm, row.torque_near_Nm,
        row.torque_exact_Nm, row.torque_error, row.twist, row.twist_error, ok ? "" : "  FAIL");
  }
  result.json = {
      {"case", "t1"}, {"rows", rows}, {"tolerance", kT1Tolerance}, {"passed", result.passed}};
  result.text = table;
  return result;
}

}  // namespace wiresim
