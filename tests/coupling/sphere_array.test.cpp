// Stokes flow through simple cubic arrays of fixed spheres, the sphere given by the coupling
// scheme (not the engine's mask): the drag against Zick & Homsy (1982), and its dependence on
// the time step at a fixed grid.
#include <catch2/catch.hpp>

#include <cmath>
#include <string_view>

#include "proppant/coupling.hpp"
#include "proppant/solver.hpp"

using namespace proppant;
using Catch::Matchers::WithinRel;

namespace {
// The periodic unit cell of the array: fluid periodic on every axis, the DEM open (the sphere is
// fixed; the DEM's periodic list needs boxes longer than two diameters).
struct ArrayCell : geometry::Box {
  using geometry::Box::Box;
  static constexpr std::string_view name() { return "ArrayCell"; }
  dem::Domain dem_domain() const { return dem::Domain(params().origin, params().origin + params().lengths); }
};

// Sangani & Acrivos (1982), Int. J. Multiphase Flow 8:343, eq. (4.4): K of a simple cubic array.
double sangani_acrivos_k(double phi) {
  const double c = std::cbrt(phi);
  return 1.0 /
         (1.0 - 1.7601 * c + phi - 1.5593 * phi * phi + 3.9799 * std::pow(c, 8) - 3.0734 * std::pow(c, 10));
}

// K = F / (6 pi mu a U) of a fixed sphere of volume fraction phi in the unit periodic cell of
// n^3 cells, mean pressure gradient G = 1, mu = rho = 1 (Stokes: Re ~ 0.01), run to t_end at
// step dt. U is the superficial velocity (mean over all x faces); F is the scheme's force.
template <class Scheme>
std::pair<double, double> array_drag(Index n, double phi, double dt, double t_end) {
  using Solver = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, Scheme, ArrayCell>;
  const double a = std::cbrt(3.0 * phi / (4.0 * pi));
  ArrayCell cell({Vec3(1, 1, 1),
                  {n, n, n},
                  {geometry::BoxAxis::periodic, geometry::BoxAxis::periodic, geometry::BoxAxis::periodic}});
  typename Solver::Params p;
  p.flow.density = 1.0;
  p.flow.max_time_step = dt;
  p.dem.time_step = dt;
  p.dem.gravity = Vec3::Zero();
  p.dem.time_step_check = dem::TimeStepCheck::allow_unsafe;
  p.lubrication.enabled = false;
  dem::Material m;
  m.density = 1.0;
  Solver s(cell, rheology::Newtonian({1.0}), {m}, p);
  s.flow().set_drive(cfd::MeanPressureGradient{Vec3(1, 0, 0)});
  dem::ParticleSpec sp;
  sp.position = Vec3(0.5, 0.5, 0.5);
  sp.radius = a;
  s.add_particle(sp, dem::Fixed{});
  while (s.time() < t_end * (1 - 1e-12)) s.step();
  double sum = 0.0;
  for (Index k = 0; k < n; ++k)
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i) sum += s.flow().velocity(0)(i, j, k);
  const double u = sum / static_cast<double>(n * n * n);
  return {1.0 / (6.0 * pi * a * u), s.particles().external_force[0].x()};
}
}  // namespace

TEST_CASE(
    "Direct forcing gives the Zick & Homsy array drag within 3 % at 15 cells per diameter, independent of dt",
    "[coupling][direct-forcing][sphere-array]") {
  // Reference: Zick & Homsy (1982), J. Fluid Mech. 115:13-26, Table 2 (simple cubic):
  // K = 4.292 at phi = 0.125; the Sangani & Acrivos series agrees within 1e-3.
  const double phi = 0.125, zick_homsy = 4.292;
  CHECK_THAT(sangani_acrivos_k(phi), WithinRel(zick_homsy, 1e-3));
  // n = 24: a/h = 7.4, D/h = 14.9. Measured K = 4.392 (dt = 0.02, nu dt/a^2 = 0.21) and 4.395
  // (dt = 0.005): +2.3 % and dt-independent to 0.1 %. The feedback forcing needs a few viscous
  // times L^2/nu to settle: force / (G L^3) = 0.99984 at t = 3 and 1.00000 at t = 6.
  const auto [k_long, f_long] = array_drag<coupling::DirectForcing<>>(24, phi, 0.02, 6.0);
  const auto [k_short, f_short] = array_drag<coupling::DirectForcing<>>(24, phi, 0.005, 3.0);
  INFO("K = " << k_long << " (dt 0.02), " << k_short << " (dt 0.005); Zick & Homsy " << zick_homsy);
  CHECK_THAT(k_long, WithinRel(zick_homsy, 0.03));
  CHECK_THAT(k_short, WithinRel(zick_homsy, 0.03));
  CHECK_THAT(k_long, WithinRel(k_short, 0.005));
  // In the steady periodic cell the force on the sphere balances the drive exactly: G L^3 = 1.
  CHECK_THAT(f_long, WithinRel(1.0, 1e-3));
  CHECK_THAT(f_short, WithinRel(1.0, 1e-3));
}

TEST_CASE(
    "The fictitious-domain imposition leaks: its array drag falls with a longer step (measured, not a "
    "target)",
    "[coupling][fictitious-domain][sphere-array]") {
  // The literal scheme (impose after the flow step, project again) keeps the force balance
  // exact but lets the flow through the sphere by about sqrt(nu dt): K = 1.07 at
  // nu dt/a^2 = 0.21 and 2.75 at 0.021 against 4.29 (docs/coupling.md). This test pins that
  // behaviour so a fix shows up as a failure here to be turned into the Zick & Homsy check.
  const auto [k, f] = array_drag<coupling::FictitiousDomain<coupling::WithoutRotation>>(24, 0.125, 0.02, 1.2);
  INFO("K = " << k);
  CHECK(k < 0.5 * 4.292);
  CHECK_THAT(f, WithinRel(1.0, 2e-3));
}
