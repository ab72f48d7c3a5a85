// Force and stress access for the coupling layer: pressure at the step's time level, velocity
// gradient / strain rate / viscous stress at a cell, hydrodynamic force and torque over a set of
// cells (volume form) and over a closed surface, each against a flow with a known answer.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {
// Periodic y and z, ConstantPressure on x: a plug accelerating under the linear pressure
// p = p0 (1 - x/L) (exact on the MAC grid; the constant-pressure channel test checks it).
IncompressibleFlow<rheology::Newtonian> uniform_gradient_box(Index n, double p0) {
  const MacGrid grid({n, n, n}, Vec3(1, 1, 1));
  BoxBoundary bc;
  bc.set(Face::x_low, ConstantPressure{p0}).set(Face::x_high, ConstantPressure{0.0});
  FlowParams p;
  p.density = 1.0;
  return IncompressibleFlow(grid, bc, rheology::Newtonian({0.1}), p);
}
}  // namespace

TEST_CASE("The force on a body in a uniform pressure gradient is -V grad p, in volume and surface form",
          "[cfd][forces]") {
  // Reference: Archimedes, F = -V grad p for a body of volume V in the linear pressure field
  // p = p0 (1 - x/L) (grad p = -p0/L e_x), the plug flow carrying no viscous stress. Volume form:
  // V = the cells of the set (exact: the face weights add up to one cell volume per cell); surface
  // form: V = 4/3 pi R^3 (the Gauss-Legendre sphere integrates the linear p n exactly). Both to
  // round-off; the torque about the centre of the symmetric set vanishes.
  const Index n = 16;
  const double p0 = 2.0, radius = 0.3;
  auto flow = uniform_gradient_box(n, p0);
  // The incremental projection starts from p = 0: its start-up transient decays by a factor
  // ~0.42 per step (measured); after 60 steps it is below round-off.
  for (int s = 0; s < 60; ++s) flow.step(0.01);
  const Vec3 centre(0.5, 0.5, 0.5);
  const auto& g = flow.grid();
  auto in_ball = [&](Index i, Index j, Index k) { return (g.cell_centre(i, j, k) - centre).norm() < radius; };
  Index cells = 0;
  for (Index k = 0; k < n; ++k)
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i) cells += in_ball(i, j, k) ? 1 : 0;
  const double h = 1.0 / static_cast<double>(n);
  const auto vol = load_on_cells(flow, in_ball, centre);
  INFO("volume form: F = " << vol.force.transpose() << ", T = " << vol.torque.transpose() << ", cells "
                           << cells);
  CHECK_THAT(vol.force[0], Catch::Matchers::WithinRel(static_cast<double>(cells) * h * h * h * p0, 1e-10));
  CHECK(std::abs(vol.force[1]) + std::abs(vol.force[2]) <= 1e-12 * p0);
  CHECK(vol.torque.norm() <= 1e-12 * p0);
  const auto surf = load_on_surface(flow, sphere_surface(centre, radius, 8), centre);
  INFO("surface form: F = " << surf.force.transpose() << ", T = " << surf.torque.transpose());
  CHECK_THAT(surf.force[0],
             Catch::Matchers::WithinRel(4.0 / 3.0 * pi * radius * radius * radius * p0, 1e-10));
  CHECK(std::abs(surf.force[1]) + std::abs(surf.force[2]) <= 1e-12 * p0);
  CHECK(surf.torque.norm() <= 1e-12 * p0);
  // The plug carries no shear: zero gradient and stress inside.
  CHECK(velocity_gradient(flow, 8, 8, 8).norm() <= 1e-10);
  CHECK(viscous_stress(flow, 8, 8, 8).norm() <= 1e-10);
}

