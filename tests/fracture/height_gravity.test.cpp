// Height-contained growth against the PKN/Nordgren similarity solution, and the slurry density
// path ((5.8) into the gravity term of the lubrication flow) against hydrostatics
// (docs/validation.md, fracture rows).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "proppant/fracture/benchmarks.hpp"
#include "proppant/fracture/proppant/transport_models.hpp"
#include "proppant/fracture/proppant_coupling.hpp"
#include "proppant/fracture/reference/pkn.hpp"

using namespace proppant;
using namespace proppant::fracture;

namespace {
double half_length(const FractureState& s) {
  double x0 = 1e300, x1 = -1e300;
  for (const FrontCell& f : s.footprint.tip)
    for (const Vec2& p : front_segment(s.mesh, f)) {
      x0 = std::min(x0, p[0]);
      x1 = std::max(x1, p[0]);
    }
  return 0.5 * (x1 - x0);
}
}  // namespace

// Example 10's pkn case (PyFrac 1.1.1 Ex2_height_contained material: E 3.3e10 Pa, nu 0.4,
// mu 1.1e-3 Pa s, Q0 1e-3 m^3/s into both wings, sigma 1 MPa in the 6 m layer and 7.5 MPa in the
// barriers) on the example's mesh, 33 cells across the 10.2 m tall mesh (0.31 m, 19.4 cells
// across h), to t = 50 s (L/h = 2.8) instead of 100 s. Tolerance 5 % on the half-length and on
// w0, the PKN model error at this contrast (the equilibrium height 6.35-6.5 m alone shifts
// Nordgren's length by -4.5 to -6 %: docs/validation.md). The test fails on coarser meshes: on
// 0.41 m cells (25 across) the length is -6.1 % at 50 s, on 0.6 m cells -14.6 %.
TEST_CASE("Height-contained growth between stress barriers follows Nordgren's PKN solution",
          "[fracture][pkn]") {
  const double h = 6.0;
  const benchmarks::Setup b = benchmarks::height_contained(h);
  const double Q0 = b.injection.rates.front(), mu = b.fluid.consistency;
  const Solid& solid = b.solid;
  const int nz = 33;
  const Mesh mesh = benchmarks::height_contained_mesh(nz, h);
  const double hz = mesh.hz();
  PlanarFracture sim(solid, b.fluid, b.injection, b.controls, b.start(mesh));
  double worst_mass = 0;
  sim.advance_to(50.0, [&](const PlanarFracture& f) {
    worst_mass = std::max(worst_mass, std::abs(f.state().mass_balance_error()));
  });
  const FractureState& s = sim.state();
  const double Ep = solid.plane_strain_modulus(), Qw = 0.5 * Q0;
  const double L = reference::pkn_length(Ep, Qw, mu, h, s.time),
               W = reference::pkn_width(Ep, Qw, mu, h, s.time);
  const double el = half_length(s) / L - 1, ew = s.w[sim.sources().front()] / W - 1;
  WARN("PKN at t = " << s.time << " s on " << hz << " m cells: half-length " << half_length(s)
                     << " m (Nordgren " << L << ", " << 100 * el << " %), w0 " << s.w[sim.sources().front()]
                     << " m (" << W << ", " << 100 * ew << " %), mass balance " << worst_mass);
  CHECK(half_length(s) / h >= 2.0);
  CHECK(std::abs(el) < 0.05);
  CHECK(std::abs(ew) < 0.05);
  CHECK(worst_mass < 1e-10);
}

// The density path: the coupling sets the slurry density (5.8), rho_s = (1 - c) rho_f + c rho_p,
// into the simulator's gravity term. A toughness-dominated radial fracture (K_Ic 1 MPa m^0.5)
// filled with a suspension (c = 0.3, no settling, no slip) is shut in without leak-off; the front
// arrests and the slurry comes to rest (diffusion time of the pressure ~ mu' R^3 / (E' w^3) ~ 4 s
// at c = 0.3, Keck), so after 60 s the pressure in the source column must be hydrostatic:
// dp/dz = -rho_s g (z up). The slope is a least-squares fit over the column's channel cells within
// half the radius of the source; rho_s is (5.8) at those cells' mean concentration. Tolerance 2 %:
// the residual flow after ~15 diffusion times is far below it, the concentration varies by a few
// per cent across the cells fitted; with the fluid's density instead of (5.8) the slope would be
// off by 33 %, with gravity counted twice by 100 %.
TEST_CASE("Slurry density (5.8) drives a hydrostatic pressure gradient rho_s g in a fracture at rest",
          "[fracture][proppant][density]") {
  // The radial K benchmark's rock, with a viscous slurry carrier and a short injection.
  benchmarks::Setup b = benchmarks::radial_toughness();
  b.fluid.consistency = 1.1e-3;
  b.fluid.density = 1000;
  b.injection.times = {0.0, 0.5};
  b.injection.rates = {1e-4, 0.0};
  b.controls.step.asymptote = TipAsymptote::universal;
  b.controls.gravity = 9.81;
  b.start_radius = 0.1;
  const Mesh mesh = benchmarks::radial_mesh(31);
  PlanarFracture sim(b.solid, b.fluid, b.injection, b.controls, b.start(mesh));
  TransportParams tp;
  tp.particle.particle_diameter = 1e-6;  // no bridging
  tp.particle.particle_density = 2650;
  tp.particle.fluid_density = 1000;
  ProppantTransport<NoSettling, NoSlip, DonorCell> transport(transport_grid(mesh), tp);
  ProppantFracture coupled(sim, transport, [](double, double) { return 0.3; });
  coupled.advance_to(0.5);
  const FractureState& s = sim.state();
  struct Fit {
    double slope = 0, rho = 0, cmin = 1, cmax = 0, n = 0;
  };
  auto fit = [&] {
    const Mesh& m = s.mesh;
    const Index src = sim.sources().front(), col = m.column(src);
    const double R = mean_front_radius(s, m.x(src), m.z(src));
    const VecX c = transport.concentration(as_span(s.w));
    double sz = 0, sp = 0, szz = 0, szp = 0, sc = 0;
    Fit f;
    for (Index k : s.footprint.channel) {
      if (m.column(k) != col || std::abs(m.z(k) - m.z(src)) > 0.5 * R) continue;
      sz += m.z(k);
      sp += s.p[k];
      szz += m.z(k) * m.z(k);
      szp += m.z(k) * s.p[k];
      sc += c[k];
      f.n += 1;
      f.cmin = std::min(f.cmin, c[k]);
      f.cmax = std::max(f.cmax, c[k]);
    }
    f.slope = (f.n * szp - sz * sp) / (f.n * szz - sz * sz);
    f.rho = slurry_density(sc / f.n, 1000.0, 2650.0);
    return f;
  };
  std::vector<Fit> fits;
  for (double t : {5.5, 20.0, 60.0}) {
    coupled.advance_to(t);
    fits.push_back(fit());
    WARN("hydrostatic at t = " << s.time << " s: dp/dz = " << fits.back().slope << " Pa/m over "
                               << fits.back().n << " cells, -rho_s g = " << -fits.back().rho * 9.81
                               << " (ratio " << fits.back().slope / (-fits.back().rho * 9.81) << "), c in ["
                               << fits.back().cmin << ", " << fits.back().cmax << "]");
  }
  const Fit& f = fits.back();
  REQUIRE(f.n >= 5);
  CHECK(f.cmin > 0.27);
  CHECK(f.cmax < 0.33);
  CHECK(f.slope / (-f.rho * 9.81) == Approx(1.0).epsilon(0.02));
}
