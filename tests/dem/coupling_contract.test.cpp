// The DEM side of the coupling contract (docs/dem.md, "Coupling contract"): external force in
// the step it is set for, set_time_step, removal with the histories carried along, stable ids,
// per-wall force and torque, walls with a prescribed velocity, checkpoints.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "proppant/dem.hpp"

using namespace proppant;
using namespace proppant::dem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
const Material sand{5e6, 0.3, 2650, 0.6, 0.8};

Simulation<HertzMindlin>::Params quiet(double dt) {
  Simulation<HertzMindlin>::Params p;
  p.time_step = dt;
  p.gravity = Vec3::Zero();
  return p;
}

// The oblique sticking pair of engine.test.cpp (history exercised), at `offset`.
void add_pair(Simulation<HertzMindlin>& sim, const Vec3& offset) {
  ParticleSpec a, b;
  a.position = offset + Vec3(-2.02e-4, -0.5e-4, 0.3e-4);
  a.velocity = Vec3(0.05, 0.02, -0.01);
  a.angular_velocity = Vec3(10, -20, 30);
  b.position = offset + Vec3(2.02e-4, 0.5e-4, -0.3e-4);
  b.velocity = Vec3(-0.05, -0.01, 0.0);
  sim.add_particle(a);
  sim.add_particle(b);
}
}  // namespace

TEST_CASE("An external force set before a step acts on both half kicks of that step", "[dem][coupling]") {
  // Reference: an impulse F dt in the step it is set for. Before issue 10 the first half kick
  // used the force of the previous evaluation, so a one-step force gave F dt / 2 in its step
  // and the other half in the next (measured: v = 0.5 F dt / m after the step).
  Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-1), Vec3::Constant(1)), {sand}, quiet(1e-6));
  sim.add_particle(ParticleSpec{});
  sim.initialise();
  const double m = sim.particles().mass[0];
  const double I = 0.4 * m * 2e-4 * 2e-4;
  sim.particles().external_force[0] = Vec3(3e-6, 0, 0);
  sim.particles().external_torque[0] = Vec3(0, 0, 2e-13);
  sim.step();
  CHECK_THAT(sim.particles().velocity[0].x(), WithinRel(3e-6 * 1e-6 / m, 1e-14));
  CHECK_THAT(sim.particles().angular_velocity[0].z(), WithinRel(2e-13 * 1e-6 / I, 1e-14));
  sim.particles().external_force[0].setZero();
  sim.particles().external_torque[0].setZero();
  const Vec3 v1 = sim.particles().velocity[0], w1 = sim.particles().angular_velocity[0];
  sim.step();
  CHECK(sim.particles().velocity[0] == v1);  // nothing left over for the next step
  CHECK(sim.particles().angular_velocity[0] == w1);
}

TEST_CASE("set_time_step changes dt between steps and rejects an unsafe one", "[dem][coupling]") {
  Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-1), Vec3::Constant(1)), {sand}, quiet(1e-6));
  sim.add_particle(ParticleSpec{});
  const double m = sim.particles().mass[0];
  sim.particles().external_force[0] = Vec3(2.0 * m, 0, 0);  // 2 m/s^2
  sim.run(100);
  sim.set_time_step(3e-7);
  sim.run(100);
  CHECK_THAT(sim.time(), WithinRel(1e-4 + 3e-5, 1e-14));
  // velocity Verlet is exact for a constant force at any sequence of steps
  CHECK_THAT(sim.particles().velocity[0].x(), WithinRel(2.0 * 1.3e-4, 1e-12));
  CHECK_THAT(sim.particles().position[0].x(), WithinRel(0.5 * 2.0 * 1.3e-4 * 1.3e-4, 1e-9));
  CHECK_THROWS_WITH(sim.set_time_step(1e-3), Contains("Simulation: time_step = 0.001 s is outside (0, "));
  CHECK(sim.params().time_step == 3e-7);  // unchanged after the refusal
  CHECK_THROWS_WITH(sim.set_time_step(-1.0), "Simulation: time_step = -1 is outside (0, inf)");
}

