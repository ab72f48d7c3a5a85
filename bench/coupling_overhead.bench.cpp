// Coupling overhead: one coupled step against the bare fluid step of the same grid.
//  - 1000 particles at the dissertation's 4 cells per diameter in a periodic slot (walls in z),
//    solid fraction 0.1, DEM interval N = 20 (dissertation 2.5.2);
//  - one sphere at 16 cells per diameter in a 48^3 periodic box.
// Target (issue 11): coupled / bare <= 1.3 (1000 particles, 4 cells/D) and <= 1.5 (one sphere,
// 16 cells/D). Read the ratio of the reported times per step on the same run.
// Two bare baselines: `bare` is the driven flow alone, whose v and w stay exactly zero, so the
// flow engine skips their momentum solves (dormant components, cfd/incompressible_flow.hpp);
// `bare_3d` seeds v = w = 1e-12 m/s at one face so that all three components are solved, as
// they are in every coupled step (the particles stir all three). bare_3d is the fluid step the
// coupling wraps; the ratio against `bare` also charges the coupling with the two extra
// momentum solves the particles cause.
#include <benchmark/benchmark.h>

#include "coupling_cases.hpp"

using namespace proppant;
using namespace proppant::bench_cases;

namespace {
template <class Solver>
void coupled(benchmark::State& state, bool slot) {
  Solver s = make_case<Solver>(slot);
  s.step();  // warm-up: plans, covers
  for (auto _ : state) s.step();
  state.counters["particles"] = static_cast<double>(s.particles().size());
  state.SetItemsProcessed(state.iterations() * s.geometry().grid().cell_count());
}

void bare_flow(benchmark::State& state, bool slot, bool all_components) {
  BareFlow flow = make_bare(slot, all_components);
  flow.step(bare_dt);
  for (auto _ : state) flow.step(bare_dt);
  state.SetItemsProcessed(state.iterations() * flow.grid().cell_count());
}

void bare(benchmark::State& state, bool slot) { bare_flow(state, slot, false); }
void bare_3d(benchmark::State& state, bool slot) { bare_flow(state, slot, true); }

void coupled_fd(benchmark::State& state, bool slot) { coupled<FD>(state, slot); }
void coupled_df(benchmark::State& state, bool slot) { coupled<DF>(state, slot); }
}  // namespace

BENCHMARK_CAPTURE(bare, slot_4cpd, true)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(bare_3d, slot_4cpd, true)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(coupled_fd, fictitious_domain_slot_1000_at_4cpd, true)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(coupled_df, direct_forcing_slot_1000_at_4cpd, true)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(bare, cube_16cpd, false)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(bare_3d, cube_16cpd, false)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(coupled_fd, fictitious_domain_one_sphere_at_16cpd, false)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(coupled_df, direct_forcing_one_sphere_at_16cpd, false)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
