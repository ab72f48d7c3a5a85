// The limited (TVD) advection option: bounded where central advection oscillates, conservative,
// second order on smooth flow, and on the lid-driven cavity at Re = 1000 no velocity above the lid's.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "proppant/cfd.hpp"
#include "proppant/cfd/validation/cavity.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {
struct StepResult {
  double max = 0.0, min = 0.0, l1 = 0.0, mean_drift = 0.0;
};

// A velocity step u(y) = 1 on 0.25 < y < 0.75, else 0, carried one period by the uniform v = 1
// (periodic 4 x n x 1, nu = 1e-9: cell Peclet number ~ 1e7). The exact solution is the initial
// profile again; u stays a function of y and v stays 1 (div u = 0 exactly).
template <class A>
StepResult carried_step(Index n) {
  const MacGrid grid({4, n, 1}, Vec3(4.0 / static_cast<double>(n), 1.0, 1.0 / static_cast<double>(n)));
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow<rheology::Newtonian, NoTurbulence, A> flow(grid, BoxBoundary{},
                                                                rheology::Newtonian({1e-9}), p);
  flow.set_velocity([](const Vec3& x) { return Vec3(x[1] > 0.25 && x[1] < 0.75 ? 1.0 : 0.0, 1.0, 0.0); });
  const int steps = 5 * static_cast<int>(n);  // Courant number 0.2
  StepResult r{-1.0, 1.0, 0.0, 0.0};
  for (int s = 0; s < steps; ++s) {
    flow.step(1.0 / steps);
    for (Index i = 0; i < 4; ++i)
      for (Index j = 0; j < n; ++j) {
        r.max = std::max(r.max, flow.velocity(0)(i, j, 0));
        r.min = std::min(r.min, flow.velocity(0)(i, j, 0));
      }
  }
  const double h = 1.0 / static_cast<double>(n);
  double mean = 0.0;
  for (Index j = 0; j < n; ++j) {
    const double y = (static_cast<double>(j) + 0.5) * h;
    r.l1 += std::abs(flow.velocity(0)(1, j, 0) - (y > 0.25 && y < 0.75 ? 1.0 : 0.0)) * h;
    mean += flow.velocity(0)(1, j, 0) * h;
  }
  r.mean_drift = mean - 0.5;
  return r;
}

// Taylor-Green vortex (nu = 0.01, t = 1, 4n steps): max error of u against the exact solution.
template <class A>
double taylor_green_error(Index n) {
  const double nu = 0.01, t_end = 1.0;
  const MacGrid grid({n, n, 1}, Vec3(2 * pi, 2 * pi, 2 * pi / static_cast<double>(n)));
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow<rheology::Newtonian, NoTurbulence, A> flow(grid, BoxBoundary{},
                                                                rheology::Newtonian({nu}), p);
  flow.set_velocity([&](const Vec3& x) {
    return Vec3(std::sin(x[0]) * std::cos(x[1]), -std::cos(x[0]) * std::sin(x[1]), 0.0);
  });
  const int steps = 4 * static_cast<int>(n);
  for (int s = 0; s < steps; ++s) flow.step(t_end / steps);
  double e = 0.0;
  const double decay = std::exp(-2 * nu * t_end);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) {
      const Vec3 x = grid.face_centre(0, i, j, 0);
      e = std::max(e, std::abs(flow.velocity(0)(i, j, 0) - std::sin(x[0]) * std::cos(x[1]) * decay));
    }
  return e;
}
}  // namespace

TEST_CASE("TVD advection carries a velocity step without overshoot where central advection oscillates",
          "[cfd][advection]") {
  // Reference: the exact solution of the pure advection (the initial step, one period later)
  // and the TVD property (no new extrema; Sweby 1984). Measured at 64 cells: central max 1.478,
  // min -0.478 (L1 error 0.158); van Leer max 1, min -5e-16 (L1 0.060); MC max 1 (L1 0.053).
  // Asserted: central overshoots by > 0.2 (the test can tell the schemes apart); TVD stays in
  // [0, 1] to 1e-12 at every step; the mean of u is conserved to 1e-12 by all three.
  const auto central = carried_step<CentralAdvection>(64);
  const auto vl = carried_step<TvdAdvection<VanLeerLimiter>>(64);
  const auto mc = carried_step<TvdAdvection<MonotonizedCentralLimiter>>(64);
  INFO("central: max " << central.max << " min " << central.min << " L1 " << central.l1 << "; van Leer: max "
                       << vl.max << " min " << vl.min << " L1 " << vl.l1 << "; MC: max " << mc.max << " min "
                       << mc.min << " L1 " << mc.l1);
  CHECK(central.max > 1.2);
  for (const auto& r : {vl, mc}) {
    CHECK(r.max <= 1.0 + 1e-12);
    CHECK(r.min >= -1e-12);
    CHECK(r.l1 < 0.5 * central.l1);
  }
  for (const auto& r : {central, vl, mc}) CHECK(std::abs(r.mean_drift) <= 1e-12);
}

TEST_CASE("TVD advection is second order on a smooth flow", "[cfd][advection]") {
  // Reference: the exact Taylor-Green vortex. The limiters clip the slope at the extrema, so the
  // max error is larger than central's (measured 16/32/64: van Leer 1.18e-2, 3.18e-3, 7.27e-4,
  // orders 1.89, 2.13; MC 1.10e-2, 3.42e-3, 6.68e-4, orders 1.69, 2.36; central 6.26e-5 at 32^2)
  // but the order from 32^2 to 64^2 is second (asserted >= 1.8).
  const double v32 = taylor_green_error<TvdAdvection<VanLeerLimiter>>(32);
  const double v64 = taylor_green_error<TvdAdvection<VanLeerLimiter>>(64);
  const double m32 = taylor_green_error<TvdAdvection<MonotonizedCentralLimiter>>(32);
  const double m64 = taylor_green_error<TvdAdvection<MonotonizedCentralLimiter>>(64);
  INFO("van Leer " << v32 << " -> " << v64 << ", MC " << m32 << " -> " << m64);
  CHECK(std::log2(v32 / v64) >= 1.8);
  CHECK(std::log2(m32 / m64) >= 1.8);
  CHECK(v64 < 1e-3);
  CHECK(m64 < 1e-3);
}

TEST_CASE("TVD advection: the Re = 1000 cavity never exceeds the lid velocity", "[cfd][advection][cavity]") {
  // The spin-up of the Re = 1000 cavity at 32^2 (cell Reynolds number 31) to t = 5: |u| <= U
  // and |v| <= U on every interior face at every step (the steady 64^2 / 128^2 runs against
  // Botella & Peyret are example_04_cavity --advection vanleer, docs/validation.md).
  FlowParams p;
  p.density = 1.0;
  auto flow = validation::make_unit_cavity<TvdAdvection<VanLeerLimiter>>(32, 1000.0, p);
  double umax = 0.0;
  while (flow.time() < 5.0) {
    flow.step();
    for (int c = 0; c < 2; ++c)
      flow.layout().for_active(c, [&](Index q) { umax = std::max(umax, std::abs(flow.velocity(c)[q])); });
  }
  INFO("max |u|, |v| over the run: " << umax);
  CHECK(umax <= 1.0);
  CHECK(flow.relative_divergence() <= 1e-10);
}
