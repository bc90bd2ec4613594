// B2, 3D line load (thesis 4.4.2): Newton iterations per load step, quadratic convergence and the
// midpoint displacement under mesh refinement.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "beam/dof_layout.h"
#include "solver/cable_system.h"
#include "solver/newton.h"
#include "solver/step_control.h"
#include "verify/b2.h"
#include "verify/beam_measures.h"
#include "verify/verify_case.h"

namespace wiresim {
namespace {

constexpr double kMaxAverageIterations = 3.5;  // issue #2, meshes of >= 4 elements
constexpr double kMaxMidpointChange = 1e-3;    // relative change of the midpoint, 32 -> 64 elements

}  // namespace

B2Row run_b2(int elements, int steps, int history_step) {
  constexpr double kLength = 1000.0;
  const Section section = Section::square(1.0, 1.0);
  const double ei = section.bending_stiffness_Nm2;
  const double fx = 3.6e-8 * ei;
  const double fp = 2.0 * fx;
  const CableModel model(section, kLength, elements);
  CableSystem system(model);
  Loads loads;
  loads.line_loads.push_back({[=](double s) {
    const double phi = 2.0 * std::numbers::pi * s / kLength;
    return Vec3(fx, fp * std::sin(phi), fp * std::cos(phi));
  }});
  NewtonSolver newton(system, NewtonSettings{});
  StepController stepper(newton, model.dofs());
  Constraints constraints(model.nodes());
  constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  constraints.clamp(elements, Vec3(kLength, 0.0, 0.0), Vec3::UnitX());
  constraints.node(elements).prescribed[local_position_dof(0)] = false;  // u_x free at s = L
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  const StepSetup setup = [&](double factor, Constraints&) { system.set_loads(loads, factor); };

  B2Row row;
  row.elements = elements;
  row.steps = steps;
  row.converged = true;
  row.history_step = history_step;
  for (int k = 1; k <= steps; ++k) {
    const StepOutcome step =
        stepper.advance(u, double(k - 1) / steps, double(k) / steps, setup, constraints);
    row.newton_iterations += step.iterations;
    if (k == history_step) {
      const int recorded = std::min(step.last.iterations, NewtonReport::kHistory);
      row.residual_history.assign(step.last.history.begin(), step.last.history.begin() + recorded);
      row.increment_history.assign(step.last.increments.begin(),
                                   step.last.increments.begin() + recorded);
    }
    if (!step.converged) {
      row.converged = false;
      break;
    }
  }
  row.midpoint_m = position_at(model, u, 0.5 * kLength);
  return row;
}

CaseResult verify_b2() {
  CaseResult result;
  result.name = "b2";
  result.passed = true;
  nlohmann::json rows = nlohmann::json::array();
  std::string table = "B2 3D line load: 40 load steps (thesis 4.4.2)\n";
  table += fmt::format("{:>9} {:>6} {:>7} {:>9} {:>12} {:>12} {:>12}\n", "elements", "steps",
                       "iters", "per step", "mid x", "mid y", "mid z");
  std::vector<B2Row> all;
  for (int elements = 2; elements <= 64; elements *= 2) {
    const B2Row row = run_b2(elements);
    const double average = double(row.newton_iterations) / row.steps;
    const bool ok = row.converged && (elements < 4 || average <= kMaxAverageIterations);
    result.passed = result.passed && ok;
    rows.push_back({{"elements", row.elements},
                    {"steps", row.steps},
                    {"newton_iterations", row.newton_iterations},
                    {"iterations_per_step", average},
                    {"converged", row.converged},
                    {"midpoint", {row.midpoint_m.x(), row.midpoint_m.y(), row.midpoint_m.z()}}});
    table += fmt::format("{:>9} {:>6} {:>7} {:>9.2f} {:>12.4f} {:>12.4f} {:>12.4f}{}\n", elements,
                         row.steps, row.newton_iterations, average, row.midpoint_m.x(),
                         row.midpoint_m.y(), row.midpoint_m.z(), ok ? "" : "  FAIL");
    all.push_back(row);
  }
  // Mesh convergence: change of the midpoint between successive meshes.
  nlohmann::json changes = nlohmann::json::array();
  table += "midpoint change between successive meshes (relative to |midpoint displacement|):\n";
  for (size_t i = 1; i < all.size(); ++i) {
    const Eigen::Vector3d displacement = all[i].midpoint_m - Eigen::Vector3d(500.0, 0.0, 0.0);
    const double change = (all[i].midpoint_m - all[i - 1].midpoint_m).norm() / displacement.norm();
    changes.push_back(
        {{"from", all[i - 1].elements}, {"to", all[i].elements}, {"relative_change", change}});
    table += fmt::format("  {:>3} -> {:>3} elements: {:.3e}\n", all[i - 1].elements,
                         all[i].elements, change);
    if (i + 1 == all.size() && change > kMaxMidpointChange) result.passed = false;
  }
  // Quadratic convergence, printed for one step of the 16-element mesh.
  const B2Row& sixteen = all[3];
  table += fmt::format("Newton history of load step {} (16 elements): quadratic convergence\n",
                       sixteen.history_step);
  table += fmt::format("  {:>9} {:>14} {:>20}\n", "iteration", "update size", "relative residual");
  for (size_t i = 0; i < sixteen.residual_history.size(); ++i) {
    table += fmt::format("  {:>9} {:>14.3e} {:>20.3e}\n", i + 1, sixteen.increment_history[i],
                         sixteen.residual_history[i]);
  }
  result.json = {{"case", "b2"},
                 {"rows", rows},
                 {"midpoint_changes", changes},
                 {"residual_history",
                  {{"elements", 16},
                   {"step", sixteen.history_step},
                   {"relative_residuals", sixteen.residual_history},
                   {"update_sizes", sixteen.increment_history}}},
                 {"max_iterations_per_step", kMaxAverageIterations},
                 {"passed", result.passed}};
  result.text = table;
  return result;
}

}  // namespace wiresim
