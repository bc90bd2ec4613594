// Cost of one element's internal force and tangent, with and without torsion: the torsion-free
// BeamElement (12 DOFs) against TorsionElement (14 DOFs: the same element plus the twist energy
// with its AutoDiff kinematic Hessians), both with the solver's default 6-point Gauss rule, on a
// bent, stretched and twisted state. Argument 1 = residual and tangent, 0 = residual only. The
// reported time per iteration is the time per element.
#include <cmath>

#include <benchmark/benchmark.h>

#include "beam/beam_element.h"
#include "beam/material_triad.h"
#include "beam/section.h"
#include "beam/torsion_element.h"

namespace wiresim {
namespace {

constexpr double kLengthM = 0.06;  // a 1.5 m cable in 25 elements
constexpr int kGaussPoints = 6;

Section bench_section() {
  return Section::circular(5.0e7, 0.01);
}

// An element on a circle of radius 2 m, stretched 0.1 %, its nodes rolled by 0.05 rad relative to
// each other, reference triads off the tangents.
ElementVector bent_twisted_state() {
  const double radius_m = 2.0, angle = kLengthM / radius_m;
  ElementVector q = ElementVector::Zero();
  q.segment<3>(element_hermite_dof(0)) = Vec3(0.0, 0.0, 0.0);
  q.segment<3>(element_hermite_dof(1)) = 1.001 * Vec3(1.0, 0.0, 0.01);
  q.segment<3>(element_hermite_dof(2)) =
      1.001 * radius_m * Vec3(std::sin(angle), 1.0 - std::cos(angle), 0.0);
  q.segment<3>(element_hermite_dof(3)) = 1.001 * Vec3(std::cos(angle), std::sin(angle), -0.01);
  q[element_twist_dof(0)] = 0.02;
  q[element_twist_dof(1)] = 0.07;
  return q;
}

ElementReferenceTriads bench_references() {
  const Vec3 tangent = Vec3(1.0, 0.05, 0.0).normalized();
  return {ReferenceTriad{tangent, Vec3(0.0, 0.0, 1.0)},
          ReferenceTriad{tangent, Vec3(0.0, 0.0, 1.0)}};
}

void BM_BeamElement(benchmark::State& state) {
  const BeamElement element(bench_section(), kLengthM, gauss_legendre(kGaussPoints));
  const ElementVector q = bent_twisted_state();
  ElementVector residual;
  ElementMatrix tangent;
  ElementMatrix* tangent_or_null = state.range(0) != 0 ? &tangent : nullptr;
  for (auto _ : state) {
    element.internal_force(q, residual, tangent_or_null);
    benchmark::DoNotOptimize(residual.data());
    benchmark::DoNotOptimize(tangent.data());
  }
}

void BM_TorsionElement(benchmark::State& state) {
  const Section section = bench_section();
  const TorsionElement element(section, default_torsional_stiffness(section), kLengthM,
                               gauss_legendre(kGaussPoints));
  const ElementVector q = bent_twisted_state();
  const ElementReferenceTriads references = bench_references();
  ElementVector residual;
  ElementMatrix tangent;
  ElementMatrix* tangent_or_null = state.range(0) != 0 ? &tangent : nullptr;
  for (auto _ : state) {
    element.internal_force(q, references, residual, tangent_or_null);
    benchmark::DoNotOptimize(residual.data());
    benchmark::DoNotOptimize(tangent.data());
  }
}

BENCHMARK(BM_BeamElement)->Arg(0)->Arg(1);
BENCHMARK(BM_TorsionElement)->Arg(0)->Arg(1);

}  // namespace
}  // namespace wiresim
