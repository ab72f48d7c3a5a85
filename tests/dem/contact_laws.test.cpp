// The tangential Coulomb limit of the contact laws (issue 10, DEM item 6) and the set-up force
// evaluation without a history increment.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/dem.hpp"

using namespace proppant;
using namespace proppant::dem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// One Hertz contact on a rigid wall along +z, damped (e = 0.3), with slip along x.
struct Contact {
  PairMaterial pm = pair_material(Material{5e6, 0.3, 2650, 0.3, 0.5}, std::nullopt);
  ContactKinematics k;
  double st, gt, fn;
  explicit Contact(double slip) {
    k.normal = Vec3::UnitZ();
    k.overlap = 2e-6;
    k.normal_velocity = 0;
    k.tangential_velocity = Vec3(slip, 0, 0);
    k.effective_radius = 2e-4;
    k.effective_mass = 8.9e-8;
    // LIGGGHTS 3.8 normal_model_hertz.h / tangential_model_history.h, written out here
    const double sqrt_rd = std::sqrt(k.effective_radius * k.overlap);
    st = 8 * pm.effective_shear_modulus * sqrt_rd;
    const double beta = std::log(0.3) / std::sqrt(std::log(0.3) * std::log(0.3) + pi * pi);
    gt = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(st * k.effective_mass);
    fn = 4.0 / 3.0 * pm.effective_youngs_modulus * sqrt_rd * k.overlap;
  }
};
}  // namespace

TEST_CASE("LIGGGHTS' Coulomb cap: the spring is capped, the damper acts only while sticking",
          "[dem][contact][coulomb]") {
  // Reference: LIGGGHTS 3.8 tangential_model_history.h (shear += v dt; F = -k_t shear; if k_t
  // |shear| > mu |F_n|: F scaled to mu |F_n|, shear = -F/k_t; else F -= gamma_t v).
  const double dt = 1e-6;
  {
    // sticking, but spring + damper above mu F_n: LIGGGHTS keeps the damper (the engine before
    // issue 10 capped the sum, so this check fails on it)
    const double v = -0.3;
    Contact c(v);
    Vec3 h(-0.5 * 0.5 * c.fn / c.st, 0, 0);  // spring at a quarter of mu F_n = 0.5 F_n
    const Vec3 h_after = h + dt * c.k.tangential_velocity;
    const Vec3 f = HertzMindlin{}.force(c.pm, c.k, h, dt);
    const double spring = -c.st * h_after.x();
    REQUIRE(spring < 0.5 * c.fn);
    REQUIRE(std::abs(spring - c.gt * v) > 0.5 * c.fn);  // the sum exceeds the limit
    CHECK_THAT(f.x(), WithinRel(spring - c.gt * v, 1e-12));
    CHECK(h == h_after);
    CHECK_THAT(f.z(), WithinRel(c.fn, 1e-12));
  }
  {
    // sliding: the spring beyond the limit is cut back to it, no damper, history to match
    Contact c(0.05);
    Vec3 h(-3 * 0.5 * c.fn / c.st, 0, 0);
    const Vec3 f = HertzMindlin{}.force(c.pm, c.k, h, dt);
    CHECK_THAT(f.x(), WithinRel(0.5 * c.fn, 1e-12));
    CHECK_THAT(h.x(), WithinRel(-0.5 * c.fn / c.st, 1e-12));
  }
  {
    // the LAMMPS criterion (the engine's law before issue 10): spring + damper capped
    Contact c(-0.3);
    Vec3 h(-0.5 * 0.5 * c.fn / c.st, 0, 0);
    const HertzMindlin lammps({.coulomb_limit = CoulombLimit::lammps_criterion});
    const Vec3 f = lammps.force(c.pm, c.k, h, dt);
    CHECK_THAT(std::abs(f.x()), WithinRel(0.5 * c.fn, 1e-12));
    CHECK_THAT(h.x(), WithinRel(-f.x() / c.st, 1e-12));
  }
}

TEST_CASE("The set-up force evaluation does not advance the tangential history", "[dem][contact][history]") {
  // Reference: LAMMPS/LIGGGHTS setup() (shearupdate = 0): a contact present at t = 0 gets its
  // first increment v_t dt in the first step, not two. Elastic (e = 1, no damper), so the
  // set-up tangential force is exactly zero; the engine before issue 10 advanced the history
  // in initialise() too and gave -k_t v_t dt there.
  Simulation<HertzMindlin>::Params p;
  p.time_step = 1e-6;
  p.gravity = Vec3::Zero();
  Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-1e-2), Vec3::Constant(1e-2)),
                               {Material{5e6, 0.3, 2650, 1.0, 0.5}}, p);
  sim.add_wall(PlaneWall(Vec3::Zero(), Vec3::UnitZ()));
  const double r = 2e-4, vt = 0.01;
  sim.add_particle({.position = Vec3(0, 0, r - 2e-6), .velocity = Vec3(vt, 0, 0), .radius = r});
  sim.initialise();
  CHECK(sim.particles().force[0].x() == 0.0);
  CHECK(sim.particles().force[0].z() > 0.0);
  sim.step();
  // one increment with the half-step slip: v_t (the set-up force had no tangential part)
  const PairMaterial pm = pair_material(sim.materials()[0], std::nullopt);
  const double overlap = r - sim.particles().position[0].z();
  const double kt = 8 * pm.effective_shear_modulus * std::sqrt(r * overlap);
  CHECK_THAT(sim.particles().force[0].x(), WithinRel(-kt * vt * 1e-6, 1e-9));
}