TEST_CASE("Velocity gradient, strain rate and viscous stress reproduce plane Couette flow", "[cfd][forces]") {
  // Reference: steady Couette flow u = U y / H between a fixed wall and a lid moving at U: grad u
  // has the single entry d u / d y = U / H, tau_xy = tau_yx = mu U / H (exact on the MAC grid).
  // 3D: x and z periodic with several cells.
  const double mu = 0.2, U = 1.5, H = 1.0;
  const MacGrid grid({4, 8, 4}, Vec3(1, H, 1));
  BoxBoundary bc;
  bc.set(Face::y_low, NoSlipWall{}).set(Face::y_high, MovingWall{Vec3(U, 0, 0)});
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({mu}), p);
  flow.set_velocity([&](const Vec3& x) { return Vec3(U * x[1] / H, 0, 0); });
  flow.step(0.01);
  Mat3 expected = Mat3::Zero();
  expected(0, 1) = U / H;
  for (Index j = 1; j < 7; ++j) {
    const Mat3 g = velocity_gradient(flow, 2, j, 1);
    CHECK((g - expected).norm() <= 1e-10);
    CHECK((strain_rate(flow, 2, j, 1) - 0.5 * (expected + expected.transpose())).norm() <= 1e-10);
    CHECK((viscous_stress(flow, 2, j, 1) - mu * (expected + expected.transpose())).norm() <= 1e-10);
  }
  // The stress is uniform: a closed surface in the flow carries no net force or torque.
  const auto load = load_on_surface(flow, sphere_surface(Vec3(0.5, 0.5, 0.5), 0.25, 8), Vec3(0.5, 0.5, 0.5));
  CHECK(load.force.norm() <= 1e-10);
  CHECK(load.torque.norm() <= 1e-10);
}

namespace {
// Taylor-Green cells (k = 1), u = (sin x cos y, -cos x sin y) e^{-2 nu t}:
// p = (rho / 4)(cos 2x + cos 2y) e^{-4 nu t}. Returns p - mean(p) at the cells at t = 0.5 s, from
// cell_pressure() (time_level) or from the stored pressure().
std::vector<double> tg_pressure(Index n, int steps, bool time_level) {
  const double nu = 0.05, t_end = 0.5;
  const MacGrid grid({n, n, 1}, Vec3(2 * pi, 2 * pi, 2 * pi / static_cast<double>(n)));
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, BoxBoundary{}, rheology::Newtonian({nu}), p);
  flow.set_velocity([&](const Vec3& x) {
    return Vec3(std::sin(x[0]) * std::cos(x[1]), -std::cos(x[0]) * std::sin(x[1]), 0.0);
  });
  for (int s = 0; s < steps; ++s) flow.step(t_end / steps);
  std::vector<double> out;
  double mean = 0.0;
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) {
      out.push_back(time_level ? flow.cell_pressure(i, j, 0) : flow.pressure()(i, j, 0));
      mean += out.back();
    }
  for (double& v : out) v -= mean / static_cast<double>(out.size());
  return out;
}
double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0.0;
  for (std::size_t q = 0; q < a.size(); ++q) e = std::max(e, std::abs(a[q] - b[q]));
  return e;
}
double tg_exact_error(Index n, int steps) {
  const auto num = tg_pressure(n, steps, true);
  std::vector<double> ex;
  const double h = 2 * pi / static_cast<double>(n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i)
      ex.push_back(0.25 * (std::cos(2 * (i + 0.5) * h) + std::cos(2 * (j + 0.5) * h)) *
                   std::exp(-4 * 0.05 * 0.5));
  // the exact field has zero mean over the cells
  return max_diff(num, ex);
}
}  // namespace

TEST_CASE("The cell pressure is the pressure at the step's time level, second order in time",
          "[cfd][forces]") {
  // References: (1) the exact Taylor-Green pressure at t = time(): the error of cell_pressure()
  // is the spatial error of the scheme, second order in h (32^2 -> 64^2 measured 4.12e-3 ->
  // 1.05e-3, ratio 3.93; asserted > 3.6). (2) Time order at fixed grid (32^2) against a run with
  // 512 steps: cell_pressure() (p^{n+1/2} extrapolated with the last increment) converges at
  // second order in dt (ratio of errors at 32 and 64 steps ~ 4, asserted > 3.5), the stored
  // pressure() (which lives at t - dt/2) only at first order (ratio ~ 2, asserted < 2.5): so the
  // extrapolation is what puts the pressure at the step's time level.
  const double e32 = tg_exact_error(32, 64), e64 = tg_exact_error(64, 64);
  INFO("error vs exact p(t): 32^2 " << e32 << ", 64^2 " << e64);
  CHECK(e32 < 5e-3);
  CHECK(e32 / e64 > 3.6);
  const auto ref = tg_pressure(32, 512, true);
  const double c32 = max_diff(tg_pressure(32, 32, true), ref), c64 = max_diff(tg_pressure(32, 64, true), ref);
  const double s32 = max_diff(tg_pressure(32, 32, false), ref),
               s64 = max_diff(tg_pressure(32, 64, false), ref);
  INFO("time error vs 512 steps: cell_pressure " << c32 << " -> " << c64 << ", pressure() " << s32 << " -> "
                                                 << s64);
  CHECK(c32 / c64 > 3.5);
  CHECK(s32 / s64 < 2.5);
  CHECK(c64 < s64);
}

