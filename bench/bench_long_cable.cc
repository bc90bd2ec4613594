// Long cables at default settings: a heavy cantilever (L = 4 m, r = 20 mm, E = 1e7 Pa, 57 N/m)
// hung under its own weight in 20 load steps, from 25 to 10 000 elements. Prints whether every
// step converged (else the failing step as the label), Newton iterations per step and the solve
// time per element and iteration, which should stay flat (the band solve and assembly are linear
// in the element count). Finer meshes (an ->Arg(30000) below) show the limit: past ~20 000
// elements of this cable the increments stall at round-off (absolute coordinates lose the
// digits an element's length needs), which the performance issue records.
#include <string>

#include <benchmark/benchmark.h>

#include "beam/dof_layout.h"
#include "solver/cable_system.h"
#include "solver/newton.h"
#include "solver/step_control.h"

namespace wiresim {
namespace {

constexpr double kLength_m = 4.0, kRadius_m = 0.02, kYoungsModulus_Pa = 1e7;
constexpr double kWeight_N_m = 57.0;
constexpr int kLoadSteps = 20;

void BM_HeavyCantilever(benchmark::State& state) {
  const int elements = static_cast<int>(state.range(0));
  const CableModel model(Section::circular(kYoungsModulus_Pa, kRadius_m), kLength_m, elements);
  int iterations = 0, converged_steps = 0;
  for (auto _ : state) {
    CableSystem system(model);
    Loads loads;
    loads.line_loads.push_back({[](double) { return Vec3(0.0, 0.0, -kWeight_N_m); }});
    NewtonSolver newton(system, NewtonSettings{});
    StepController stepper(newton, model.dofs());
    Constraints constraints(model.nodes());
    constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
    Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
    const StepSetup setup = [&](double factor, Constraints&) { system.set_loads(loads, factor); };
    iterations = 0;
    converged_steps = 0;
    for (int k = 1; k <= kLoadSteps; ++k) {
      const StepOutcome step = stepper.advance(u, double(k - 1) / kLoadSteps,
                                               double(k) / kLoadSteps, setup, constraints);
      iterations += step.iterations;
      if (!step.converged) {
        state.SetLabel("load step " + std::to_string(k) + ": " + describe(step.last.outcome));
        break;
      }
      ++converged_steps;
    }
    benchmark::DoNotOptimize(u.data());
  }
  state.counters["all_converged"] = converged_steps == kLoadSteps ? 1 : 0;
  state.counters["iterations_per_step"] = double(iterations) / kLoadSteps;
  state.counters["time_per_element_iteration"] = benchmark::Counter(
      double(elements) * std::max(iterations, 1),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_HeavyCantilever)
    ->Arg(25)
    ->Arg(1000)
    ->Arg(10000)
    ->ArgName("elements")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace wiresim
