// Settled dense bed (the LIGGGHTS peer problem of bench/peers/liggghts/run_peer.py): 5000
// spheres, d = 0.4 mm, rho = 2650, E = 5 MPa, nu = 0.06, e = 0.9, mu = 0.5, Hertz-Mindlin with
// history, closed 8 x 8 x 12 mm box, dt = 4 us. One benchmark iteration = one engine step;
// items = particle-steps. Environment: PROPPANT_DEM_BED_CSV (initial centres, else seeded
// here), PROPPANT_DEM_SETTLE_STEPS (untimed settling, default 25000),
// PROPPANT_DEM_TIMED_STEPS (default 10000), PROPPANT_DEM_DUMP_CSV (write the centres after
// settling there, e.g. to start a short callgrind run from the settled bed with 0 settle steps).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "proppant/dem.hpp"

using namespace proppant;
using namespace proppant::dem;

namespace {
long long env_int(const char* name, long long fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoll(v) : fallback;
}

std::unique_ptr<Simulation<HertzMindlin>> make_bed() {
  const Material m{5e6, 0.06, 2650, 0.9, 0.5};
  Simulation<HertzMindlin>::Params p;
  p.time_step = 4e-6;
  p.gravity = Vec3(0, 0, -9.81);
  p.skin = 1e-4;
  p.ordering = ParticleOrdering::spatial_sort;  // LIGGGHTS also sorts atoms (every 1000 steps)
  const Vec3 hi(0.008, 0.008, 0.012);
  auto sim =
      std::make_unique<Simulation<HertzMindlin>>(Domain(Vec3::Zero(), hi), std::vector<Material>{m}, p);
  std::vector<Vec3> x;
  if (const char* f = std::getenv("PROPPANT_DEM_BED_CSV")) {
    std::ifstream in(f);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream s(line);
      Vec3 q;
      s >> q.x() >> q.y() >> q.z();
      x.push_back(q);
    }
  } else {
    Rng rng(2024);
    SeedingParams sp;
    sp.hi = hi;
    sp.radius = 2e-4;
    sp.volume_fraction = 5000 * 4.0 / 3.0 * pi * 8e-12 / hi.prod();
    x = seed_random(sp, rng);
  }
  for (const auto& q : x) {
    ParticleSpec s;
    s.position = q;
    s.radius = 2e-4;
    sim->add_particle(s);
  }
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = Vec3::Unit(k);
    sim->add_wall(PlaneWall(Vec3::Zero(), e), 0);
    sim->add_wall(PlaneWall(hi, -e), 0);
  }
  sim->run(env_int("PROPPANT_DEM_SETTLE_STEPS", 25000));
  if (const char* f = std::getenv("PROPPANT_DEM_DUMP_CSV")) {
    std::ofstream out(f);
    out.precision(17);
    out << "x,y,z\n";
    for (const auto& q : sim->particles().position) out << q.x() << ',' << q.y() << ',' << q.z() << '\n';
  }
  return sim;
}
}  // namespace

static void SettledBed(benchmark::State& state) {
  static auto sim = make_bed();
  for (auto _ : state) sim->step();
  state.SetItemsProcessed(state.iterations() * sim->particles().size());
  state.counters["contacts_per_particle"] =
      static_cast<double>(sim->contact_count()) / static_cast<double>(sim->particles().size());
  state.counters["pair_contacts"] = static_cast<double>(sim->pair_contact_count());
  state.counters["wall_contacts"] = static_cast<double>(sim->wall_contact_count());
  state.counters["particles"] = static_cast<double>(sim->particles().size());
  state.counters["rebuilds"] = static_cast<double>(sim->rebuild_count());
}
BENCHMARK(SettledBed)
    ->Iterations(env_int("PROPPANT_DEM_TIMED_STEPS", 10000))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
