// `wiresim verify b3 | b4 | mesh`: the contact benchmarks with their acceptance bounds.
#include <cmath>

#include <fmt/format.h>

#include "verify/contact_cases.h"
#include "verify/verify_case.h"

namespace wiresim {
namespace {

constexpr double kB3MaxGapError = 1e-9;          // issue #3: >= 2 contact Gauss points
constexpr double kB4MinOrder = 3.3;              // between 4 and 32 elements
constexpr double kB4MaxFinalError = 1e-6;        // 32 elements
constexpr double kB4MaxIterationsPerStep = 4.0;  // 16 elements, 100 steps
constexpr double kSphereMaxBalanceError = 1e-8;
constexpr double kMeshMinOrder = 1.5;  // difference vs facet count, 16 -> 256

double order(double coarse, double fine, double ratio) {
  return std::log(coarse / fine) / std::log(ratio);
}

}  // namespace

CaseResult verify_b3() {
  CaseResult result{"b3", true, {}, {}};
  nlohmann::json rows = nlohmann::json::array();
  std::string text = "B3 contact patch test: beam on a plane, gap must be -p/eps (thesis 5.4.1)\n";
  text += fmt::format("{:>13} {:>9} {:>15} {:>18}\n", "gauss points", "elements", "contact points",
                      "max rel gap error");
  for (int points = 1; points <= 6; ++points) {
    const B3Row row = run_b3(points);
    const bool ok = row.converged && (points < 2 || row.max_rel_gap_error <= kB3MaxGapError);
    result.passed = result.passed && ok;
    rows.push_back({{"gauss_points", points},
                    {"elements", row.elements},
                    {"contact_points", row.contact_points},
                    {"max_rel_gap_error", row.max_rel_gap_error},
                    {"converged", row.converged}});
    text += fmt::format("{:>13} {:>9} {:>15} {:>18.3e}{}\n", points, row.elements,
                        row.contact_points, row.max_rel_gap_error, ok ? "" : "  FAIL");
  }
  text += fmt::format(
      "bound: {:.0e} for 2 or more points (one point does not integrate the "
      "consistent load)\n",
      kB3MaxGapError);
  result.json = {
      {"case", "b3"}, {"rows", rows}, {"bound", kB3MaxGapError}, {"passed", result.passed}};
  result.text = text;
  return result;
}

CaseResult verify_b4() {
  CaseResult result{"b4", true, {}, {}};
  nlohmann::json rows = nlohmann::json::array();
  std::string text =
      "B4 beam twisted around a rigid cylinder into a helix (thesis 5.4.2), 100 steps\n";
  text += fmt::format("{:>9} {:>12} {:>7} {:>9} {:>22}\n", "elements", "L2 error", "iters",
                      "per step", "per step w/o curvature");
  std::vector<B4Row> all;
  for (int elements = 1; elements <= 32; elements *= 2) {
    const B4Row row = run_b4(elements);
    const B4Row thesis = run_b4(elements, 100, /*curvature_term=*/false);
    nlohmann::json json_row = {
        {"elements", elements},
        {"l2_error", row.l2_error},
        {"steps", row.steps},
        {"newton_iterations", row.newton_iterations},
        {"newton_iterations_without_curvature_term", thesis.newton_iterations},
        {"cutbacks", row.cutbacks},
        {"converged", row.converged}};
    const double per_step = double(row.newton_iterations) / row.steps;
    bool ok = row.converged;
    if (elements == 16) ok = ok && per_step <= kB4MaxIterationsPerStep;
    if (elements == 32) ok = ok && row.l2_error < kB4MaxFinalError;
    result.passed = result.passed && ok;
    rows.push_back(json_row);
    text += fmt::format("{:>9} {:>12.3e} {:>7} {:>9.2f} {:>22.2f}{}\n", elements, row.l2_error,
                        row.newton_iterations, per_step,
                        double(thesis.newton_iterations) / thesis.steps, ok ? "" : "  FAIL");
    all.push_back(row);
  }
  const double observed = order(all[2].l2_error, all[5].l2_error, 8.0);  // 4 -> 32 elements
  result.passed = result.passed && observed >= kB4MinOrder;
  text += fmt::format("observed order 4 -> 32 elements: {:.2f} (bound {:.1f}; thesis about 3.5)\n",
                      observed, kB4MinOrder);
  text += fmt::format("bounds: 32 elements error < {:.0e}; 16 elements <= {:.0f} iterations/step\n",
                      kB4MaxFinalError, kB4MaxIterationsPerStep);
  result.json = {{"case", "b4"}, {"rows", rows}, {"order", observed}, {"passed", result.passed}};
  result.text = text;
  return result;
}

CaseResult verify_mesh() {
  CaseResult result{"mesh", true, {}, {}};
  nlohmann::json rows = nlohmann::json::array();
  std::string text =
      "Cable draped over a tessellated cylinder vs the analytic cylinder (32 elements)\n";
  text += fmt::format("{:>7} {:>12} {:>7} {:>16} {:>16}\n", "facets", "difference", "ratio",
                      "force mesh [N]", "force exact [N]");
  double previous = 0.0;
  double first = 0.0;
  for (int facets = 16; facets <= 256; facets *= 2) {
    const MeshRow row = run_mesh_vs_cylinder(facets);
    const double ratio = previous > 0.0 ? previous / row.difference : 0.0;
    // The prism lies within R (1 - cos(pi/n)) of the cylinder, so the difference shrinks like
    // 1/n^2 overall; per doubling it depends on where the facet edges fall under the cable, so
    // only a monotone decrease is required row by row (the overall order is checked below).
    const bool ok = row.converged && (previous == 0.0 || row.difference < previous);
    if (facets == 16) first = row.difference;
    result.passed = result.passed && ok;
    rows.push_back({{"facets", facets},
                    {"difference", row.difference},
                    {"contact_force_mesh", row.contact_force_mesh_N},
                    {"contact_force_analytic", row.contact_force_analytic_N},
                    {"newton_iterations_mesh", row.newton_iterations_mesh},
                    {"converged", row.converged}});
    text += fmt::format("{:>7} {:>12.3e} {:>7} {:>16.6f} {:>16.6f}{}\n", facets, row.difference,
                        previous > 0.0 ? fmt::format("{:.2f}", ratio) : "",
                        row.contact_force_mesh_N, row.contact_force_analytic_N, ok ? "" : "  FAIL");
    previous = row.difference;
  }
  const double mesh_order = order(first, previous, 16.0);
  result.passed = result.passed && mesh_order >= kMeshMinOrder;
  text += fmt::format(
      "observed order 16 -> 256 facets: {:.2f} (bound {:.1f}; geometric error "
      "order 2)\n",
      mesh_order, kMeshMinOrder);
  const SphereRow sphere = run_sphere_press();
  const bool sphere_ok = sphere.converged && sphere.balance_error <= kSphereMaxBalanceError;
  result.passed = result.passed && sphere_ok;
  text += fmt::format(
      "sphere: contact {:.6f} N + reactions {:.6f} N balance the load {:.1f} N to "
      "{:.2e} (bound {:.0e}){}\n",
      sphere.contact_force_N, sphere.reaction_sum_N, sphere.load_N, sphere.balance_error,
      kSphereMaxBalanceError, sphere_ok ? "" : "  FAIL");
  result.json = {{"case", "mesh"},
                 {"rows", rows},
                 {"order", mesh_order},
                 {"sphere",
                  {{"contact_force", sphere.contact_force_N},
                   {"reaction_sum", sphere.reaction_sum_N},
                   {"load", sphere.load_N},
                   {"balance_error", sphere.balance_error},
                   {"converged", sphere.converged}}},
                 {"passed", result.passed}};
  result.text = text;
  return result;
}

}  // namespace wiresim
