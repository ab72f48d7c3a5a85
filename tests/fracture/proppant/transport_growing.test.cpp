// Proppant transport in a growing fracture (the way the hydraulic solver uses it): cells open
// from zero width during the run, the slurry fluxes are those of the exact slurry balance, and
// proppant follows the fracture as it lengthens.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "proppant/fracture/proppant/transport_models.hpp"
#include "transport_fixture.hpp"

using namespace proppant;
using namespace proppant::fracture;
using proppant::fracture::testing::HydraulicStep;

namespace {

// nz independent rows of nx cells (hx = 1 m, hz = 2 m). Width W(x, t) = W_max(t) (1 - (x / L(t))^2)
// for x < L, 0 beyond, with L = 8 + 0.6 t m and W_max = 4 mm (1 + t / 100 s): every cell only
// widens, so the fluxes from the balance point away from the wellbore at x = 0:
// q_(i+1/2) = sum_{k > i} (W_k^{n+1} - W_k^n) hx / dt, and the source of each row injects the row's
// total volume gain.
const TransportGrid grid{40, 6, 1.0, 2.0};
double width_at(double x, double t) {
  const double length = 8.0 + 0.6 * t, w_max = 4e-3 * (1.0 + t / 100.0);
  return x < length ? w_max * (1.0 - (x / length) * (x / length)) : 0.0;
}
std::vector<double> widths(double t) {
  std::vector<double> w(static_cast<std::size_t>(grid.cells()));
  for (Index j = 0; j < grid.nz; ++j)
    for (Index i = 0; i < grid.nx; ++i)
      w[static_cast<std::size_t>(grid.cell(i, j))] = width_at(grid.x_centre(i), t);
  return w;
}
HydraulicStep growing_step(double t, double dt, double c_in) {
  HydraulicStep s;
  s.dt = dt;
  s.w0 = widths(t);
  s.w1 = widths(t + dt);
  s.qx.assign(static_cast<std::size_t>(grid.x_edges()), 0.0);
  s.qz.assign(static_cast<std::size_t>(grid.z_edges()), 0.0);
  for (Index j = 0; j < grid.nz; ++j) {
    double gain = 0.0;  // sum of (W1 - W0) hx to the right of the edge
    for (Index i = grid.nx - 1; i >= 0; --i) {
      if (i < grid.nx - 1) s.qx[static_cast<std::size_t>(grid.x_edge(i, j))] = gain / dt;
      const auto k = static_cast<std::size_t>(grid.cell(i, j));
      gain += (s.w1[k] - s.w0[k]) * grid.hx;
    }
    s.sources.push_back({grid.cell(0, j), gain * grid.hz / dt, c_in});
  }
  return s;
}
}  // namespace

// Reference: exact free-stream property in a growing fracture: with h = 1, no settling and the
// slurry balance satisfied, c = c0 everywhere the fracture is open, including the cells that
// opened from W = 0 during the run (the tip: a tracer of d = 1 um, so nothing bridges).
TEST_CASE("A uniform suspension fills a growing fracture uniformly, tip cells included",
          "[fracture][proppant][transport][growing]") {
  TransportParams p;
  p.particle.particle_diameter = 1e-6;
  ProppantTransport<NoSettling, NoSlip, Muscl<VanLeer>> tr(grid, p);
  const double c0 = 0.25;
  const auto w0 = widths(0.0);
  VecX m(grid.cells());
  for (Index k = 0; k < grid.cells(); ++k) m[k] = c0 * w0[static_cast<std::size_t>(k)];
  tr.set_proppant_width(m);
  double t = 0.0;
  Index opened = 0;
  for (int n = 0; n < 40; ++n, t += 1.0) tr.step(growing_step(t, 1.0, c0).input());
  const auto w = widths(t);
  double dev = 0.0;
  for (Index k = 0; k < grid.cells(); ++k) {
    const auto u = static_cast<std::size_t>(k);
    if (w[u] <= 0.0) continue;
    if (w0[u] == 0.0) ++opened;
    dev = std::max(dev, std::abs(tr.proppant_width()[k] / w[u] - c0));
  }
  CHECK(opened >= 6 * 20);  // the fracture more than doubled in length
  CHECK(dev < 1e-13);
}

// Reference: conservation (5.10) and 0 <= c <= c_max every step; bridging at the narrowing tip
// (lambda_b d = 0.9 mm); proppant follows the fracture into cells opened after injection began.
TEMPLATE_TEST_CASE("Proppant placed in a growing fracture: conserved, bounded, behind the bridging tip",
                   "[fracture][proppant][transport][growing]", LiuSlipTransport<DonorCell>,
                   LiuSlipTransport<Muscl<VanLeer>>, StokesTransport<DonorCell>) {
  TestType tr(grid);
  const double cmax = tr.params().max_concentration, bridge = tr.params().bridging_width();
  double t = 0.0;
  const auto w_at_injection = widths(5.0);
  Index reached_new = 0;
  for (int n = 0; n < 40; ++n, t += 1.0) {
    const auto s = growing_step(t, 1.0, n < 5 ? 0.0 : 0.3);  // 5 s pad, then 0.3 (about 6.8 ppa)
    tr.step(s.input());
    REQUIRE(std::abs(tr.stored_volume() - tr.admitted_volume()) <=
            1e-10 * std::max(tr.admitted_volume(), 1e-30));
    const VecX& m = tr.proppant_width();
    for (Index k = 0; k < grid.cells(); ++k) {
      const auto u = static_cast<std::size_t>(k);
      REQUIRE(m[k] >= 0.0);
      REQUIRE(m[k] <= cmax * s.w1[u] * (1.0 + 1e-12));
      // A cell still narrower than lambda_b d (so always: widths only grow) holds no proppant.
      if (s.w1[u] < bridge) REQUIRE(m[k] == 0.0);
    }
  }
  for (Index k = 0; k < grid.cells(); ++k)
    if (w_at_injection[static_cast<std::size_t>(k)] == 0.0 && tr.proppant_width()[k] > 0.0) ++reached_new;
  CHECK(reached_new > 0);
  CHECK(tr.admitted_volume() > 0.0);
}
