// One wall made of several coplanar polygons (issue 10, DEM item 2): one contact per sphere,
// edge contacts only at the surface's real edges, the history kept across seams.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/dem.hpp"

using namespace proppant;
using namespace proppant::dem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
const Material sand{5e6, 0.3, 2650, 0.5, 0.5};
constexpr double r = 2e-4;

// Floor z = 0 over [-2, 2] mm x [-2, 2] mm in four quarters meeting at the origin.
PolygonSurface quartered_floor() {
  auto q = [](double x0, double x1, double y0, double y1) {
    return PolygonWall::rectangle(Vec3(x0, y0, 0), Vec3(x1, y0, 0), Vec3(x1, y1, 0), Vec3(x0, y1, 0));
  };
  return PolygonSurface(
      {q(-2e-3, 0, -2e-3, 0), q(0, 2e-3, -2e-3, 0), q(0, 2e-3, 0, 2e-3), q(-2e-3, 0, 0, 2e-3)});
}
PolygonWall whole_floor() {
  return PolygonWall::rectangle(Vec3(-2e-3, -2e-3, 0), Vec3(2e-3, -2e-3, 0), Vec3(2e-3, 2e-3, 0),
                                Vec3(-2e-3, 2e-3, 0));
}

Simulation<HertzMindlin>::Params params(bool gravity) {
  Simulation<HertzMindlin>::Params p;
  p.time_step = 2e-6;
  if (!gravity) p.gravity = Vec3::Zero();
  return p;
}

Vec3 force_at(const Vec3& x) {
  Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-1e-2), Vec3::Constant(1e-2)), {sand}, params(false));
  sim.add_wall(quartered_floor());
  sim.add_particle({.position = x, .radius = r});
  sim.initialise();
  REQUIRE(sim.contact_count() == 1);
  return sim.particles().force[0];
}
}  // namespace

TEST_CASE("A sphere on a seam or corner of a polygon surface gets one contact, as mid-face",
          "[dem][wall][surface]") {
  // Reference: the same overlap mid-face (Hertz, one contact). Before issue 10 each polygon was
  // a wall of its own: on a shared edge F_z = 2.07e-4 N against 1.04e-4 N mid-face.
  const Vec3 mid = force_at(Vec3(1e-3, 1e-3, r - 1e-6));
  const Vec3 seam = force_at(Vec3(0, 1e-3, r - 1e-6));
  const Vec3 corner = force_at(Vec3(0, 0, r - 1e-6));
  CHECK(mid.z() > 0);
  CHECK_THAT(seam.z(), WithinRel(mid.z(), 1e-12));
  CHECK_THAT(corner.z(), WithinRel(mid.z(), 1e-12));
  CHECK(seam.head<2>().norm() < 1e-12 * mid.z());
}

TEST_CASE("A sphere rolling across the seams keeps its tangential history", "[dem][wall][surface][history]") {
  // Reference: the same sphere on one rectangle. It rolls with slip and stick (mu = 0.5) across
  // both seams of the quartered floor; the history must not be reset or doubled at the seams.
  auto run = [](bool quartered) {
    Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-1e-2), Vec3::Constant(1e-2)), {sand}, params(true));
    if (quartered)
      sim.add_wall(quartered_floor());
    else
      sim.add_wall(whole_floor());
    sim.add_particle({.position = Vec3(-0.6e-3, -0.5e-3, r - 1e-7),
                      .velocity = Vec3(0.1, 0.08, 0),
                      .angular_velocity = Vec3(0, 0, 50),
                      .radius = r});
    sim.run(6000);  // 12 ms: crosses x = 0 and y = 0
    return std::pair{sim.particles().position[0], sim.particles().angular_velocity[0]};
  };
  const auto [x1, w1] = run(false);
  const auto [x4, w4] = run(true);
  REQUIRE(x1.x() > 0.2e-3);
  REQUIRE(x1.y() > 0.2e-3);
  for (int k = 0; k < 3; ++k) {
    CHECK_THAT(x4[k], WithinAbs(x1[k], 1e-12));
    CHECK_THAT(w4[k], WithinAbs(w1[k], 1e-9 * w1.norm()));
  }
  CHECK(w1.head<2>().norm() > 10);  // it rolls: friction and the history were at work
}

TEST_CASE("A polygon surface has edge contacts at its real edges only, and an opening stays open",
          "[dem][wall][surface]") {
  // beyond the outer corner of the quartered floor: pushed along (x - corner)
  const Vec3 dir = Vec3(1, 1, 1).normalized();
  const Vec3 f = force_at(Vec3(2e-3, 2e-3, 0) + (r - 1e-6) * dir);
  CHECK_THAT(f.normalized().dot(dir), WithinRel(1.0, 1e-12));
  // a surface with a gap: a sphere falling through the gap touches nothing
  Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-1e-2), Vec3::Constant(1e-2)), {sand}, params(true));
  sim.add_wall(PolygonSurface({PolygonWall::rectangle(Vec3(-2e-3, -1e-3, 0), Vec3(-0.3e-3, -1e-3, 0),
                                                      Vec3(-0.3e-3, 1e-3, 0), Vec3(-2e-3, 1e-3, 0)),
                               PolygonWall::rectangle(Vec3(0.3e-3, -1e-3, 0), Vec3(2e-3, -1e-3, 0),
                                                      Vec3(2e-3, 1e-3, 0), Vec3(0.3e-3, 1e-3, 0))}));
  sim.add_particle({.position = Vec3(0, 0, 1e-3), .radius = 2.5e-4});
  long long touches = 0;
  for (int s = 0; s < 20000; ++s) {  // 40 ms: 7.8 mm of free fall
    sim.step();
    touches += sim.contact_count();
  }
  CHECK(touches == 0);
  CHECK(sim.particles().position[0].z() < -1e-3);
}

TEST_CASE("Polygons of one surface must be coplanar", "[dem][wall][surface][validation]") {
  CHECK_THROWS_WITH(PolygonSurface({whole_floor(), PolygonWall::rectangle(Vec3(0, 0, 0), Vec3(1, 0, 0),
                                                                          Vec3(1, 0, 1), Vec3(0, 0, 1))}),
                    Contains("PolygonSurface: sine of the angle between polygon 1 and polygon 0") &&
                        Contains("must be coplanar"));
  CHECK_THROWS_WITH(PolygonSurface({whole_floor(), PolygonWall::rectangle(Vec3(0, 0, 1), Vec3(1, 0, 1),
                                                                          Vec3(1, 1, 1), Vec3(0, 1, 1))}),
                    Contains("PolygonSurface: distance of polygon 1 from the plane of polygon 0"));
  CHECK_THROWS_WITH(PolygonSurface(std::vector<PolygonWall>{}),
                    "PolygonSurface: number of polygons = 0 is outside [1, inf)");
}
