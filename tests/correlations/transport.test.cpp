// Slurry density and mass flux (5.8)-(5.9); counter velocity (3.8), insert rate (6.7), PTC (6.8).
#include <catch2/catch.hpp>

#include "proppant/correlations/slip.hpp"
#include "proppant/correlations/slurry.hpp"
#include "proppant/correlations/transport.hpp"

using namespace proppant;
using namespace proppant::correlations;
using Catch::Matchers::WithinRel;

TEST_CASE("Slurry density (5.8) interpolates linearly between fluid and proppant", "[correlations][slurry]") {
  CHECK(slurry_density(0.0, 1000, 2650) == 1000.0);
  CHECK_THAT(slurry_density(0.2, 1000, 2650), WithinRel(1330.0, 1e-15));
  // Mass of 1 m^3 slurry = mass of its fluid plus its proppant.
  CHECK_THAT(slurry_density(0.37, 1000, 2650), WithinRel(0.63 * 1000 + 0.37 * 2650, 1e-15));
}

TEST_CASE("Slurry mass flux (5.9) is the sum of phase fluxes, no slip gives rho_s u",
          "[correlations][slurry]") {
  const double c = 0.1, rf = 1000, rp = 2650, u = 0.3;
  CHECK_THAT(slurry_mass_flux(c, rf, u, rp, u), WithinRel(slurry_density(c, rf, rp) * u, 1e-15));
  CHECK_THAT(slurry_velocity(c, rf, u, rp, u), WithinRel(u, 1e-15));
  // With slip h(c, d/W) < 1 the slurry is slower than the fluid but faster than the proppant.
  const double up = slip_ratio(c, 0.2) * u;
  const double us = slurry_velocity(c, rf, u, rp, up);
  CHECK(us < u);
  CHECK(us > up);
  CHECK_THROWS_WITH(slurry_density(0.1, 0.0, 2650), "slurry_density: fluid_density = 0 is outside (0, inf)");
}

TEST_CASE("Inserting at (6.7) and counting with (3.8) returns the modified average fluid velocity",
          "[correlations][transport]") {
  // The insert rate feeds particles at <u_f>(1 - c), the uniform-flow law (3.16).
  const double uf = 0.125, c = 0.1, A = 4e-3 * 8e-4, rp = 2650;
  const double mdot = insert_mass_rate(uf, c, A, rp);
  CHECK_THAT(mdot, WithinRel(uf * 0.9 * 0.1 * A * rp, 1e-15));
  CHECK_THAT(counter_particle_velocity(mdot, c, A, rp),
             WithinRel(uniform_flow_particle_velocity(uf, c), 1e-14));
  CHECK(insert_mass_rate(uf, 0.0, A, rp) == 0.0);
  CHECK_THROWS_WITH(counter_particle_velocity(mdot, 0.0, A, rp),
                    "counter_particle_velocity: concentration = 0 is outside (0, 0.63)");
}

TEST_CASE("PTC (6.8) is one when the branch takes proppant in proportion to fluid",
          "[correlations][transport]") {
  CHECK_THAT(particle_transport_coefficient(0.2, 1.0, 0.2), WithinRel(1.0, 1e-15));
  CHECK_THAT(particle_transport_coefficient(0.1, 1.0, 0.2), WithinRel(0.5, 1e-15));
  CHECK(particle_transport_coefficient(0.0, 1.0, 0.3) == 0.0);
  CHECK_THROWS_WITH(particle_transport_coefficient(0.1, 1.0, 0.0),
                    "particle_transport_coefficient: branch_fluid_fraction = 0 is outside (0, 1]");
  CHECK_THROWS_AS(particle_transport_coefficient(0.1, 0.0, 0.5), InvalidParameter);
}