TEST_CASE("Removing a particle mid-contact keeps every other contact's history on its own pair",
          "[dem][coupling][history]") {
  // Reference: the same two contacting pairs without the removed particles. Particles that
  // sit before the pairs in index order are removed while both pairs slide with history, so
  // every index behind them shifts; the pairs must continue bit for bit.
  auto run = [](bool with_extra) {
    Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-1e-2), Vec3::Constant(1e-2)), {sand}, quiet(2e-7));
    if (with_extra) {
      sim.add_particle({.position = Vec3(5e-3, 5e-3, 5e-3)});
      sim.add_particle({.position = Vec3(-5e-3, 5e-3, 5e-3)});
    }
    add_pair(sim, Vec3::Zero());
    add_pair(sim, Vec3(0, 0, 3e-3));
    sim.run(1000);
    REQUIRE(sim.pair_contact_count() == 2);
    if (with_extra) {
      sim.remove_particle(1);
      CHECK(sim.remove_if([](const ParticleSet& p, Index i) {
        return p.position[static_cast<std::size_t>(i)].x() > 4e-3;
      }) == 1);
      CHECK(sim.particles().size() == 4);
    }
    sim.run(2000);
    std::vector<Vec3> out;
    for (Index i = 0; i < 4; ++i) {
      out.push_back(sim.particles().velocity[static_cast<std::size_t>(i)]);
      out.push_back(sim.particles().angular_velocity[static_cast<std::size_t>(i)]);
    }
    return out;
  };
  const auto ref = run(false);
  const auto removed = run(true);
  REQUIRE(ref.size() == removed.size());
  for (std::size_t k = 0; k < ref.size(); ++k) CHECK(ref[k] == removed[k]);
  CHECK(std::abs(ref[1].x() - 10.0) > 0.1);  // the contact changed the spin: history exercised
}

TEST_CASE("Stable ids find their particles through removal and spatial sorting", "[dem][coupling]") {
  Simulation<HertzMindlin>::Params p;
  p.time_step = 4e-6;
  p.ordering = ParticleOrdering::spatial_sort;
  const Vec3 hi(3e-3, 3e-3, 6e-3);
  Simulation<HertzMindlin> sim(Domain(Vec3::Zero(), hi), {Material{5e6, 0.06, 2650, 0.3, 0.5}}, p);
  Rng rng(3);
  SeedingParams sp;
  sp.hi = hi;
  sp.radius = 2e-4;
  sp.volume_fraction = 0.2;
  const auto x = seed_random(sp, rng);
  for (const auto& q : x) sim.add_particle({.position = q});
  for (int k = 0; k < 3; ++k) {
    sim.add_wall(PlaneWall(Vec3::Zero(), Vec3::Unit(k)));
    sim.add_wall(PlaneWall(hi, -Vec3::Unit(k)));
  }
  sim.run(3000);
  sim.remove_if([](const ParticleSet& s, Index i) { return s.id[static_cast<std::size_t>(i)] % 7 == 3; });
  sim.run(3000);
  REQUIRE(sim.rebuild_count() > 10);  // sorted at least twice
  const auto& P = sim.particles();
  bool reordered = false;
  for (std::uint64_t id = 0; id < x.size(); ++id) {
    if (id % 7 == 3) {
      CHECK(!P.find(id));
      continue;
    }
    const Index i = sim.index_of(id);
    CHECK(P.id[static_cast<std::size_t>(i)] == id);
    reordered = reordered || i != static_cast<Index>(id - (id + 3) / 7);
  }
  CHECK(reordered);
  CHECK_THROWS_WITH(sim.index_of(3), Contains("ParticleSet: particle id = 3 is not present"));
  CHECK_THROWS_AS(sim.remove_particle(3), InvalidParameter);
}

TEST_CASE("Wall forces and torques balance the particles' momentum and weight", "[dem][coupling][wall]") {
  // (a) A sphere bouncing off a wall: sum over steps of the wall force times dt equals minus the
  // sphere's momentum change (velocity Verlet: the trapezoid sum of a force that starts and
  // ends at zero is the plain sum), to round-off.
  Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-1e-2), Vec3::Constant(1e-2)), {sand}, quiet(1e-6));
  sim.add_wall(PlaneWall(Vec3::Zero(), Vec3::UnitZ()));
  sim.add_particle({.position = Vec3(1e-3, 2e-3, 2.1e-4), .velocity = Vec3(0.1, 0, -0.2)});
  const Vec3 p0 = sim.particles().momentum();
  Vec3 impulse = Vec3::Zero(), angular = Vec3::Zero();
  for (int s = 0; s < 3000; ++s) {
    sim.step();
    impulse += 1e-6 * sim.wall_force(0);
    angular += 1e-6 * sim.wall_torque(0, Vec3(1e-3, 2e-3, 0));
  }
  const Vec3 dp = sim.particles().momentum() - p0;
  REQUIRE(dp.z() > 0);  // it bounced
  for (int k = 0; k < 3; ++k) CHECK_THAT(impulse[k], WithinAbs(-dp[k], 1e-12 * dp.norm()));
  CHECK(std::abs(impulse.x()) > 0.01 * std::abs(impulse.z()));  // friction acted
  // (b) Resting on a floor: the floor carries the weight, through the point below the centre.
  Simulation<HertzMindlin>::Params p = quiet(1e-6);
  p.gravity = Vec3(0, 0, -9.81);
  Simulation<HertzMindlin> rest(Domain(Vec3::Constant(-1e-2), Vec3::Constant(1e-2)), {sand}, p);
  rest.add_wall(PlaneWall(Vec3::Zero(), Vec3::UnitZ()));
  rest.add_particle({.position = Vec3(1e-3, -2e-3, 2e-4)});
  rest.run(40000);
  const double w = rest.particles().mass[0] * 9.81;
  CHECK_THAT(rest.wall_force(0).z(), WithinRel(-w, 1e-4));
  const Vec3 t = rest.wall_torque(0, rest.particles().position[0]);
  CHECK(t.norm() < 1e-9 * w * 2e-4);
  // about the origin: r x F with r the contact point (1e-3, -2e-3, ~0)
  CHECK_THAT(rest.wall_torque(0).x(), WithinRel(2e-3 * w, 1e-3));
  CHECK_THAT(rest.wall_torque(0).y(), WithinRel(1e-3 * w, 1e-3));
}