TEST_CASE("Wall shear stress of plane Poiseuille flow balances the driving gradient", "[cfd][forces]") {
  // Reference: steady plane Poiseuille flow between walls y = 0, H under the mean gradient G:
  // u = G y (H - y) / (2 mu), wall shear stress tau_w = G H / 2 on each wall, in the flow
  // direction (exact momentum balance: 2 tau_w A = G V). The scheme's steady state is that
  // quadratic plus a slip G h^2 / (8 mu) (ghost rule), and the wall stress is the scheme's own
  // wall flux: tau_w = G H / 2 to round-off once steady. 3D: x and z periodic with several
  // cells, started from the exact profile, run to the discrete steady state (slowest mode
  // e^{-pi^2 nu t / H^2}: t = 10 leaves 1e-21).
  const double mu = 0.5, G = 3.0, H = 1.0;
  const MacGrid grid({4, 12, 3}, Vec3(1.0, H, 0.75));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({mu}), p);
  flow.set_drive(MeanPressureGradient{Vec3(G, 0.0, 0.0)});
  flow.set_velocity([&](const Vec3& x) { return Vec3(G * x[1] * (H - x[1]) / (2 * mu), 0, 0); });
  for (int s = 0; s < 500; ++s) flow.step(0.02);
  double total = 0.0;
  for (Index k = 0; k < 3; ++k)
    for (Index i = 0; i < 4; ++i) {
      const Vec3 lo = wall_shear_stress(flow, Face::y_low, i, 0, k);
      const Vec3 hi = wall_shear_stress(flow, Face::y_high, i, 0, k);
      CHECK_THAT(lo[0], Catch::Matchers::WithinRel(G * H / 2, 1e-10));
      CHECK_THAT(hi[0], Catch::Matchers::WithinRel(G * H / 2, 1e-10));
      CHECK(std::abs(lo[1]) + std::abs(lo[2]) + std::abs(hi[1]) + std::abs(hi[2]) <= 1e-12);
      total += (lo[0] + hi[0]) * grid.spacing(0) * grid.spacing(2);
    }
  CHECK_THAT(total, Catch::Matchers::WithinRel(G * 1.0 * H * 0.75, 1e-10));
  CHECK_THROWS_AS(wall_shear_stress(flow, Face::x_low, 0, 0, 0), InvalidParameter);
}

TEST_CASE("Surface force on a masked sphere in a periodic array equals the momentum balance G L^3",
          "[cfd][forces][mask]") {
  // Reference: exact momentum balance of the steady periodic cell driven by the mean gradient
  // G: the force of the fluid on the body (true pressure p - G x) is G L^3. The engine's p is the
  // periodic part, so F = load_on_surface(sphere R) + G (4/3) pi R^3 for any sphere R around the
  // body inside the cell. 16^3, staircase sphere a = 0.31 (the sphere-array test's cell, Stokes
  // regime): measured F / (G L^3) - 1 = -0.3 %, -0.2 %, -0.2 % at R = 0.42, 0.44, 0.46 (24^3:
  // within 0.2 %); asserted within 1 % (discretisation of p and tau next to the staircase), the
  // torque about the centre within 1e-12 (symmetry) and the transverse force within 1e-12.
  const Index n = 16;
  const double a = 0.3102;
  const MacGrid grid({n, n, n}, Vec3(1.0, 1.0, 1.0));
  const Vec3 centre(0.5, 0.5, 0.5);
  SolidMask mask(grid, [&](const Vec3& x) { return (x - centre).norm() - a; });
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, BoxBoundary{}, rheology::Newtonian({1.0}), p, mask);
  flow.set_drive(MeanPressureGradient{Vec3(1.0, 0.0, 0.0)});
  for (int s = 0; s < 60; ++s) flow.step(0.02);  // steady to 1e-6 (viscous time L^2 / nu = 1)
  for (double R : {0.42, 0.44, 0.46}) {
    const auto load = load_on_surface(flow, sphere_surface(centre, R, 16), centre);
    const double f = load.force[0] + 4.0 / 3.0 * pi * R * R * R;
    INFO("R = " << R << ": F = " << f << ", transverse " << load.force[1] << " " << load.force[2]);
    CHECK(std::abs(f - 1.0) <= 0.01);
    CHECK(std::abs(load.force[1]) + std::abs(load.force[2]) <= 1e-12);
    CHECK(load.torque.norm() <= 1e-12);
  }
}
