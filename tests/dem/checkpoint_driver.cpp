// Checkpoint driver run twice by ctest (tests/dem/CMakeLists.txt):
//   dem_checkpoint_driver full DIR     run N1 steps, save DIR/mid.ckpt, run N2 more, save DIR/full_end.bin
//   dem_checkpoint_driver resume DIR   build the same configuration, load DIR/mid.ckpt in this new
//                                      process, run N2 steps, save DIR/resumed_end.bin
// ctest then compares the two end states byte for byte. The scenario exercises what a resumed
// run must restore: a periodic axis, spatial sorting, sticking and sliding contacts with
// history, a plane wall of a material, a moving polygon wall, an insertion region (RNG), a
// deleting counter, a plain counter and an external force that changes every step.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "proppant/dem.hpp"

using namespace proppant;
using namespace proppant::dem;

namespace {
constexpr long long n1 = 1500, n2 = 1500;

Simulation<HertzMindlin> configuration() {
  Simulation<HertzMindlin>::Params p;
  p.time_step = 4e-6;
  p.skin = 5e-5;
  p.seed = 77;
  p.gravity = Vec3(2.0, 0, -9.81);
  p.ordering = ParticleOrdering::spatial_sort;
  const Vec3 hi(6e-3, 3e-3, 6e-3);
  return Simulation<HertzMindlin>(
      Domain(Vec3::Zero(), hi, {Boundary::periodic, Boundary::open, Boundary::open}),
      {Material{5e6, 0.3, 2650, 0.6, 0.5}}, p);
}

void set_up(Simulation<HertzMindlin>& sim) {
  Rng rng(5);
  SeedingParams sp;
  sp.hi = Vec3(6e-3, 3e-3, 2e-3);
  sp.radius = 2e-4;
  sp.volume_fraction = 0.2;
  for (const Vec3& x : seed_random(sp, rng)) sim.add_particle({.position = x, .radius = 2e-4});
  sim.add_wall(PlaneWall(Vec3::Zero(), Vec3::UnitZ()), 0);
  sim.add_wall(PlaneWall(Vec3::Zero(), Vec3::UnitY()));
  sim.add_wall(PlaneWall(Vec3(0, 3e-3, 0), -Vec3::UnitY()));
  // a lid sinking onto the bed
  sim.add_wall(PolygonWall::rectangle(Vec3(0, 0, 5.5e-3), Vec3(6e-3, 0, 5.5e-3), Vec3(6e-3, 3e-3, 5.5e-3),
                                      Vec3(0, 3e-3, 5.5e-3)),
               std::nullopt, Vec3(0, 0, -0.1));
  InsertionParams ip;
  ip.lo = Vec3(0, 0, 2.2e-3);
  ip.hi = Vec3(6e-3, 3e-3, 3.4e-3);
  ip.radius = 1.5e-4;
  ip.mass_rate = 2e-4;
  ip.velocity = Vec3(0.2, 0, -0.3);  // leave the region: a stale RNG would then not resynchronise
  sim.add_insertion_region(ip);
  sim.add_counter(
      PlaneCounter({Vec3(3e-3, 0, 0), Vec3(3e-3, 3e-3, 0), Vec3(3e-3, 3e-3, 6e-3), Vec3(3e-3, 0, 6e-3)}));
  sim.add_counter(PlaneCounter(
      {Vec3(0, 0, 1.2e-3), Vec3(1.5e-3, 0, 1.2e-3), Vec3(1.5e-3, 3e-3, 1.2e-3), Vec3(0, 3e-3, 1.2e-3)},
      CounterAction::count_and_delete));
}

// The coupling hook: a force that depends on time and on the particle id (not its index).
void run(Simulation<HertzMindlin>& sim, long long steps) {
  for (long long s = 0; s < steps; ++s) {
    auto& P = sim.particles();
    for (std::size_t i = 0; i < P.position.size(); ++i) {
      const double phase = 1e3 * sim.time() + 0.1 * static_cast<double>(P.id[i]);
      P.external_force[i] = P.mass[i] * Vec3(3.0 * std::sin(phase), 0, 1.0 * std::cos(phase));
      P.external_torque[i] = Vec3(0, 1e-12 * std::sin(phase), 0);
    }
    sim.step();
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: dem_checkpoint_driver full|resume DIR\n");
    return 2;
  }
  const std::string mode = argv[1];
  const std::filesystem::path dir = argv[2];
  std::filesystem::create_directories(dir);
  try {
    auto sim = configuration();
    if (mode == "full") {
      set_up(sim);
      run(sim, n1);
      sim.save(dir / "mid.ckpt");
      run(sim, n2);
      sim.save(dir / "full_end.bin");
    } else if (mode == "resume") {
      sim.load(dir / "mid.ckpt");
      run(sim, n2);
      sim.save(dir / "resumed_end.bin");
    } else {
      std::fprintf(stderr, "dem_checkpoint_driver: unknown mode '%s' (full, resume)\n", mode.c_str());
      return 2;
    }
    const auto& c = sim.counter(1);
    std::printf(
        "%s: t = %.9g s, %lld steps, %ld particles, %lld contacts, %lld rebuilds, inserted %lld, "
        "deleted %lld\n",
        mode.c_str(), sim.time(), sim.step_count(), static_cast<long>(sim.particles().size()),
        sim.contact_count(), sim.rebuild_count(), sim.insertion_report(0).inserted,
        c.negative().count + c.positive().count);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_checkpoint_driver: %s\n", e.what());
    return 1;
  }
  return 0;
}
