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

#include "proppant/coupling.hpp"
#include "proppant/solver.hpp"

using namespace proppant;

namespace {
constexpr double h = 1e-4;  // cell [m]

geometry::Box slot_box() {
  return geometry::Box(
      {Vec3(96 * h, 96 * h, 36 * h),
       {96, 96, 36},
       {geometry::BoxAxis::periodic, geometry::BoxAxis::periodic, geometry::BoxAxis::walls}});
}
geometry::Box cube_box() {
  return geometry::Box(
      {Vec3(48 * h, 48 * h, 48 * h),
       {48, 48, 48},
       {geometry::BoxAxis::periodic, geometry::BoxAxis::periodic, geometry::BoxAxis::periodic}});
}

template <class Solver>
Solver make(const geometry::Box& box, int particles, double d) {
  typename Solver::Params p;
  p.flow.max_time_step = 20 * 2e-7;
  p.dem.time_step = 2e-7;
  p.dem.gravity = Vec3::Zero();
  p.dem.time_step_check = dem::TimeStepCheck::allow_unsafe;
  p.interval.fixed_substeps = 20;
  Solver s(box, rheology::Newtonian({1e-3}), {dem::Material{}}, p);
  s.flow().set_drive(cfd::MeanPressureGradient{Vec3(100.0, 0.0, 0.0)});
  // Particles on a lattice with spacing 1.55 d, jittered (deterministic).
  const Vec3 L(box.params().lengths);
  Rng rng(7);
  int placed = 0;
  const double step = 1.55 * d;  // 15 x 15 x 5 sites in the slot: 1000 placed
  for (double z = 0.6 * d; z < L.z() - 0.6 * d && placed < particles; z += step)
    for (double y = 0.6 * d; y < L.y() - 0.6 * d && placed < particles; y += step)
      for (double x = 0.6 * d; x < L.x() - 0.6 * d && placed < particles; x += step) {
        dem::ParticleSpec sp;
        sp.radius = 0.5 * d;
        sp.position = Vec3(x, y, z) + 0.02 * d * Vec3(rng.uniform(), rng.uniform(), rng.uniform());
        sp.velocity = Vec3(1e-3 * rng.uniform(), 0.0, 0.0);
        s.add_particle(sp);
        if (++placed == particles) break;
      }
  if (particles == 1) {
    s.dem().particles().position[0] = 0.5 * L;
  }
  return s;
}

template <class Solver>
void coupled(benchmark::State& state, bool slot) {
  const int particles = slot ? 1000 : 1;
  const double d = slot ? 4 * h : 16 * h;
  Solver s = make<Solver>(slot ? slot_box() : cube_box(), particles, d);
  s.step();  // warm-up: plans, covers
  for (auto _ : state) s.step();
  state.counters["particles"] = static_cast<double>(s.particles().size());
  state.SetItemsProcessed(state.iterations() * s.geometry().grid().cell_count());
}

void bare_flow(benchmark::State& state, bool slot, bool all_components) {
  const geometry::Box box = slot ? slot_box() : cube_box();
  cfd::FlowParams p;
  cfd::IncompressibleFlow flow(box.grid(), box.boundary(), rheology::Newtonian({1e-3}), p);
  flow.set_drive(cfd::MeanPressureGradient{Vec3(100.0, 0.0, 0.0)});
  if (all_components) {
    const Index q = box.grid().make_field().linear(5, 5, 5);
    flow.velocity(1)[q] = 1e-12;
    flow.velocity(2)[q] = 1e-12;
  }
  flow.step(20 * 2e-7);
  for (auto _ : state) flow.step(20 * 2e-7);
  state.SetItemsProcessed(state.iterations() * box.grid().cell_count());
}

void bare(benchmark::State& state, bool slot) { bare_flow(state, slot, false); }
void bare_3d(benchmark::State& state, bool slot) { bare_flow(state, slot, true); }

using FD = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin,
                          coupling::FictitiousDomain<coupling::WithRotation>, geometry::Box>;
using DF = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, coupling::DirectForcing<>, geometry::Box>;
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
