#pragma once
// Example 10's growth cases beside the radial vertices (docs/fracture.md, docs/validation.md):
//
//   pkn        height-contained growth between stress barriers (PyFrac 1.1.1's
//              examples/Ex2_height_contained_CPC.py material: E 3.3e10 Pa, nu 0.4, K_Ic 0,
//              mu 1.1e-3 Pa s, Q0 1e-3 m^3/s into both wings, sigma 1 MPa for |z| < 3 m and
//              7.5 MPa outside, h = 6 m), start from the radial M solution at R = 2 m, the mesh
//              extended along x as the fracture lengthens; against the PKN/Nordgren solution
//              (reference/pkn.hpp) with Q_w = Q0/2. Default mesh: 33 cells across the 10.2 m
//              tall mesh (0.31 m cells, 19.4 across h), to 100 s: on 0.6 m cells (--n 17) the front
//              overshoots into the barriers by 2.5 cells a side (docs/validation.md).
//   radial-mt  leak-off dominated radial growth: PyFrac's radial M benchmark (41 x 41 on +-0.3 m,
//              mu 1.1e-3 Pa s, Q0 1e-3 m^3/s, K_Ic 0.5, start R = 0.1 m) with C_L 5e-5 m/s^0.5
//              (t_mm~ = (mu'^4 Q^6 / (E'^4 C'^18))^(1/7) = 3.9 s), universal tip asymptote; against
//              Carter's volume balance, the M~ radius R = (2 Q0/C')^(1/2) t^(1/4) / pi, as the
//              efficiency falls.
//
// Both write front.csv (t, length or radius, w0, p_net, the reference values, efficiency) and
// check injected = stored + leaked after every step.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>

#include "proppant/fracture.hpp"
#include "proppant/fracture/output.hpp"
#include "proppant/fracture/reference/pkn.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/plot.hpp"

