// One time step of the flow engine (AB2/Crank-Nicolson predictor + FFT projection):
//   - the 2D lid-driven cavity (N^2 x 1, Re = 100, dt = 0.5/N), the OpenFOAM comparison case;
//   - a 3D periodic slot (N^3, walls normal to y, driven by a mean pressure gradient);
//   - the same slot with a power-law fluid (n = 0.5, dissertation 3.3): shear-rate and viscosity
//     update at the mid-step, conjugate-gradient Crank-Nicolson solves, explicit transposed stress.
// Reported: cells/s (items).
#include <benchmark/benchmark.h>

#include "proppant/cfd.hpp"
#include "proppant/cfd/validation/cavity.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

static void BM_CavityStep(benchmark::State& state) {
  const Index n = state.range(0);
  FlowParams p;
  p.density = 1.0;
  p.planning = FftPlanning::measure;
  auto flow = validation::make_unit_cavity(n, 100.0, p);
  const MacGrid& grid = flow.grid();
  const double dt = 0.5 / static_cast<double>(n);
  for (int s = 0; s < 50; ++s) flow.step(dt);  // leave the start-up transient
  for (auto _ : state) flow.step(dt);
  state.SetItemsProcessed(state.iterations() * grid.cell_count());
}
BENCHMARK(BM_CavityStep)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

// A 3D periodic slot of the given fluid: walls normal to y, a mean-gradient drive, a Poiseuille-like
// start with a small x-periodic perturbation; `warm_up` steps before timing.
template <class Fluid>
static void slot_step(benchmark::State& state, const Fluid& fluid, int warm_up, int threads = 1) {
  const Index n = state.range(0);
  const MacGrid grid({n, n, n}, Vec3(1.0, 1.0, 1.0));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  FlowParams p;
  p.density = 1.0;
  p.planning = FftPlanning::measure;
  p.threads = threads;
  IncompressibleFlow flow(grid, bc, fluid, p);
  flow.set_drive(MeanPressureGradient{Vec3(0.08, 0.0, 0.0)});
  flow.set_velocity(
      [](const Vec3& x) { return Vec3(4.0 * x[1] * (1.0 - x[1]), 0.01 * std::sin(6.283 * x[0]), 0.0); });
  const double dt = 0.25 / static_cast<double>(n);
  for (int s = 0; s < warm_up; ++s) flow.step(dt);
  for (auto _ : state) flow.step(dt);
  state.SetItemsProcessed(state.iterations() * grid.cell_count());
}

static void BM_PeriodicSlotStep(benchmark::State& state) { slot_step(state, rheology::Newtonian({0.01}), 0); }
BENCHMARK(BM_PeriodicSlotStep)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

// The same Newtonian slot (64^3) on range(1) threads (FlowParams::threads; OpenMP loops + FFTW
// threads): the speed-up of one run on the machine's cores. Wall time (UseRealTime): CPU time
// sums the threads.
static void BM_PeriodicSlotStepThreads(benchmark::State& state) {
  slot_step(state, rheology::Newtonian({0.01}), 0, static_cast<int>(state.range(1)));
}
BENCHMARK(BM_PeriodicSlotStepThreads)
    ->Args({64, 1})
    ->Args({64, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Past the first (Euler, unextrapolated) step.
static void BM_PowerLawSlotStep(benchmark::State& state) {
  slot_step(state, rheology::PowerLaw({0.01, 0.5, 1e-3}), 5);
}
BENCHMARK(BM_PowerLawSlotStep)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
