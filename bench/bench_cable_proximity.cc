// The cost of cable-cable clearance per converged step (contact/cable_proximity.h), which every
// step of a run with more than one cable pays after its solve. BM_Braid: three cables of 4 m with
// 50 elements each, wound round each other at 30 mm from a common bent axis (every part of each
// near the others: the tree prunes least). BM_ResultsFile: every step of a finished run, read
// from the results.json named by $WIRESIM_BENCH_RESULTS (skipped without it), e.g.
//   build/release/bin/wiresim run configs/kr120_three_cables.yaml --no-render
// then, with WIRESIM_BENCH_RESULTS=out/kr120_three_cables/results.json in the environment,
//   build/release/bench/bench_cable_proximity
// The time per iteration is per step; compare it with the run's solve time per step.
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>

#include "contact/cable_proximity.h"
#include "job/cable_mesh.h"
#include "sim/cable_clearances.h"
#include "sim/results_json.h"

namespace wiresim {
namespace {

using Eigen::Vector3d;

struct Cable {
  std::vector<Vector3d> nodes;
  std::vector<Vector3d> tangents;
  std::vector<double> node_s;
};

// Cable k of three wound round the axis (x, 0, 0.5 sin(x / 2)) at `wind` from it, 3 turns/m.
Cable braid_strand(int k, int elements) {
  constexpr double kLength = 4.0, kWind = 0.03, kTurns = 3.0;
  Cable c;
  const auto at = [&](double s) -> Vector3d {
    const double phase = 2.0 * std::numbers::pi * (kTurns * s + k / 3.0);
    return {s, kWind * std::cos(phase), 0.5 * std::sin(0.5 * s) + kWind * std::sin(phase)};
  };
  for (int i = 0; i <= elements; ++i) {
    const double s = kLength * i / elements;
    const double h = 1e-6;
    c.node_s.push_back(s);
    c.nodes.push_back(at(s));
    c.tangents.push_back((at(s + h) - at(s - h)) / (2.0 * h));
  }
  return c;
}

void BM_Braid(benchmark::State& state) {
  const int elements = static_cast<int>(state.range(0));
  std::vector<Cable> cables;
  for (int k = 0; k < 3; ++k) cables.push_back(braid_strand(k, elements));
  std::vector<TubeCentreline> lines;
  for (const Cable& c : cables) lines.push_back({c.nodes, c.tangents, c.node_s, 0.008, 0.016});
  double smallest = 0.0;
  for (auto _ : state) {
    const std::vector<TubeProximity> found = tube_proximities(lines);
    smallest = found.front().clearance_m;
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["clearance_mm"] = 1e3 * smallest;
}
BENCHMARK(BM_Braid)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_ResultsFile(benchmark::State& state) {
  const char* path = std::getenv("WIRESIM_BENCH_RESULTS");
  if (path == nullptr) {
    state.SkipWithError("set WIRESIM_BENCH_RESULTS to a results.json");
    return;
  }
  const ResultsFile file = read_results(path);
  const Job job = results_job(file);
  std::vector<std::vector<double>> node_s;
  for (const ResultsCable& c : file.cables) node_s.push_back(c.node_s_m);
  const std::vector<StepResult>& steps = file.run.steps;
  size_t k = 0;
  for (auto _ : state) {
    const std::vector<CableClearance> found = cable_clearances(job, node_s, steps[k].cables);
    benchmark::DoNotOptimize(found.data());
    k = (k + 1) % steps.size();
  }
  state.counters["steps"] = static_cast<double>(steps.size());
  state.counters["solve_ms_per_step"] =
      1e3 * file.run.summary.solve_seconds / static_cast<double>(steps.size());
}
BENCHMARK(BM_ResultsFile)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace wiresim