namespace examples10 {

using namespace proppant;
using namespace proppant::fracture;

/// Extent of the front: half the length along x and the height along z [m].
struct Extent {
  double half_length = 0, height = 0;
};
inline Extent front_extent(const FractureState& s) {
  double x0 = 1e300, x1 = -1e300, z0 = 1e300, z1 = -1e300;
  for (const FrontCell& f : s.footprint.tip)
    for (const Vec2& p : front_segment(s.mesh, f)) {
      x0 = std::min(x0, p[0]);
      x1 = std::max(x1, p[0]);
      z0 = std::min(z0, p[1]);
      z1 = std::max(z1, p[1]);
    }
  return s.footprint.tip.empty() ? Extent{} : Extent{0.5 * (x1 - x0), z1 - z0};
}

struct GrowthOptions {
  std::string out;
  int n = 0;  // cells across the height (pkn) or per side (radial-mt); 0: the case's default
  double end_time = 0;
  bool quiet = false;
  std::string front = "default", tip = "default";
};
inline void set_front(const GrowthOptions& o, SimulationControls& ctl) {
  if (o.front == "implicit") ctl.step.front = FrontAdvance::implicit_front;
  if (o.front == "explicit") ctl.step.front = FrontAdvance::explicit_front;
  if (o.front == "dissertation") ctl.step.front = FrontAdvance::dissertation;
  if (o.tip == "m") ctl.step.asymptote = TipAsymptote::viscosity;
  if (o.tip == "k") ctl.step.asymptote = TipAsymptote::toughness;
  if (o.tip == "u1") ctl.step.asymptote = TipAsymptote::universal;
}

/// Height-contained growth against PKN. Returns the worst |length error| over the output times
/// with L / h >= 2.
inline int run_pkn(const GrowthOptions& o) {
  const double h = 6.0;
  benchmarks::Setup b = benchmarks::height_contained(h);
  const double Q0 = b.injection.rates.front(), mu = b.fluid.consistency;
  const Solid& solid = b.solid;
  set_front(o, b.controls);
  const int nz = o.n > 0 ? o.n : 33;  // 19.4 cells across h, 6.7 cells of barrier on each side
  if (nz % 2 == 0 || nz < 11) throw proppant::InvalidParameter("example 10 pkn: --n must be odd and >= 11");
  PlanarFracture sim(solid, b.fluid, b.injection, b.controls,
                     b.start(benchmarks::height_contained_mesh(nz, h)));
  const double Ep = solid.plane_strain_modulus(), Qw = 0.5 * Q0;
  const double t_end = o.end_time > 0 ? o.end_time : 100.0;
  std::filesystem::create_directories(o.out);
  double worst = 0, worst_w = 0, worst_mass = 0;
  const std::clock_t cpu0 = std::clock();
  {
    io::CsvWriter csv(
        std::filesystem::path(o.out) / "front.csv",
        {"t", "half_length", "length_pkn", "length_error", "height", "w0", "w0_pkn", "w0_error", "p_net"});
    for (double t : {20.0, 50.0, 100.0, 200.0, 400.0, 600.0, 1000.0, 2000.0}) {
      if (t > t_end * (1 + 1e-12)) break;
      sim.advance_to(t, [&](const PlanarFracture& f) {
        worst_mass = std::max(worst_mass, std::abs(f.state().mass_balance_error()));
      });
      const FractureState& s = sim.state();
      const Extent e = front_extent(s);
      const Index src = sim.sources().front();
      const double L = reference::pkn_length(Ep, Qw, mu, h, s.time),
                   W = reference::pkn_width(Ep, Qw, mu, h, s.time);
      const double el = e.half_length / L - 1, ew = s.w[src] / W - 1;
      csv.row({s.time, e.half_length, L, el, e.height, s.w[src], W, ew, s.p[src] - sim.sigma()[src]});
      if (e.half_length >= 2 * h) {
        worst = std::max(worst, std::abs(el));
        worst_w = std::max(worst_w, std::abs(ew));
      }
      if (!o.quiet)
        std::cout << "t = " << s.time << " s: L = " << e.half_length << " m (PKN " << L << ", " << 100 * el
                  << " %), height " << e.height << " m, w0 = " << s.w[src] << " m (PKN " << W << ", "
                  << 100 * ew << " %), mesh " << s.mesh.nx() << " x " << s.mesh.nz() << ", "
                  << sim.statistics().steps << " steps\n";
    }
  }
  write_fracture_csv(std::filesystem::path(o.out) / "field_final.csv", sim.state(), sim.sigma());
  write_fracture_vtk(std::filesystem::path(o.out) / "pkn_final.vti", sim.state(), sim.sigma());
  std::cout << "pkn: length_error_max(L/h>=2)=" << worst << " w0_error_max=" << worst_w
            << " mass_error_max=" << worst_mass
            << " cpu_seconds=" << double(std::clock() - cpu0) / CLOCKS_PER_SEC << "\n";
  io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", o.out);
  return 0;
}

/// Leak-off dominated radial growth against the M~ radius.
inline int run_radial_mt(const GrowthOptions& o) {
  benchmarks::Setup b = benchmarks::radial_viscosity(5e-5);
  b.controls.step.asymptote = TipAsymptote::universal;
  set_front(o, b.controls);
  const Solid& solid = b.solid;
  const double Q0 = b.injection.rates.front();
  const int n = o.n > 0 ? o.n : 41;
  if (n % 2 == 0 || n < 11)
    throw proppant::InvalidParameter("example 10 radial-mt: --n must be odd and >= 11");
  const double Ep = solid.plane_strain_modulus(), mup = b.fluid.scaled_consistency(),
               Cp = solid.scaled_leak_off();
  PlanarFracture sim(solid, b.fluid, b.injection, b.controls, b.start(benchmarks::radial_mesh(n)));
  const double t_end = o.end_time > 0 ? o.end_time : 6000.0;
  std::filesystem::create_directories(o.out);
  double worst_mass = 0, last_err = 0, last_eff = 0;
  const std::clock_t cpu0 = std::clock();
  {
    io::CsvWriter csv(std::filesystem::path(o.out) / "front.csv",
                      {"t", "radius", "radius_mt", "radius_error", "radius_m", "efficiency", "w0"});
    for (double t : {1.0, 10.0, 100.0, 1000.0, 3000.0, 6000.0, 1e4, 3e4, 1e5}) {
      if (t > t_end * (1 + 1e-12)) break;
      sim.advance_to(t, [&](const PlanarFracture& f) {
        worst_mass = std::max(worst_mass, std::abs(f.state().mass_balance_error()));
      });
      const FractureState& s = sim.state();
      const double R = mean_front_radius(s, 0, 0), Rmt = reference::mt_vertex_radius(Q0, Cp, s.time);
      const double eff = s.volume() / s.injected_volume;
      last_err = R / Rmt - 1;
      last_eff = eff;
      csv.row({s.time, R, Rmt, last_err, reference::m_vertex_radius(Ep, Q0, mup, s.time), eff,
               s.w[sim.sources().front()]});
      if (!o.quiet)
        std::cout << "t = " << s.time << " s: R = " << R << " m (M~ " << Rmt << ", " << 100 * last_err
                  << " %), efficiency " << eff << ", " << sim.statistics().steps << " steps, " << s.remeshings
                  << " re-meshings\n";
    }
  }
  write_fracture_csv(std::filesystem::path(o.out) / "field_final.csv", sim.state(), sim.sigma());
  std::cout << "radial-mt: radius_error_final=" << last_err << " efficiency_final=" << last_eff
            << " mass_error_max=" << worst_mass
            << " cpu_seconds=" << double(std::clock() - cpu0) / CLOCKS_PER_SEC << "\n";
  io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", o.out);
  return 0;
}

}  // namespace examples10
