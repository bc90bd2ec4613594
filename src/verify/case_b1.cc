// B1, pure bending (thesis 4.4.1): a clamped beam under an end moment M = EI pi / (2L) bends into
// a quarter circle of radius 2L/pi. Measures the relative L2 error for four slenderness ratios and
// 1..64 elements: order 4 for L/R = 10, membrane locking on coarse meshes of slender beams.
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "solver/cable_system.h"
#include "solver/newton.h"
#include "solver/step_control.h"
#include "verify/b1.h"
#include "verify/beam_measures.h"
#include "verify/verify_case.h"

namespace wiresim {

namespace {

constexpr double kLength = 1000.0;

struct B1Run {
  double l2_error;
  int newton_iterations;
  bool converged;
};

B1Run solve_b1(int slenderness, int elements, AxialStrain axial_strain) {
  constexpr int kLoadSteps = 10;
  const Section section = Section::square(1.0, kLength / slenderness);
  const CableModel model(section, kLength, elements, 6, axial_strain);
  CableSystem system(model);
  Loads loads;
  const double moment = section.bending_stiffness_Nm2 * std::numbers::pi / (2.0 * kLength);
  loads.point_moments.push_back({elements, Vec3(0.0, 0.0, moment)});
  NewtonSolver newton(system, NewtonSettings{});
  StepController stepper(newton, model.dofs());
  Constraints constraints(model.nodes());
  constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  const StepSetup setup = [&](double factor, Constraints&) { system.set_loads(loads, factor); };

  B1Run row{0.0, 0, true};
  for (int k = 1; k <= kLoadSteps; ++k) {
    const StepOutcome step =
        stepper.advance(u, double(k - 1) / kLoadSteps, double(k) / kLoadSteps, setup, constraints);
    row.newton_iterations += step.iterations;
    if (!step.converged) {
      row.converged = false;
      break;
    }
  }
  const double rho = 2.0 * kLength / std::numbers::pi;
  const auto exact = [rho](double s) {
    return Vec3(rho * std::sin(s / rho), rho * (1.0 - std::cos(s / rho)), 0.0);
  };
  const double u_max = (exact(kLength) - Vec3(kLength, 0.0, 0.0)).norm();
  row.l2_error = relative_l2_error(model, u, exact, u_max);
  return row;
}

}  // namespace

B1Row run_b1(int slenderness, int elements) {
  const B1Run run = solve_b1(slenderness, elements, AxialStrain::kMinimallyConstrained);
  const B1Run standard = solve_b1(slenderness, elements, AxialStrain::kStandard);
  return {slenderness,           elements,
          run.l2_error,          standard.l2_error,
          run.newton_iterations, run.converged && standard.converged};
}

double b1_observed_order(double coarse_error, double fine_error, int refinement_factor) {
  return std::log(coarse_error / fine_error) / std::log(double(refinement_factor));
}

const B1Bounds& b1_bounds() {
  static const B1Bounds bounds;
  return bounds;
}

CaseResult verify_b1() {
  CaseResult result;
  result.name = "b1";
  result.passed = true;
  nlohmann::json rows = nlohmann::json::array();
  std::string table =
      "B1 pure bending (thesis 4.4.1): relative L2 error, quarter circle of radius 2L/pi\n";
  table += "(last column: the thesis element without minimally constrained strains, which locks)\n";
  table += fmt::format("{:>11} {:>9} {:>12} {:>12} {:>7} {:>14}\n", "L/R", "elements", "L2 error",
                       "bound", "iters", "thesis element");
  double error_2 = 0.0, error_16 = 0.0;
  for (int slenderness : b1_bounds().slenderness) {
    for (int elements = 1; elements <= 64; elements *= 2) {
      const B1Row row = run_b1(slenderness, elements);
      const double bound = b1_error_bound(slenderness, elements);
      const bool ok = row.converged && row.l2_error <= bound;
      result.passed = result.passed && ok;
      if (slenderness == 10 && elements == 2) error_2 = row.l2_error;
      if (slenderness == 10 && elements == 16) error_16 = row.l2_error;
      rows.push_back({{"slenderness", slenderness},
                      {"elements", elements},
                      {"l2_error", row.l2_error},
                      {"bound", bound},
                      {"l2_error_standard_strain", row.l2_error_standard_strain},
                      {"newton_iterations", row.newton_iterations},
                      {"converged", row.converged}});
      table += fmt::format("{:>11} {:>9} {:>12.3e} {:>12.1e} {:>7} {:>14.3e}{}\n", slenderness,
                           elements, row.l2_error, bound, row.newton_iterations,
                           row.l2_error_standard_strain, ok ? "" : "  FAIL");
    }
  }
  const double order = b1_observed_order(error_2, error_16, 8);
  const bool order_ok = order >= b1_bounds().minimum_order;
  result.passed = result.passed && order_ok;
  table += fmt::format(
      "observed order for L/R = 10 between 2 and 16 elements: {:.2f} (required >= {:.1f}){}\n",
      order, b1_bounds().minimum_order, order_ok ? "" : "  FAIL");
  result.json = {{"case", "b1"},
                 {"rows", rows},
                 {"order_slenderness_10", order},
                 {"minimum_order", b1_bounds().minimum_order},
                 {"passed", result.passed}};
  result.text = table;
  return result;
}

}  // namespace wiresim
