// e1, Euler column past its buckling load: a clamped column loaded to 1.5 and 3 times its Euler
// load with a lateral imperfection of 1e-6 of the load, in the load ramp at default settings.
// Load control alone stalls where the straight column turns unstable; the step controller follows
// the path there, detects the bifurcation from the band LDL^T's inertia and switches to the
// buckled branch (solver/newton_path.cc). The tip is compared with the extensible elastica by
// shooting and with the inextensible closed form (verify/column_elastica.h).
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "beam/dof_layout.h"
#include "solver/cable_system.h"
#include "solver/newton.h"
#include "solver/step_control.h"
#include "verify/buckling_cases.h"
#include "verify/column_elastica.h"
#include "verify/verify_case.h"

namespace wiresim {
namespace {

constexpr double kLength = 1.0, kEI = 1.0, kEA = 1e6;
constexpr double kImperfection = 1e-6;  // lateral force / P
constexpr double kTipTolerance = 1e-5;  // times L (issue "The way to equilibrium")
constexpr double kReferenceSelfTolerance = 1e-9;
constexpr int kAccurateElements = 32;  // the tip bound holds from this mesh on
constexpr double kMinimumOrder = 3.0;
constexpr int kLoadSteps = 5;          // the job's default weight_steps
constexpr int kSnapIterations = 1000;  // the job's default snap_iterations

double euler_load() {
  return std::numbers::pi * std::numbers::pi * kEI / (4.0 * kLength * kLength);
}

}  // namespace

ColumnRow run_column(double factor, int elements) {
  const double compression = factor * euler_load();
  const double lateral = kImperfection * compression;
  const CableModel model(Section::from_stiffness(kEA, kEI, 0.01), kLength, elements);
  CableSystem system(model);
  Loads loads;
  loads.point_forces.push_back({elements, Vec3(-compression, lateral, 0.0)});
  NewtonSettings settings;  // as sim/cable_run.cc sets them for a job's cable
  settings.stabilise = true;
  NewtonSolver newton(system, settings);
  StepControlSettings step_settings;
  step_settings.snap_iterations = kSnapIterations;
  StepController stepper(newton, model.dofs(), step_settings);
  Constraints constraints(model.nodes());
  constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  system.reset_references(u);
  const StepSetup setup = [&](double tau, Constraints&) { system.set_loads(loads, tau); };

  ColumnRow row;
  row.factor = factor;
  row.elements = elements;
  row.converged = true;
  row.critical_from = row.critical_to = std::numeric_limits<double>::quiet_NaN();
  for (int k = 1; k <= kLoadSteps; ++k) {
    const double from = double(k - 1) / kLoadSteps, to = double(k) / kLoadSteps;
    const StepOutcome step = stepper.advance(u, from, to, setup, constraints);
    row.newton_iterations += step.iterations;
    row.followed_paths += step.followed_paths;
    if (row.first_indefinite_step == 0 && step.indefinite_iterations > 0) {
      row.first_indefinite_step = k;
      row.indefinite_from = factor * from;
      row.indefinite_to = factor * to;
    }
    if (std::isnan(row.critical_from) && step.bifurcations > 0) {
      row.critical_from = factor * step.critical_from;
      row.critical_to = factor * step.critical_to;
    }
    if (!step.converged) {
      row.converged = false;
      break;
    }
    row.negative_eigenvalues = step.last.negative_eigenvalues;
  }
  const Vec3 tip = u.segment<3>(position_dof(elements));
  row.tip_m = {tip.x(), tip.y()};
  const ColumnElastica reference =
      solve_column_elastica(kLength, kEI, kEA, compression, lateral, 4000);
  const ColumnElastica refined =
      solve_column_elastica(kLength, kEI, kEA, compression, lateral, 8000);
  row.reference_tip_m = reference.tip_m;
  row.reference_refinement_change_m = (reference.tip_m - refined.tip_m).norm();
  row.closed_form_tip_m = column_elastica_closed_form(kLength, kEI, compression).tip_m;
  return row;
}

CaseResult verify_e1() {
  CaseResult result;
  result.name = "e1";
  result.passed = true;
  nlohmann::json rows = nlohmann::json::array();
  std::string table = fmt::format(
      "Euler column: L = 1, EI = 1, EA = 1e6, clamped, tip load P with a lateral {:.0e} P, five "
      "load steps at default settings;\nP_E = pi^2 EI / (4 L^2) = {:.6f} N. Tip vs the extensible "
      "elastica (shooting) and the inextensible closed form\n",
      kImperfection, euler_load());
  table += fmt::format("{:>5} {:>9} {:>6} {:>16} {:>18} {:>10} {:>10} {:>10} {:>10} {:>10}\n",
                       "P/P_E", "elements", "Newton", "first indefinite", "bifurcation",
                       "tip along", "tip across", "|diff|/L", "vs closed", "ref self");
  nlohmann::json orders = nlohmann::json::array();
  for (double factor : {1.5, 3.0}) {
    std::vector<double> differences;
    for (int elements : {16, 32, 64}) {
      const ColumnRow row = run_column(factor, elements);
      const double difference = (row.tip_m - row.reference_tip_m).norm();
      const double closed_difference = (row.tip_m - row.closed_form_tip_m).norm();
      // The bifurcation is reported next to P_E: the load step that first met an indefinite
      // tangent spans it, and so does the bracket of the path's switch.
      const bool brackets = row.first_indefinite_step > 0 && row.indefinite_from < 1.0 &&
                            row.indefinite_to >= 1.0 && row.critical_from < 1.0 &&
                            row.critical_to >= 1.0;
      // Every mesh finishes on the stable branch; the tip bound holds from kAccurateElements on
      // (16 elements of a column bent through 150 degrees are 10 degrees each).
      differences.push_back(difference);
      const bool accurate = elements < kAccurateElements || difference <= kTipTolerance;
      const bool ok = row.converged && row.negative_eigenvalues == 0 && brackets && accurate &&
                      row.reference_refinement_change_m <= kReferenceSelfTolerance;
      result.passed = result.passed && ok;
      rows.push_back({{"factor", factor},
                      {"elements", elements},
                      {"converged", row.converged},
                      {"newton_iterations", row.newton_iterations},
                      {"followed_paths", row.followed_paths},
                      {"first_indefinite_step", row.first_indefinite_step},
                      {"indefinite_load", {row.indefinite_from, row.indefinite_to}},
                      {"bifurcation_load", {row.critical_from, row.critical_to}},
                      {"negative_eigenvalues", row.negative_eigenvalues},
                      {"tip", {row.tip_m.x(), row.tip_m.y()}},
                      {"reference_tip", {row.reference_tip_m.x(), row.reference_tip_m.y()}},
                      {"closed_form_tip", {row.closed_form_tip_m.x(), row.closed_form_tip_m.y()}},
                      {"difference", difference},
                      {"closed_form_difference", closed_difference},
                      {"reference_refinement_change", row.reference_refinement_change_m},
                      {"passed", ok}});
      table += fmt::format(
          "{:>5.1f} {:>9} {:>6} {:>3} ({:.2f}, {:.2f}] ({:.4f}, {:.4f}] {:>10.7f} {:>10.7f} "
          "{:>10.2e} {:>10.2e} {:>10.1e}{}\n",
          factor, elements, row.newton_iterations, row.first_indefinite_step, row.indefinite_from,
          row.indefinite_to, row.critical_from, row.critical_to, row.tip_m.x(), row.tip_m.y(),
          difference, closed_difference, row.reference_refinement_change_m, ok ? "" : "  FAIL");
    }
    // Hermite cubics: the tip converges at fourth order; at least third is asked.
    const double order = std::log2(differences[1] / differences[2]);
    const bool converges = order >= kMinimumOrder;
    result.passed = result.passed && converges;
    orders.push_back({{"factor", factor}, {"observed_order", order}, {"passed", converges}});
    table += fmt::format("      observed order of the tip error, 32 -> 64 elements: {:.2f}{}\n",
                         order, converges ? "" : "  FAIL");
  }
  table += fmt::format(
      "(first indefinite: the load step whose Newton iterations first met a negative pivot, and "
      "the loads it spans in P_E;\n bifurcation: the path points it lies between, in P_E; the "
      "tip bound {:.0e} L holds from {} elements on)\n",
      kTipTolerance, kAccurateElements);
  result.json = {{"case", "e1"},
                 {"euler_load", euler_load()},
                 {"imperfection", kImperfection},
                 {"rows", rows},
                 {"orders", orders},
                 {"tolerance", kTipTolerance},
                 {"tolerance_from_elements", kAccurateElements},
                 {"passed", result.passed}};
  result.text = table;
  return result;
}

}  // namespace wiresim
