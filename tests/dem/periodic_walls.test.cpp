// Walls and counters on periodic axes (issue 10, DEM item 1). Between list builds the centres
// are not wrapped, so walls and counters must see the particle in the box (and its image
// across a periodic face) whatever its unwrapped coordinate.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "proppant/dem.hpp"

using namespace proppant;
using namespace proppant::dem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {
constexpr double H = 2e-3, r = 2e-4;
Domain slab() {
  return Domain(Vec3(0, -1e-3, 0), Vec3(2e-3, 2e-3, H), {Boundary::open, Boundary::open, Boundary::periodic});
}
}  // namespace

TEST_CASE("A sphere sliding along a floor that spans the periodic axis keeps its contact across the seam",
          "[dem][periodic][wall]") {
  // Reference: static equilibrium on a flat floor: the height must not change while the sphere
  // slides (frictionless) across z = H again and again. Before issue 10 the unwrapped centre
  // left the rectangle at z = H and met only its edge: the sphere sank 7.7 um in 360 steps.
  for (bool surface : {false, true}) {
    INFO((surface ? "floor as one PolygonSurface of two rectangles" : "floor as one rectangle"));
    Simulation<HertzMindlin>::Params p;
    p.time_step = 4e-6;
    p.gravity = Vec3(0, -9.81, 0);
    p.skin = 5e-4;  // list builds every 0.25 mm of travel: the centre passes z = H between them
    Simulation<HertzMindlin> sim(slab(), {Material{5e6, 0.3, 2650, 0.5, 0.0}}, p);
    if (surface)
      sim.add_wall(PolygonSurface(
          {PolygonWall::rectangle(Vec3(0, 0, 0), Vec3(0, 0, 1e-3), Vec3(2e-3, 0, 1e-3), Vec3(2e-3, 0, 0)),
           PolygonWall::rectangle(Vec3(0, 0, 1e-3), Vec3(0, 0, H), Vec3(2e-3, 0, H), Vec3(2e-3, 0, 1e-3))}));
    else
      sim.add_wall(PolygonWall::rectangle(Vec3(0, 0, 0), Vec3(0, 0, H), Vec3(2e-3, 0, H), Vec3(2e-3, 0, 0)));
    sim.add_particle({.position = Vec3(1e-3, r, 2e-4), .velocity = Vec3(0, 0, 0.1), .radius = r});
    sim.run(3000);  // settle (e = 0.5)
    const double y_eq = sim.particles().position[0].y();
    double worst = 0;
    long long lost = 0;
    for (int s = 0; s < 12000; ++s) {  // 4.8 mm of travel: the seam is crossed twice
      sim.step();
      worst = std::max(worst, std::abs(sim.particles().position[0].y() - y_eq));
      lost += sim.contact_count() == 1 ? 0 : 1;
    }
    CHECK(lost == 0);
    CHECK(worst < 1e-9);
    CHECK(sim.particles().position[0].z() !=
          sim.domain().wrapped(sim.particles().position[0]).z());  // unwrapped
  }
}

TEST_CASE("A counter spanning the periodic extent counts a crossing past the periodic face once",
          "[dem][periodic][counter]") {
  // The case: H = 2 mm, the crossing happens at unwrapped z = 2.05 mm (before issue 10
  // it was missed). Also a counter across the periodic axis sees every pass exactly once.
  Simulation<HertzMindlin>::Params p;
  p.time_step = 4e-6;
  p.gravity = Vec3::Zero();
  p.skin = 5e-4;
  Simulation<HertzMindlin> sim(slab(), {Material{}}, p);
  const Index across = sim.add_counter(
      PlaneCounter({Vec3(1e-3, -1e-3, 0), Vec3(1e-3, 2e-3, 0), Vec3(1e-3, 2e-3, H), Vec3(1e-3, -1e-3, H)}));
  const Index level = sim.add_counter(PlaneCounter(
      {Vec3(0, -1e-3, 1e-3), Vec3(2e-3, -1e-3, 1e-3), Vec3(2e-3, 2e-3, 1e-3), Vec3(0, 2e-3, 1e-3)}));
  sim.add_particle({.position = Vec3(0.9e-3, 1e-3, H - 0.05e-3), .velocity = Vec3(0.1, 0, 0.1), .radius = r});
  sim.run(350);  // crosses x = 1 mm at step 250, at unwrapped z = 2.05 mm
  CHECK(sim.counter(across).positive().count == 1);
  CHECK(sim.counter(across).negative().count == 0);
  CHECK(sim.particles().position[0].z() > H);  // no list build yet: the centre is unwrapped
  // a second particle climbs through the level counter at z = 1 mm: once per period
  Simulation<HertzMindlin> climb(slab(), {Material{}}, p);
  const Index lv = climb.add_counter(PlaneCounter(
      {Vec3(0, -1e-3, 1e-3), Vec3(2e-3, -1e-3, 1e-3), Vec3(2e-3, 2e-3, 1e-3), Vec3(0, 2e-3, 1e-3)}));
  climb.add_particle({.position = Vec3(0.5e-3, 1e-3, 0.1e-3), .velocity = Vec3(0, 0, 0.5), .radius = r});
  climb.run(5000);  // 10 mm: passes z = 1 mm five times
  CHECK(climb.counter(lv).negative().count + climb.counter(lv).positive().count == 5);
  CHECK(climb.counter(lv).positive().count == 5);  // corner order gives the normal +z
  (void)level;
}

TEST_CASE("An infinite plane across a periodic axis is refused", "[dem][periodic][validation]") {
  Simulation<HertzMindlin> sim(slab(), {Material{}}, Simulation<HertzMindlin>::Params{});
  CHECK_THROWS_WITH(sim.add_wall(PlaneWall(Vec3::Zero(), Vec3(0, 1, 1))),
                    Contains("PlaneWall normal component along periodic axis z") &&
                        Contains("an infinite plane cannot cross a periodic axis"));
  CHECK_NOTHROW(sim.add_wall(PlaneWall(Vec3::Zero(), Vec3::UnitY())));
}
