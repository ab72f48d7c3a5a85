// Per-cell viscosity factor (CellViscosityFactor, viscosity_factor.hpp) on a 3D periodic slot
// (walls normal to y, periodic x and z, mean pressure gradient G) with two fluids in layers: a
// band |y - W/2| < W/4 of factor f2 between two wall layers of factor f1. Reference: the exact
// steady solution with matched stress. tau = G (W/2 - y) (symmetry), and in each layer
//   du/dy = (tau / (f K))^(1/n),
// so with m = 1 + 1/n, for y <= W/4
//   u = (G / (f1 K))^(1/n) [(W/2)^m - (W/2 - y)^m] / m,
// and for W/4 <= y <= W/2
//   u = u(W/4) + (G / (f2 K))^(1/n) [(W/4)^m - (W/2 - y)^m] / m,
// mirrored about W/2 (Newtonian: n = 1, K = mu: piecewise parabolic with a kink at the
// interfaces). The interfaces lie on cell faces (16 or 32 cells across).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {

constexpr double W = 1.0, G = 1.0, f1 = 1.0, f2 = 4.0;

double layered_exact(double y, double K, double n) {
  if (y > 0.5 * W) y = W - y;
  const double m = 1.0 + 1.0 / n;
  auto part = [&](double f, double from, double to) {  // integral of du/dy from y = from to y = to
    return std::pow(G / (f * K), 1.0 / n) * (std::pow(0.5 * W - from, m) - std::pow(0.5 * W - to, m)) / m;
  };
  if (y <= 0.25 * W) return part(f1, 0.0, y);
  return part(f1, 0.0, 0.25 * W) + part(f2, 0.25 * W, y);
}

// Max |u - exact| / u_max on the x faces of the steady layered slot with ny cells across.
template <class Base>
double layered_error(Base base, Index ny, double K, double n, double t_end, double max_dt) {
  const MacGrid grid({4, ny, 4}, Vec3(0.25, W, 0.25));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  FlowParams p;
  p.density = 1.0;
  p.max_time_step = max_dt;
  using Fluid = CellViscosityFactor<Base>;
  IncompressibleFlow<Fluid> flow(grid, bc, Fluid(base), p);
  flow.set_drive(MeanPressureGradient{Vec3(G, 0.0, 0.0)});
  for (Index k = 0; k < 4; ++k)
    for (Index j = 0; j < ny; ++j)
      for (Index i = 0; i < 4; ++i) {
        const double y = (static_cast<double>(j) + 0.5) * W / static_cast<double>(ny);
        flow.viscosity_factor()(i, j, k) = std::abs(y - 0.5 * W) < 0.25 * W ? f2 : f1;
      }
  flow.advance_to(t_end);
  const double umax = layered_exact(0.5 * W, K, n);
  double err = 0.0;
  for (Index k = 0; k < 4; ++k)
    for (Index j = 0; j < ny; ++j)
      for (Index i = 0; i < 4; ++i) {
        const double y = (static_cast<double>(j) + 0.5) * W / static_cast<double>(ny);
        err = std::max(err, std::abs(flow.velocity(0)(i, j, k) - layered_exact(y, K, n)));
      }
  return err / umax;
}

}  // namespace

TEST_CASE("A layered Newtonian slot with a per-cell viscosity factor matches the piecewise-parabolic profile",
          "[cfd][viscosity_factor]") {
  // mu = 1, factors 1 | 4 | 1. Second order: the error of the 32-cell run is near the (h/W)^2
  // level of the uniform slot (9.77e-4 at 32 cells); the harmonic edge mean keeps the interface
  // second order (an arithmetic one would give a first-order offset).
  const double e16 = layered_error(rheology::Newtonian({1.0}), 16, 1.0, 1.0, 3.0, 0.02);
  const double e32 = layered_error(rheology::Newtonian({1.0}), 32, 1.0, 1.0, 3.0, 0.02);
  INFO("errors " << e16 << " (16 cells), " << e32 << " (32 cells)");
  CHECK(e32 < 2e-3);
  CHECK(std::log2(e16 / e32) > 1.8);
}

TEST_CASE("A layered power-law slot with a per-cell viscosity factor matches the matched-stress profile",
          "[cfd][viscosity_factor]") {
  // K = 1, n = 0.5 (the shear-rate cut-off at 1e-6 1/s acts within 1e-3 cells of the centre).
  // The edge factor is the power mean of order -1/n (viscosity_factor.hpp); the harmonic mean
  // gave first order here (1.30 % / 0.63 %).
  const rheology::PowerLaw fluid({1.0, 0.5, 1e-6});
  const double e16 = layered_error(fluid, 16, 1.0, 0.5, 4.0, 0.02);
  const double e32 = layered_error(fluid, 32, 1.0, 0.5, 4.0, 0.02);
  INFO("errors " << e16 << " (16 cells), " << e32 << " (32 cells)");
  CHECK(e32 < 5e-3);
  CHECK(std::log2(e16 / e32) > 1.5);
}

TEST_CASE("A non-positive viscosity factor is refused naming the cell", "[cfd][viscosity_factor][errors]") {
  const MacGrid grid({4, 8, 4}, Vec3(1.0, 1.0, 1.0));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  using Fluid = CellViscosityFactor<rheology::Newtonian>;
  IncompressibleFlow<Fluid> flow(grid, bc, Fluid(rheology::Newtonian({1.0})));
  flow.set_drive(MeanPressureGradient{Vec3(1.0, 0.0, 0.0)});
  flow.viscosity_factor()(1, 2, 3) = -0.5;
  CHECK_THROWS_WITH(flow.step(0.01),
                    Catch::Contains("viscosity factor = -0.5") && Catch::Contains("(1, 2, 3)"));
}
