// ten Cate et al. (2002) settling sphere with DirectForcing at small resolution: the density
// ratio 1.15-1.17 that the lagged forcing could not hold, and the peak settling velocity against
// the experiment. The full-size runs are examples/06_settling_sphere (docs/validation.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "proppant/coupling.hpp"
#include "proppant/solver.hpp"

using namespace proppant;

namespace {
struct Fluid {
  double density, viscosity, scale_velocity;
};
// ten Cate, Nieuwstad, Derksen & Van den Akker (2002), Phys. Fluids 14:4012, Table 1:
// rho_f, mu and u_inf (used only to size the step) of E1 and E4.
constexpr Fluid e1{970.0, 0.373, 0.038}, e4{960.0, 0.058, 0.128};

// Settling velocity history (positive downward) of the D = 15 mm, rho_p = 1120 sphere released
// with its bottom 120 mm above the floor of the 100 x 100 x 160 mm box, at `cells` per diameter,
// to t_end, as examples/06_settling_sphere runs it.
std::vector<double> settle(const Fluid& f, int cells, double t_end) {
  using Solver =
      ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, coupling::DirectForcing<>, geometry::Box>;
  const double d = 0.015, h = d / cells;
  const auto n = [&](double length) { return static_cast<Index>(std::lround(length / h)); };
  const std::array<Index, 3> c{n(0.1), n(0.1), n(0.16)};
  geometry::Box box({Vec3(c[0] * h, c[1] * h, c[2] * h),
                     c,
                     {geometry::BoxAxis::walls, geometry::BoxAxis::walls, geometry::BoxAxis::walls}});
  Solver::Params p;
  p.flow.density = f.density;
  const double tau_p = 1120.0 * d * d / (18.0 * f.viscosity);
  p.flow.max_time_step = std::min(0.25 * h / f.scale_velocity, 0.1 * tau_p);
  p.dem.time_step = 1e-4;
  dem::Material nylon;
  nylon.density = 1120.0;
  nylon.youngs_modulus = 5e6;
  nylon.restitution = 0.5;
  Solver s(box, rheology::Newtonian({f.viscosity}), {nylon}, p);
  dem::ParticleSpec sphere;
  sphere.radius = 0.5 * d;
  sphere.position = Vec3(0.5 * c[0] * h, 0.5 * c[1] * h, 0.120 + 0.5 * d);
  s.add_particle(sphere);
  std::vector<double> v;
  while (s.time() < t_end) {
    s.step();
    v.push_back(-s.particles().velocity[0].z());
  }
  return v;
}
}  // namespace

TEST_CASE("DirectForcing settles ten Cate's E1 sphere (rho_p/rho_f = 1.155) smoothly at 4 cells per diameter",
          "[coupling][direct-forcing][settling]") {
  // The forcing acts within the step and the particle takes the inner fluid's momentum change
  // (Kempe & Froehlich 2012): the sphere accelerates without overshoot. The previous, lagged
  // forcing oscillated and diverged after about 0.2 s on this case (docs/coupling.md).
  // 0.6 s is 160 steps of tau_p / 10; the velocity then is 0.028 m/s (the peak, 0.030 at this
  // resolution, comes at about 1.5 s).
  // Start-up: the first step has no fluid force yet (free fall at (1 - rho_f/rho_p) g), the
  // second brings in the added mass, so the velocity dips once (0.0054 -> 0.0046 m/s at step 3);
  // from step 5 (t = 0.019 s) on the rise is monotone.
  const std::vector<double> v = settle(e1, 4, 0.6);
  double worst_drop = 0.0;
  for (std::size_t k = 5; k < v.size(); ++k) worst_drop = std::max(worst_drop, v[k - 1] - v[k]);
  INFO("steps " << v.size() << ", v(end) " << v.back() << " m/s, largest step-to-step decrease "
                << worst_drop);
  CHECK(worst_drop < 1e-6);  // monotone rise: no oscillation
  CHECK(v.back() > 0.02);
  CHECK(v.back() < 0.036);
}

TEST_CASE("DirectForcing gives ten Cate's E4 peak settling velocity within 10 % at 5 cells per diameter",
          "[coupling][direct-forcing][settling]") {
  // Reference: the peak settling velocity measured by ten Cate et al. (2002) for E4 (Re 31.9),
  // 0.12224 m/s, as waLBerla's SettlingSphere test uses it (lssfau/walberla:
  // tests/lbm_mesapd_coupling/momentum_exchange_method/SettlingSphere.cpp), with its criterion:
  // within 10 %. Measured: 0.1109 (4 cells/D, -9.3 %), 0.1152 (5, -5.7 %), 0.1168 (6, -4.4 %):
  // converging from below. 1.1 s covers the peak (at about 1 s, before the floor).
  // About 190 steps on 33 x 33 x 53 cells, 10-20 s: the suite's one coupled settling check.
  const std::vector<double> v = settle(e4, 5, 1.1);
  const double peak = *std::max_element(v.begin(), v.end());
  INFO("peak " << peak << " m/s against 0.12224");
  CHECK(std::abs(peak / 0.12224 - 1.0) < 0.1);
  CHECK(peak < 0.12224);  // from below, as the resolution study shows
}
