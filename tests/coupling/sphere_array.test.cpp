// Stokes flow through simple cubic arrays of fixed spheres, the sphere given by the coupling
// scheme (not the engine's mask): the drag against Zick & Homsy (1982), and its dependence on
// the time step at a fixed grid.
#include <catch2/catch.hpp>

#include <algorithm>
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
std::pair<double, double> array_drag(Index n, double phi, double dt, double t_end,
                                     typename Scheme::Params scheme = {}) {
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
  p.coupling = scheme;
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
  // n = 24: a/h = 7.4, D/h = 14.9. Measured K = 4.393 (dt = 0.02, nu dt/a^2 = 0.21) and 4.396
  // (dt = 0.005): +2.4 % and dt-independent to 0.1 %. The carried (integral) part of the forcing
  // needs a few viscous times L^2/nu to settle; the direct passes act within each step.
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
    "The fictitious domain gives the Zick & Homsy array drag within 3 % at 16 cells per diameter, "
    "converging faster than first order and independent of dt",
    "[coupling][fictitious-domain][sphere-array]") {
  // Reference: Zick & Homsy (1982), Table 2, K = 4.292 at phi = 0.125 (see above). Weighting
  // FdWeighting::interface_stencil (the default, coupling/detail/fd_stencil.hpp): faces inside the
  // sphere fixed, fluid faces next to them penalised from their distance to the surface, inside
  // the flow's Crank-Nicolson solve. Measured K = 4.2117 / 4.2490 / 4.2589 / 4.2724 at
  // n = 16 / 24 / 26 / 32 (D/h = 9.9 / 14.9 / 16.1 / 19.9): -1.87 / -1.00 / -0.77 / -0.46 %,
  // order 2.0 from n = 16 to 32 (1.5 and 2.7 for the pairs); dt = 0.005 / 0.02 / 0.08 at n = 24:
  // 4.2497 / 4.2490 / 4.2472 (spread 0.06 %). Tolerances: the 3 % at 16 cells per
  // diameter; order >= 1.5 over 16 -> 32 (better than the covered-fraction blend's 1.0, below);
  // dt spread 0.5 %; the force balance F = G L^3 to 2e-4 (t = 1.2 is steady to 2e-5 at n = 24;
  // at dt = 0.08 and t = 2.4 the balance is 1.1e-4). Run time ~3 s.
  using FD = coupling::FictitiousDomain<coupling::WithoutRotation>;
  coupling::FictitiousDomainParams fp;
  fp.weighting = coupling::FdWeighting::interface_stencil;
  const double phi = 0.125, zick_homsy = 4.292;
  const auto [k16, f16] = array_drag<FD>(16, phi, 0.02, 1.2, fp);
  const auto [k26, f26] = array_drag<FD>(26, phi, 0.02, 1.2, fp);
  const auto [k32, f32] = array_drag<FD>(32, phi, 0.02, 1.2, fp);
  const auto [k24a, f24a] = array_drag<FD>(24, phi, 0.005, 1.2, fp);
  const auto [k24b, f24b] = array_drag<FD>(24, phi, 0.02, 1.2, fp);
  const auto [k24c, f24c] = array_drag<FD>(24, phi, 0.08, 2.4, fp);
  const double order = std::log((zick_homsy - k16) / (zick_homsy - k32)) / std::log(2.0);
  const double spread = (std::max({k24a, k24b, k24c}) - std::min({k24a, k24b, k24c})) / k24b;
  INFO("K = " << k16 << " / " << k26 << " / " << k32 << " at n = 16 / 26 / 32; " << k24a << " / " << k24b
              << " / " << k24c << " at n = 24, dt = 0.005 / 0.02 / 0.08 (spread " << spread << "); order "
              << order << "; Zick & Homsy " << zick_homsy);
  CHECK_THAT(k26, WithinRel(zick_homsy, 0.03));
  CHECK(k16 < k26);
  CHECK(k26 < k32);
  CHECK(k32 < zick_homsy);
  CHECK(order >= 1.5);
  CHECK(spread < 0.005);
  for (const double f : {f16, f26, f32, f24a, f24b, f24c}) CHECK_THAT(f, WithinRel(1.0, 2e-4));
}

