// t2, roll-up with torsion: a cantilever of the rod with torsion under the end moment 2 pi EI / L
// normal to its plane bends into a full circle, so the tip comes back to the clamp. The moment
// has no component along the rod, so nothing twists it: the rod with torsion must give the planar
// answer of the torsion-free rod, with a twist that stays 0. The clamp holds the roll (the gauge:
// one held roll defines the twist); the tip is free.
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "beam/dof_layout.h"
#include "solver/newton.h"
#include "solver/step_control.h"
#include "verify/torsion_cases.h"
#include "verify/verify_case.h"

namespace wiresim {

namespace {

constexpr double kLength = 1.0, kEI = 1.0, kGJ = 0.8, kEA = 1e6;
constexpr int kSteps = 16;  // 22.5 degrees of end rotation each

struct RollUp {
  CableModel model;
  CableSystem system{model};
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  StepOutcome total;

  // torsional_stiffness nullopt: the torsion-free rod of the thesis, for comparison.
  RollUp(int elements, std::optional<double> torsional_stiffness)
      : model(Section::from_stiffness(kEA, kEI, 0.01), kLength, elements, 6,
              AxialStrain::kMinimallyConstrained, torsional_stiffness) {
    system.reset_references(u);
    Loads loads;
    loads.point_moments.push_back(
        {elements, Vec3(0.0, 0.0, 2.0 * std::numbers::pi * kEI / kLength)});
    NewtonSolver newton(system, NewtonSettings{});
    StepController stepper(newton, model.dofs());
    Constraints constraints(model.nodes());
    constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
    if (model.torsion()) constraints.hold_roll(0, Vec3::UnitY());
    const StepSetup setup = [&](double factor, Constraints&) { system.set_loads(loads, factor); };
    total.converged = true;
    for (int k = 1; k <= kSteps && total.converged; ++k) {
      const StepOutcome step =
          stepper.advance(u, double(k - 1) / kSteps, double(k) / kSteps, setup, constraints);
      total.iterations += step.iterations;
      total.cutbacks += step.cutbacks;
      total.converged = step.converged;
    }
  }

  [[nodiscard]] Vec3 tip() const { return u.segment<3>(position_dof(model.elements())); }
};

}  // namespace

RollUpRow run_t2(int elements) {
  const RollUp rod(elements, kGJ);
  const RollUp torsion_free(elements, std::nullopt);
  RollUpRow row;
  row.elements = elements;
  row.steps = kSteps;
  row.newton_iterations = rod.total.iterations;
  row.cutbacks = rod.total.cutbacks;
  row.converged = rod.total.converged && torsion_free.total.converged;
  row.tip_error = rod.tip().norm() / kLength;
  row.difference_torsion_free = (rod.tip() - torsion_free.tip()).norm() / kLength;
  double twist = 0.0;  // accumulated from the clamp
  for (int e = 0; e < elements; ++e) {
    const ElementReferenceTriads references{rod.system.references()[e],
                                            rod.system.references()[e + 1]};
    twist += rod.model.torsion_element(e).twist_from_start(CableModel::element_dofs(rod.u, e),
                                                           references, 1.0);
    row.max_twist = std::max(row.max_twist, std::abs(twist));
  }
  for (int i = 0; i <= elements; ++i) {
    row.max_out_of_plane =
        std::max(row.max_out_of_plane, std::abs(rod.u[position_dof(i, 2)]) / kLength);
  }
  return row;
}

CaseResult verify_t2() {
  CaseResult result{"t2", true, {}, {}};
  nlohmann::json rows = nlohmann::json::array();
  std::string table =
      "t2 roll-up with torsion: cantilever L = 1, EI = 1, GJ = 0.8, EA = 1e6, end moment "
      "2 pi EI/L -> full circle\n";
  table += fmt::format("{:>9} {:>6} {:>7} {:>9} {:>14} {:>9} {:>7} {:>11} {:>11} {:>13}\n",
                       "elements", "steps", "iters", "cutbacks", "|tip-clamp|/L", "bound", "order",
                       "max twist", "max |z|/L", "vs GJ-free/L");
  double previous = 0.0, error_4 = 0.0, error_32 = 0.0;
  for (int elements = 4; elements <= 32; elements *= 2) {
    const RollUpRow row = run_t2(elements);
    const double bound = kT2ErrorConstant / std::pow(double(elements), 4);
    const bool ok = row.converged && row.tip_error <= bound && row.max_twist <= kT2TwistTolerance &&
                    row.max_out_of_plane <= kT2TwistTolerance &&
                    row.difference_torsion_free <= kT2TwistTolerance;
    result.passed = result.passed && ok;
    if (elements == 4) error_4 = row.tip_error;
    if (elements == 32) error_32 = row.tip_error;
    const std::string order =
        previous > 0.0 ? fmt::format("{:.2f}", std::log2(previous / row.tip_error)) : "";
    previous = row.tip_error;
    rows.push_back({{"elements", elements},
                    {"steps", row.steps},
                    {"newton_iterations", row.newton_iterations},
                    {"cutbacks", row.cutbacks},
                    {"converged", row.converged},
                    {"tip_error", row.tip_error},
                    {"bound", bound},
                    {"max_twist", row.max_twist},
                    {"max_out_of_plane", row.max_out_of_plane},
                    {"difference_torsion_free", row.difference_torsion_free}});
    table += fmt::format(
        "{:>9} {:>6} {:>7} {:>9} {:>14.3e} {:>9.1e} {:>7} {:>11.1e} {:>11.1e} {:>13.1e}{}\n",
        elements, row.steps, row.newton_iterations, row.cutbacks, row.tip_error, bound, order,
        row.max_twist, row.max_out_of_plane, row.difference_torsion_free, ok ? "" : "  FAIL");
  }
  const double order = std::log(error_4 / error_32) / std::log(8.0);
  const bool order_ok = order >= kT2MinimumOrder;
  result.passed = result.passed && order_ok;
  table += fmt::format("observed order between 4 and 32 elements: {:.2f} (required >= {:.1f}){}\n",
                       order, kT2MinimumOrder, order_ok ? "" : "  FAIL");
  result.json = {{"case", "t2"},
                 {"rows", rows},
                 {"order", order},
                 {"minimum_order", kT2MinimumOrder},
                 {"twist_tolerance", kT2TwistTolerance},
                 {"passed", result.passed}};
  result.text = table;
  return result;
}

}  // namespace wiresim