TEST_CASE("A wall with a prescribed velocity pushes and drags spheres as a moving body",
          "[dem][coupling][wall]") {
  // (a) Normal: a massive wall at U hits a resting sphere; rebound relative to the wall with the
  // restitution e: v = (1 + e) U (Hertz damping gives e within 0.2 %, Chung & Ooi test 3).
  for (double e : {1.0, 0.5}) {
    INFO("e = " << e);
    Material m = sand;
    m.restitution = e;
    m.friction = 0;
    Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-1e-2), Vec3::Constant(1e-2)), {m}, quiet(1e-6));
    const double U = 0.2;
    sim.add_wall(PlaneWall(Vec3(0, 0, -1e-3), Vec3::UnitZ()), std::nullopt, Vec3(0, 0, U));
    sim.add_particle({.position = Vec3::Zero()});
    sim.run(8000);  // 1 mm travel (many list rebuilds from the wall's motion alone) and the impact
    CHECK(sim.rebuild_count() > 5);
    CHECK_THAT(sim.particles().velocity[0].z(), WithinRel((1 + e) * U, 3e-3));
  }
  // (b) Tangential: a sphere dropped on a belt moving at V ends rolling at (2/7) V (angular
  // momentum about the contact point is conserved while it slips).
  Simulation<HertzMindlin>::Params p = quiet(1e-6);
  p.gravity = Vec3(0, 0, -9.81);
  Simulation<HertzMindlin> belt(Domain(Vec3::Constant(-1), Vec3::Constant(1)), {sand}, p);
  const double V = 0.05;
  belt.add_wall(
      PolygonWall::rectangle(Vec3(-0.5, -0.5, 0), Vec3(0.5, -0.5, 0), Vec3(0.5, 0.5, 0), Vec3(-0.5, 0.5, 0)),
      std::nullopt, Vec3(V, 0, 0));
  belt.add_particle({.position = Vec3(0, 0, 2e-4)});
  belt.run(60000);
  CHECK_THAT(belt.particles().velocity[0].x(), WithinRel(2.0 / 7.0 * V, 2e-2));
  CHECK_THAT(belt.wall(0).index() == 1 ? std::get<PolygonWall>(belt.wall(0)).vertices()[0].x() : 0.0,
             WithinRel(-0.5 + V * 0.06, 1e-9));
}

TEST_CASE("A checkpoint resumes a run bitwise in the same process, and refuses another configuration",
          "[dem][coupling][checkpoint]") {
  // (The new-process test is the ctest pair "dem: checkpoint, ..." with tests/dem/checkpoint_driver.)
  auto make = [](double friction) {
    Material m = sand;
    m.friction = friction;
    Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-1e-2), Vec3::Constant(1e-2)), {m}, quiet(2e-7));
    return sim;
  };
  auto a = make(0.8);
  add_pair(a, Vec3::Zero());
  a.add_wall(PlaneWall(Vec3(0, 0, -2.5e-4), Vec3::UnitZ()));
  a.run(1000);
  const auto file = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "dem_coupling_checkpoint.ckpt";
  a.save(file);
  a.run(2000);
  auto b = make(0.8);
  b.load(file);
  b.run(2000);
  REQUIRE(a.particles().size() == b.particles().size());
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(a.particles().position[i] == b.particles().position[i]);
    CHECK(a.particles().angular_velocity[i] == b.particles().angular_velocity[i]);
  }
  CHECK(a.time() == b.time());
  auto c = make(0.7);
  CHECK_THROWS_WITH(c.load(file), Contains("was written with other parameters"));
}
