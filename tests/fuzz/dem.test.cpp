// Fuzz: invalid DEM parameter sets (Material, Simulation::Params, InsertionParams, SeedingParams,
// ParticleSpec, LinearSpringDashpot::Params) are rejected with a proppant::Error naming the
// parameter, at construction or at the call that takes them.
#include <limits>

#include "param_fuzz.hpp"
#include "proppant/dem.hpp"

using proppant::testing::ParamFuzz;
using namespace proppant;
using namespace proppant::dem;

namespace {
const Domain box(Vec3::Zero(), Vec3::Constant(4e-3));

Simulation<HertzMindlin>::Params quiet() {
  Simulation<HertzMindlin>::Params p;
  p.time_step = 1e-6;
  p.gravity = Vec3::Zero();
  return p;
}
}  // namespace

TEST_CASE("Fuzz: invalid DEM materials are rejected, naming the property", "[fuzz][dem]") {
  ParamFuzz<Material> fuzz("Material", {});
  fuzz.positive("youngs_modulus", &Material::youngs_modulus)
      .invalid_values("poisson_ratio", &Material::poisson_ratio,
                      {-1e-6, -0.5, 0.5, 0.6, 1e6, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()})
      .positive("density", &Material::density)
      .invalid_values("restitution", &Material::restitution,
                      {0.0, -0.1, 1.0 + 1e-9, 2.0, std::numeric_limits<double>::quiet_NaN(),
                       -std::numeric_limits<double>::infinity()})
      .non_negative("friction", &Material::friction);
  // as the engine takes them: at construction of the Simulation
  fuzz.run([](const Material& m) { Simulation<HertzMindlin> sim(box, {m}, quiet()); });
}

TEST_CASE("Fuzz: invalid Simulation parameters are rejected, naming the parameter", "[fuzz][dem]") {
  ParamFuzz<Simulation<HertzMindlin>::Params> fuzz("Simulation", quiet());
  using P = Simulation<HertzMindlin>::Params;
  fuzz.positive("time_step", &P::time_step)
      .invalid_values("time_step_safety_fraction", &P::time_step_safety_fraction,
                      {0.0, -0.1, 1.0 + 1e-9, 1.5, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()})
      .positive("max_impact_speed", &P::max_impact_speed)
      .non_negative("skin", &P::skin)
      .positive("max_overlap_fraction", &P::max_overlap_fraction);
  fuzz.run([](const P& p) { Simulation<HertzMindlin> sim(box, {Material{}}, p); });
  // gravity is a vector: each non-finite component is named
  for (int k = 0; k < 3; ++k)
    for (double v : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      P p = quiet();
      p.gravity[k] = v;
      CHECK_THROWS_WITH((Simulation<HertzMindlin>(box, {Material{}}, p)),
                        Catch::Matchers::Contains("gravity"));
    }
}

TEST_CASE("Fuzz: invalid insertion regions are rejected, naming the parameter", "[fuzz][dem]") {
  InsertionParams valid;
  valid.hi = Vec3::Constant(2e-3);
  valid.radius = 2e-4;
  ParamFuzz<InsertionParams> fuzz("InsertionRegion", valid);
  fuzz.non_negative("mass_rate", &InsertionParams::mass_rate)
      .positive("radius", &InsertionParams::radius)
      .positive("max_attempts_per_particle", &InsertionParams::max_attempts_per_particle)
      .invalid_values("material", &InsertionParams::material, {-1.0, 1.0, 1000.0});
  fuzz.run([](const InsertionParams& p) {
    Simulation<HertzMindlin> sim(box, {Material{}}, quiet());
    sim.add_insertion_region(p);
  });
  for (int k = 0; k < 3; ++k) {
    InsertionParams p = valid;
    p.lo[k] = std::numeric_limits<double>::quiet_NaN();
    Simulation<HertzMindlin> sim(box, {Material{}}, quiet());
    CHECK_THROWS_WITH(sim.add_insertion_region(p), Catch::Matchers::Contains("lo"));
    p = valid;
    p.velocity[k] = std::numeric_limits<double>::infinity();
    CHECK_THROWS_WITH(sim.add_insertion_region(p), Catch::Matchers::Contains("velocity"));
  }
}

TEST_CASE("Fuzz: invalid seeding parameters are rejected, naming the parameter", "[fuzz][dem]") {
  ParamFuzz<SeedingParams> fuzz("seed_random", {});
  fuzz.positive("radius", &SeedingParams::radius)
      .invalid_values("volume_fraction", &SeedingParams::volume_fraction,
                      {0.0, -0.1, 1.0, 2.0, std::numeric_limits<double>::quiet_NaN()})
      .positive("max_attempts_per_particle", &SeedingParams::max_attempts_per_particle);
  fuzz.run([](const SeedingParams& s) {
    Rng rng(1);
    (void)seed_random(s, rng);
  });
}

TEST_CASE("Fuzz: invalid particles are rejected, naming the property", "[fuzz][dem]") {
  ParticleSpec valid;
  valid.position = Vec3::Constant(2e-3);
  ParamFuzz<ParticleSpec> fuzz("ParticleSet", valid);
  fuzz.positive("radius", &ParticleSpec::radius)
      .invalid_values("material", &ParticleSpec::material, {-1.0, 1.0, 1000.0});
  fuzz.run([](const ParticleSpec& s) {
    Simulation<HertzMindlin> sim(box, {Material{}}, quiet());
    sim.add_particle(s);
  });
}

TEST_CASE("Fuzz: invalid linear spring-dashpot parameters are rejected, naming the parameter",
          "[fuzz][dem]") {
  ParamFuzz<LinearSpringDashpot::Params> fuzz("LinearSpringDashpot", {.normal_stiffness = 1e3});
  fuzz.positive("normal_stiffness", &LinearSpringDashpot::Params::normal_stiffness)
      .positive("tangential_stiffness_ratio", &LinearSpringDashpot::Params::tangential_stiffness_ratio);
  fuzz.run([](const LinearSpringDashpot::Params& p) { (void)LinearSpringDashpot{p}; });
}
