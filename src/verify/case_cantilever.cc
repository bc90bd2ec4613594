// Large-deflection cantilever under a dead tip force, against the extensible elastica computed
// independently by shooting (verify/elastica.h).
#include <fmt/format.h>

#include "beam/dof_layout.h"
#include "solver/cable_system.h"
#include "solver/newton.h"
#include "solver/step_control.h"
#include "verify/b2.h"
#include "verify/elastica.h"
#include "verify/verify_case.h"

namespace wiresim {
namespace {

constexpr double kTipTolerance = 1e-4;  // times L (issue #2)
constexpr double kReferenceSelfTolerance =
    1e-9;  // change of the reference under refinement, times L

}  // namespace

CantileverRow run_cantilever(double load, int elements) {
  constexpr double kLength = 1.0, kEI = 1.0, kEA = 1e6;
  const double force = load * kEI / (kLength * kLength);
  const int steps = std::max(4, static_cast<int>(2 * load));
  const CableModel model(Section::from_stiffness(kEA, kEI, 0.01), kLength, elements);
  CableSystem system(model);
  Loads loads;
  loads.point_forces.push_back({elements, Vec3(0.0, -force, 0.0)});
  NewtonSolver newton(system, NewtonSettings{});
  StepController stepper(newton, model.dofs());
  Constraints constraints(model.nodes());
  constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  const StepSetup setup = [&](double factor, Constraints&) { system.set_loads(loads, factor); };

  CantileverRow row;
  row.load = load;
  row.elements = elements;
  row.converged = true;
  for (int k = 1; k <= steps; ++k) {
    const StepOutcome step =
        stepper.advance(u, double(k - 1) / steps, double(k) / steps, setup, constraints);
    row.newton_iterations += step.iterations;
    if (!step.converged) {
      row.converged = false;
      break;
    }
  }
  row.tip_m = u.segment<3>(position_dof(elements));
  const ElasticaSolution reference = solve_cantilever_elastica(kLength, kEI, kEA, force, 4000);
  const ElasticaSolution refined = solve_cantilever_elastica(kLength, kEI, kEA, force, 8000);
  row.reference_tip_m = Vec3(reference.tip_m.x(), reference.tip_m.y(), 0.0);
  row.reference_refinement_change_m = (reference.tip_m - refined.tip_m).norm();
  return row;
}

CaseResult verify_cantilever() {
  CaseResult result;
  result.name = "cantilever";
  result.passed = true;
  nlohmann::json rows = nlohmann::json::array();
  std::string table =
      "Cantilever under a tip force: L = 1, EI = 1, EA = 1e6, 16 elements, vs extensible "
      "elastica\n";
  table += fmt::format("{:>8} {:>9} {:>11} {:>11} {:>11} {:>11} {:>10} {:>10}\n", "PL^2/EI",
                       "elements", "tip x", "tip y", "ref x", "ref y", "|diff|/L", "ref self");
  for (double load : {1.0, 2.0, 5.0, 10.0}) {
    const CantileverRow row = run_cantilever(load);
    const double difference = (row.tip_m - row.reference_tip_m).norm();
    const bool ok = row.converged && difference <= kTipTolerance &&
                    row.reference_refinement_change_m <= kReferenceSelfTolerance;
    result.passed = result.passed && ok;
    rows.push_back({{"load", load},
                    {"elements", row.elements},
                    {"newton_iterations", row.newton_iterations},
                    {"converged", row.converged},
                    {"tip", {row.tip_m.x(), row.tip_m.y(), row.tip_m.z()}},
                    {"reference_tip",
                     {row.reference_tip_m.x(), row.reference_tip_m.y(), row.reference_tip_m.z()}},
                    {"difference", difference},
                    {"reference_refinement_change", row.reference_refinement_change_m}});
    table += fmt::format(
        "{:>8.1f} {:>9} {:>11.7f} {:>11.7f} {:>11.7f} {:>11.7f} {:>10.2e} {:>10.1e}{}\n", load,
        row.elements, row.tip_m.x(), row.tip_m.y(), row.reference_tip_m.x(),
        row.reference_tip_m.y(), difference, row.reference_refinement_change_m, ok ? "" : "  FAIL");
  }
  result.json = {{"case", "cantilever"},
                 {"rows", rows},
                 {"tolerance", kTipTolerance},
                 {"passed", result.passed}};
  result.text = table;
  return result;
}

}  // namespace wiresim
