// The coupling-interval rule: DEM sub-steps from the Hertz/Rayleigh limit and the fluid step,
// automatic or fixed, with the two clocks kept in step.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/coupling/coupling_interval.hpp"
#include "proppant/dem/material.hpp"
#include "proppant/dem/time_step.hpp"

using namespace proppant;
using namespace proppant::coupling;
using Catch::Matchers::WithinRel;

TEST_CASE("The automatic interval fits N DEM steps of at most the stable step into the fluid step",
          "[coupling][interval]") {
  const CouplingInterval ci;
  // 0.4 mm quartz sand (E = 5 MPa, as in the dissertation's 6.2) at 4 cells per diameter:
  // h = 1e-4 m; fluid speed 1 m/s and CFL 0.5 give dt = 5e-5 s.
  const dem::Material sand;
  const double r = 2e-4;
  const double t_r = dem::rayleigh_time(r, sand.density, sand.shear_modulus(), sand.poisson_ratio);
  const double dt_dem = 0.2 * t_r;  // seed 2.5.2.1: 0.2 of the Rayleigh time
  const CouplingPlan p = ci.plan(5e-5, dt_dem, 0.1, 1e-4);
  CHECK(p.substeps == static_cast<int>(std::ceil(5e-5 / dt_dem)));
  CHECK(p.dem_step <= dt_dem);
  CHECK_THAT(p.fluid_step, WithinRel(5e-5, 1e-12));
  CHECK(p.fluid_step == p.substeps * p.dem_step);  // one clock: the DEM steps add up to the fluid step
  CHECK(!p.courant_exceeded);
  // Fast particles limit the fluid step: 2 m/s over h = 1e-4 at CFL 0.5 gives 2.5e-5 s.
  const CouplingPlan q = ci.plan(5e-5, dt_dem, 2.0, 1e-4);
  CHECK_THAT(q.fluid_step, WithinRel(2.5e-5, 1e-12));
  CHECK(q.substeps == static_cast<int>(std::ceil(2.5e-5 / dt_dem)));
  // A fluid step shorter than the DEM step: one sub-step of the fluid step.
  const CouplingPlan s = ci.plan(1e-9, 1e-8, 0.0, 1e-4);
  CHECK(s.substeps == 1);
  CHECK(s.dem_step == 1e-9);
  // An exact multiple stays exact (no extra step from round-off).
  CHECK(ci.plan(3e-6, 1e-6, 0.0, 1.0).substeps == 3);
}

TEST_CASE("A fixed interval runs N stable DEM steps and reports when the fluid step gets too long",
          "[coupling][interval]") {
  const CouplingInterval ci({20});
  const CouplingPlan p = ci.plan(1e-5, 3e-8, 0.0, 1e-4);  // the dissertation's dt_DEM = 3e-8 s, N = 20
  CHECK(p.substeps == 20);
  CHECK(p.dem_step == 3e-8);
  CHECK_THAT(p.fluid_step, WithinRel(6e-7, 1e-14));
  CHECK(!p.courant_exceeded);
  CHECK(CouplingInterval({1000}).plan(1e-5, 3e-8, 0.0, 1e-4).courant_exceeded);
  // The cap shortens the automatic fluid step.
  const CouplingPlan c = CouplingInterval({0, 0.5, 10}).plan(1e-5, 1e-8, 0.0, 1e-4);
  CHECK(c.substeps == 10);
  CHECK_THAT(c.fluid_step, WithinRel(1e-7, 1e-14));
}

TEST_CASE("Coupling-interval parameters are validated", "[coupling][interval][errors]") {
  CHECK_THROWS_WITH(CouplingInterval({-1}),
                    "CouplingInterval: fixed_substeps = -1 is outside [0, inf) (0: automatic)");
  CHECK_THROWS_WITH(CouplingInterval({0, 1.5}), "CouplingInterval: particle_cfl = 1.5 is outside (0, 1]");
  CHECK_THROWS_WITH(CouplingInterval({0, 0.5, 0}), "CouplingInterval: max_substeps = 0 is outside [1, inf)");
  CHECK_THROWS_WITH(CouplingInterval().plan(1e-5, 0.0, 0.0, 1e-4),
                    "CouplingInterval::plan: dem_stable_step = 0 is outside (0, inf)");
}

TEST_CASE("With a DEM step that cannot change, the fluid step is the largest multiple that fits",
          "[coupling][interval]") {
  const CouplingInterval ci;
  const CouplingPlan p = ci.plan_with_dem_step(1e-5, 3e-8, 0.0, 1e-4);
  CHECK(p.substeps == 333);
  CHECK(p.dem_step == 3e-8);
  CHECK(p.fluid_step == 333 * 3e-8);
  CHECK(!p.courant_exceeded);
  // A DEM step longer than the fluid limit: one sub-step, flagged.
  const CouplingPlan q = ci.plan_with_dem_step(1e-8, 3e-8, 0.0, 1e-4);
  CHECK(q.substeps == 1);
  CHECK(q.courant_exceeded);
  CHECK(CouplingInterval({7}).plan_with_dem_step(1e-5, 3e-8, 0.0, 1e-4).substeps == 7);
}
