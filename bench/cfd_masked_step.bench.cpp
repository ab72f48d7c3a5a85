// One time step of a 3D periodic slot (walls normal to y as box faces, x and z periodic, mean
// pressure-gradient drive), 100 x 50 x 100 cells (h = 0.01), without and with one fixed solid
// sphere of diameter 0.2 (20 cells) given by the solid mask: the cost of static solid geometry.
// The sphere is solved with the exact treatment (masked Krylov solves) and with the immersed
// treatment (box FFT solves, solid_mask.hpp). All run in one binary, so the ratios (masked /
// unmasked) are read from one run; the unmasked step runs first and last.
// Reported: cells/s (items) and, for the masked step, the pressure and momentum iterations.
// Noise-free check: under callgrind with --collect-atstart=no only the timed steps are counted
// (valgrind --tool=callgrind --collect-atstart=no build/bench/bench_cfd_masked_step
//  --benchmark_filter=<name> --benchmark_min_time=0.01; instructions / iterations = per step),
// with PROPPANT_BENCH_FFTW=estimate so that separate processes get the same FFTW plans (measured
// plans depend on the timings seen while planning; in one process the wisdom is shared).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define PROPPANT_CALLGRIND_TOGGLE CALLGRIND_TOGGLE_COLLECT
#else
#define PROPPANT_CALLGRIND_TOGGLE
#endif

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {
void masked_slot_step(benchmark::State& state, bool with_sphere, SolidTreatment treatment) {
  const MacGrid grid({100, 50, 100}, Vec3(1.0, 0.5, 1.0));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  FlowParams p;
  p.density = 1.0;
  const char* planning = std::getenv("PROPPANT_BENCH_FFTW");
  p.planning = planning && std::string(planning) == "estimate" ? FftPlanning::estimate : FftPlanning::measure;
  p.solid_treatment = treatment;
  SolidMask mask;
  if (with_sphere) {
    const Vec3 centre(0.5, 0.25, 0.5);
    mask = SolidMask(grid, [&](const Vec3& x) { return (x - centre).norm() - 0.1; });
  }
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({0.01}), p, mask);
  flow.set_drive(MeanPressureGradient{Vec3(0.32, 0.0, 0.0)});  // u_max 1 without the sphere
  // Poiseuille start with a small perturbation in v and w, so that no component stays exactly at
  // rest (an unforced zero component skips its FFT solve; the unmasked step would then do half
  // the work of the masked one).
  flow.set_velocity([](const Vec3& x) {
    const double s = 0.01 * std::sin(2.0 * pi * x[0]);
    return Vec3(16.0 * x[1] * (0.5 - x[1]), s, s);
  });
  const double dt = 0.0025;  // Courant 0.25, nu dt / h^2 = 0.25 (immersed: one FFT solve per component)
  for (int s = 0; s < 3; ++s) flow.step(dt);
  PROPPANT_CALLGRIND_TOGGLE;
  for (auto _ : state) flow.step(dt);
  PROPPANT_CALLGRIND_TOGGLE;
  state.SetItemsProcessed(state.iterations() * grid.cell_count());
  state.counters["pressure_iterations"] = flow.last_step().pressure_iterations;
  state.counters["momentum_iterations"] = flow.last_step().momentum_iterations;
}
}  // namespace

static void BM_SlotStepUnmasked(benchmark::State& state) {
  masked_slot_step(state, false, SolidTreatment::exact);
}
static void BM_SlotStepSphereExact(benchmark::State& state) {
  masked_slot_step(state, true, SolidTreatment::exact);
}
static void BM_SlotStepSphereImmersed(benchmark::State& state) {
  masked_slot_step(state, true, SolidTreatment::immersed);
}
BENCHMARK(BM_SlotStepUnmasked)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SlotStepSphereExact)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SlotStepSphereImmersed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SlotStepUnmasked)->Unit(benchmark::kMillisecond);  // again: drift of the machine
