// Cost of one Newton iteration's two parts -- residual+tangent assembly and the band
// factorisation+solve -- for cables of 25, 100 and 1000 elements. Both must scale linearly with
// the element count (the band half-width is fixed by the DOF layout), which the reported time per
// element shows.
#include <cmath>
#include <optional>

#include <benchmark/benchmark.h>

#include "beam/dof_layout.h"
#include "beam/section.h"
#include "solver/band_matrix.h"
#include "solver/band_solver.h"
#include "solver/cable_model.h"
#include "solver/cable_system.h"

namespace wiresim {
namespace {

// A cable curved into a quarter circle, so every element is bent and stretched (a straight
// state would let the element skip nothing, but curvature is the realistic case).
Eigen::VectorXd bent_state(const CableModel& model) {
  Eigen::VectorXd u(model.dofs());
  const double radius_m = 2.0 * model.length() / M_PI;
  for (int i = 0; i < model.nodes(); ++i) {
    const double angle = model.node_s(i) / radius_m * 1.001;
    u.segment<3>(position_dof(i)) = radius_m * Vec3(std::sin(angle), 1.0 - std::cos(angle), 0.0);
    u.segment<3>(tangent_dof(i)) = Vec3(std::cos(angle), std::sin(angle), 0.0);
    u[twist_dof(i)] = 0.01 * i;  // a little twist, which only the rod with torsion feels
  }
  return u;
}

// The torsion-free rod of the thesis, or (torsion) the rod with torsion, GJ = EI / 1.5.
CableModel make_cable(int elements, bool torsion = false) {
  const Section section = Section::circular(5.0e7, 0.01);
  return CableModel(
      section, 1.5, elements, 6, AxialStrain::kMinimallyConstrained,
      torsion ? std::optional<double>(default_torsional_stiffness(section)) : std::nullopt);
}

// Argument 0: elements; argument 1: 1 for the rod with torsion ("per_element" is the assembly
// time per element: issue "Cables that twist" asks for at most 1.6 times the torsion-free one).
void BM_AssembleResidualAndTangent(benchmark::State& state) {
  const int elements = static_cast<int>(state.range(0));
  const CableModel model = make_cable(elements, state.range(1) != 0);
  CableSystem system(model);
  system.set_loads(Loads{{LineLoad{[](double) { return Vec3(0.0, 0.0, -5.0); }}}, {}, {}, {}}, 1.0);
  Eigen::VectorXd u = bent_state(model);
  {
    // Reference triads of the untwisted state, then the twist back on.
    Eigen::VectorXd untwisted = u;
    system.reset_references(untwisted);
  }
  Eigen::VectorXd residual(model.dofs());
  SymmetricBandMatrix tangent(model.dofs(), kHalfBandwidth);
  for (auto _ : state) {
    system.assemble(u, residual, &tangent);
    benchmark::DoNotOptimize(residual.data());
  }
  state.counters["per_element"] = benchmark::Counter(
      static_cast<double>(elements),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_FactorizeAndSolve(benchmark::State& state) {
  const int elements = static_cast<int>(state.range(0));
  const CableModel model = make_cable(elements);
  CableSystem system(model);
  const Eigen::VectorXd u = bent_state(model);
  Eigen::VectorXd residual(model.dofs());
  SymmetricBandMatrix tangent(model.dofs(), kHalfBandwidth);
  system.assemble(u, residual, &tangent);
  // Clamp node 0 so the matrix is regular, as the Newton solver does with prescribed DOFs.
  for (int k = 0; k < kDofsPerNode; ++k) tangent.set_identity_row(node_dof(0, k));
  BandSolver solver(model.dofs(), kHalfBandwidth);
  Eigen::VectorXd rhs(model.dofs());
  for (auto _ : state) {
    if (!solver.factorize(tangent)) state.SkipWithError("singular tangent");
    rhs = residual;
    solver.solve(rhs);
    benchmark::DoNotOptimize(rhs.data());
  }
  state.counters["per_element"] = benchmark::Counter(
      static_cast<double>(elements),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_AssembleResidualAndTangent)
    ->ArgsProduct({{25, 100, 1000}, {0, 1}})
    ->ArgNames({"elements", "torsion"})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FactorizeAndSolve)->Arg(25)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace wiresim
