// Issue 10 DEM item 7: the time-step check covers the particles insertion regions will add,
// insertion keeps clear of walls, the NaN check is decided on the bits (so -ffast-math cannot
// fold it away), and the restitution parameter beta is named for what it is.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "proppant/dem.hpp"

using namespace proppant;
using namespace proppant::dem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {
const Material sand{5e6, 0.3, 2650, 0.5, 0.5};
}  // namespace

TEST_CASE("An insertion region of small particles makes a step that was safe for the bed unsafe",
          "[dem][time_step][insertion]") {
  Simulation<HertzMindlin>::Params p;
  p.gravity = Vec3::Zero();
  Simulation<HertzMindlin> probe(Domain(Vec3::Zero(), Vec3::Constant(4e-3)), {sand}, p);
  probe.add_particle({.position = Vec3::Constant(2e-3), .radius = 1e-3});
  const double dt_big = probe.stable_time_step();
  // the step allowed for r = 1 mm is ~10x too large for r = 0.1 mm (Rayleigh time ~ r)
  p.time_step = 0.9 * dt_big;
  Simulation<HertzMindlin> sim(Domain(Vec3::Zero(), Vec3::Constant(4e-3)), {sand}, p);
  sim.add_particle({.position = Vec3::Constant(2e-3), .radius = 1e-3});
  InsertionParams ip;
  ip.lo = Vec3::Zero();
  ip.hi = Vec3(4e-3, 4e-3, 5e-4);
  ip.radius = 1e-4;
  CHECK_THROWS_WITH(sim.add_insertion_region(ip), Contains("time_step"));
  CHECK_THROWS_AS(sim.insertion_report(0), std::out_of_range);  // the rejected region is not kept
  // an empty simulation with only a region is checked too
  Simulation<HertzMindlin> empty(Domain(Vec3::Zero(), Vec3::Constant(4e-3)), {sand}, p);
  CHECK_THROWS_AS(empty.add_insertion_region(ip), InvalidParameter);
  // and a step safe for the inserted particles is accepted
  CHECK(sim.stable_time_step() == dt_big);
  ip.radius = 0.95e-3;
  ip.hi = Vec3(4e-3, 4e-3, 2e-3);
  CHECK_NOTHROW(sim.add_insertion_region(ip));
  CHECK(sim.stable_time_step() < dt_big);
}

TEST_CASE("Insertion rejects draws that overlap a wall", "[dem][insertion]") {
  // A floor wall cuts through the region: without the wall test, about 40 % of the draws
  // (those with z < r above the floor's 0.4 mm of the region) would start inside the floor.
  Simulation<HertzMindlin>::Params p;
  p.time_step = 1e-6;
  p.gravity = Vec3::Zero();
  Simulation<HertzMindlin> sim(Domain(Vec3::Zero(), Vec3::Constant(4e-3)), {sand}, p);
  const double z0 = 1e-3;
  sim.add_wall(PlaneWall(Vec3(0, 0, z0), Vec3::UnitZ()));
  sim.add_wall(PolygonWall::rectangle(Vec3(2e-3, 0, 0), Vec3(2e-3, 4e-3, 0), Vec3(2e-3, 4e-3, 4e-3),
                                      Vec3(2e-3, 0, 4e-3)));
  InsertionParams ip;
  ip.lo = Vec3(0, 0, 0.8e-3);
  ip.hi = Vec3(4e-3, 4e-3, 2.0e-3);
  ip.radius = 1e-4;
  ip.mass_rate = 2e-2;
  sim.add_insertion_region(ip);
  sim.run(20);
  const auto& P = sim.particles();
  REQUIRE(P.position.size() > 20);
  for (std::size_t i = 0; i < P.position.size(); ++i) {
    CHECK(P.position[i].z() - z0 >= P.radius[i] - 1e-12);
    CHECK(std::abs(P.position[i].x() - 2e-3) >= P.radius[i] - 1e-12);
  }
  CHECK(sim.wall_contact_count() == 0);
}

TEST_CASE("The NaN/inf test works on the bits and the instability monitor names the particle",
          "[dem][monitor]") {
  using proppant::dem::detail::finite_bits;
  CHECK(finite_bits(0.0));
  CHECK(finite_bits(-1e308));
  CHECK(finite_bits(std::numeric_limits<double>::denorm_min()));
  CHECK_FALSE(finite_bits(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(finite_bits(-std::numeric_limits<double>::infinity()));
  CHECK_FALSE(finite_bits(std::numeric_limits<double>::infinity()));

  Simulation<HertzMindlin>::Params p;
  p.time_step = 1e-6;
  p.gravity = Vec3::Zero();
  Simulation<HertzMindlin> sim(Domain(Vec3::Zero(), Vec3::Constant(4e-3)), {sand}, p);
  sim.add_particle({.position = Vec3::Constant(1e-3), .radius = 1e-4});
  sim.add_particle({.position = Vec3::Constant(3e-3), .radius = 1e-4});
  sim.run(2);
  sim.particles().external_force[1] = Vec3(0, std::numeric_limits<double>::quiet_NaN(), 0);
  CHECK_THROWS_WITH(sim.run(1), Contains("not finite") && Contains("particle 1"));
}

TEST_CASE("beta(e) is the restitution parameter: beta in (-1, 0], the oscillator damping ratio is -beta",
          "[dem][material]") {
  CHECK(restitution_beta(1.0) == 0.0);
  // e = exp(-pi zeta / sqrt(1 - zeta^2)) for a damped linear oscillator with ratio zeta = -beta
  for (double e : {0.05, 0.3, 0.5, 0.9}) {
    const double beta = restitution_beta(e);
    CHECK(beta < 0.0);
    CHECK(beta > -1.0);
    const double zeta = -beta;
    CHECK_THAT(std::exp(-pi * zeta / std::sqrt(1 - zeta * zeta)), WithinAbs(e, 1e-14));
  }
  CHECK(pair_material(sand, std::nullopt).restitution_beta == restitution_beta(0.5));
}