TEST_CASE(
    "The fictitious domain with the covered-fraction blend converges to the Zick & Homsy array drag at "
    "first order, independent of dt",
    "[coupling][fictitious-domain][sphere-array]") {
  // FdWeighting::covered_fraction (cfdemSolverIB's u = (1 - f) u + f u_rigid, inside the solve):
  // the fully covered faces hold u = 0 at their centres, up to h/2 inside the sphere, so the
  // represented sphere is smaller by O(h): a first-order error (the 1D analysis in
  // docs/coupling.md). Measured K = 3.710 / 3.926 / 4.014 at D/h = 9.9 / 14.9 / 19.9 (-13.6 /
  // -8.5 / -6.5 %), orders 1.14 and 0.96. Tolerances: order in [0.7, 1.4] (first order with an
  // O(h^2) remainder), dt 0.02 vs 0.005 at D/h = 14.9 within 0.5 % (measured 0.33 %), force
  // balance F = G L^3 to 1e-4. Kept to show what the default gains.
  using FD = coupling::FictitiousDomain<coupling::WithoutRotation>;
  coupling::FictitiousDomainParams fp;  // the default
  fp.weighting = coupling::FdWeighting::covered_fraction;
  const double phi = 0.125, zick_homsy = 4.292;
  const auto [k16, f16] = array_drag<FD>(16, phi, 0.02, 1.2, fp);
  const auto [k24, f24] = array_drag<FD>(24, phi, 0.02, 1.2, fp);
  const auto [k32, f32] = array_drag<FD>(32, phi, 0.02, 1.2, fp);
  const auto [k24s, f24s] = array_drag<FD>(24, phi, 0.005, 1.2, fp);
  const double e16 = zick_homsy - k16, e24 = zick_homsy - k24, e32 = zick_homsy - k32;
  const double order_a = std::log(e16 / e24) / std::log(1.5);
  const double order_b = std::log(e24 / e32) / std::log(4.0 / 3.0);
  INFO("K = " << k16 << " / " << k24 << " / " << k32 << " at n = 16 / 24 / 32 (dt 0.02), " << k24s
              << " at n = 24, dt 0.005; orders " << order_a << ", " << order_b << "; Zick & Homsy "
              << zick_homsy);
  CHECK(e16 > e24);
  CHECK(e24 > e32);
  CHECK(order_a >= 0.7);
  CHECK(order_a <= 1.4);
  CHECK(order_b >= 0.7);
  CHECK(order_b <= 1.4);
  CHECK_THAT(k24s, WithinRel(k24, 0.005));
  for (const double f : {f16, f24, f32, f24s}) CHECK_THAT(f, WithinRel(1.0, 1e-4));
}

TEST_CASE(
    "The fictitious domain imposed after the step leaks: its array drag is a quarter of Zick & Homsy's "
    "(measured, kept for comparison)",
    "[coupling][fictitious-domain][sphere-array]") {
  // Imposition::after_step (impose after the flow step, project again) keeps the force balance
  // but lets the flow through the sphere by about sqrt(nu dt): K = 1.07 at nu dt/a^2 = 0.21
  // against 4.29 (docs/coupling.md). Pinned so that the default's gain stays visible.
  coupling::FictitiousDomainParams fp;
  fp.imposition = coupling::Imposition::after_step;
  const auto [k, f] =
      array_drag<coupling::FictitiousDomain<coupling::WithoutRotation>>(24, 0.125, 0.02, 1.2, fp);
  INFO("K = " << k);
  CHECK(k < 0.5 * 4.292);
  CHECK_THAT(f, WithinRel(1.0, 2e-3));
}
