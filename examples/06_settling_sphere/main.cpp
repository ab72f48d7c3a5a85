// 06_settling_sphere: ten Cate et al. (2002) sphere settling in a closed box, cases E1-E4.
//
// A nylon sphere (D = 15 mm, rho_p = 1120 kg/m^3) released at rest with its bottom 120 mm
// (8 D) above the floor of a 100 x 100 x 160 mm box of silicone oil settles, reaches a peak
// velocity and slows down near the floor. Fluid (ten Cate, Nieuwstad, Derksen & Van den Akker
// 2002, Phys. Fluids 14:4012, Table 1):
//   E1 rho_f = 970 kg/m^3, mu = 0.373 Pa s, u_inf = 0.038 m/s (Re 1.5)
//   E2        965,              0.212,           0.060       (Re 4.1)
//   E3        962,              0.113,           0.091       (Re 11.6)
//   E4        960,              0.058,           0.128       (Re 31.9)
// Reference: the peak settling velocity ten Cate et al. measured in the box, 0.035986 /
// 0.05718 / 0.087269 / 0.12224 m/s for E1-E4 (the values waLBerla's SettlingSphere test uses,
// lssfau/walberla: tests/lbm_mesapd_coupling/momentum_exchange_method/SettlingSphere.cpp), and
// its criterion: the simulated peak within 10 %. The cells are cubes of
// h = D / cells-per-diameter; the box is rounded to whole cells (at 16 cells/D: 107 x 107 x 171
// cells, 100.3 x 100.3 x 160.3 mm). The fluid force comes from the chosen coupling scheme,
// contacts from Hertz-Mindlin, lubrication below the grid from coupling/lubrication.hpp.
// Step: the sphere moves at most a quarter cell per step at u_inf, and dt <= tau_p / 10 with
// tau_p = rho_p D^2 / (18 mu) (the fluid force is held one step behind the particle).
// Writes
//   trajectory.csv          t, gap_over_d (gap between sphere and floor / D), settling_velocity
//                           (positive downward, m/s)
//   reference.csv           ten Cate's u_inf and measured peak velocity
//   settling_sphere.png     settling velocity and gap against time, with the measured peak
// and prints the peak settling velocity against the measured one.
//
// Status (docs/coupling.md, docs/validation.md): DirectForcing is stable at these density
// ratios and its peak converges from below (E1: -16.5 / -8.7 / -4.9 % at 4 / 6 / 10 cells/D;
// E4: -9.3 / -5.7 / -4.4 % at 4 / 5 / 6 cells/D). FictitiousDomain<WithRotation> with its default
// interface stencil: E4 at 6 cells/D 0.12126 m/s (-0.80 %); E1-E3 not run with it. The history
// is compared only through its peak: ten Cate's curves were not available as data.
//
// Usage: example_06_settling_sphere --case E1|E2|E3|E4 [--cells-per-diameter N (16)]
//        [--scheme fictitious-domain|direct-forcing]
//        [--fd-weighting interface-stencil|covered-fraction (FictitiousDomain only; interface-stencil)]
//        [--t-end T (1.2 s)] [--threads N (1)] [--no-plot]
//        --out DIR
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <tuple>

#include "proppant/coupling.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/plot.hpp"
#include "proppant/solver.hpp"

#include "run_guarded.hpp"

using namespace proppant;

namespace {
struct TenCateCase {
  double fluid_density, viscosity, terminal_velocity, measured_peak;
};

TenCateCase ten_cate(const std::string& name) {
  if (name == "E1") return {970.0, 0.373, 0.038, 0.035986};
  if (name == "E2") return {965.0, 0.212, 0.060, 0.05718};
  if (name == "E3") return {962.0, 0.113, 0.091, 0.087269};
  return {960.0, 0.058, 0.128, 0.12224};
}

template <class Scheme>
int simulate(const TenCateCase& tc, int cells_per_d, double t_end, const std::filesystem::path& out,
             bool plot, int threads, typename Scheme::Params scheme = {}) {
  constexpr double tau_p_fraction = 0.1;
  using Solver = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, Scheme, geometry::Box>;
  const double d = 0.015, h = d / cells_per_d;
  const auto cells = [&](double length) { return static_cast<Index>(std::lround(length / h)); };
  const std::array<Index, 3> n{cells(0.1), cells(0.1), cells(0.16)};
  geometry::Box box({Vec3(n[0] * h, n[1] * h, n[2] * h),
                     n,
                     {geometry::BoxAxis::walls, geometry::BoxAxis::walls, geometry::BoxAxis::walls}});
  typename Solver::Params p;
  p.flow.density = tc.fluid_density;
  p.flow.threads = threads;  // the flow's loops and FFTs (FlowParams::threads)
  // The sphere moves at most a quarter cell per step, and the step resolves the particle's
  // response time tau_p = rho_p D^2 / (18 mu) (the fluid force is held one step behind the
  // particle: explicit coupling, stable and smooth for dt <~ tau_p / 10).
  const double tau_p = 1120.0 * d * d / (18.0 * tc.viscosity);
  p.flow.max_time_step = std::min(0.25 * h / tc.terminal_velocity, tau_p_fraction * tau_p);
  p.dem.time_step = 1e-4;
  p.coupling = scheme;
  dem::Material nylon;
  nylon.density = 1120.0;
  nylon.youngs_modulus = 5e6;
  nylon.restitution = 0.5;
  Solver s(box, rheology::Newtonian({tc.viscosity}), {nylon}, p);
  dem::ParticleSpec sphere;
  sphere.radius = 0.5 * d;
  sphere.position = Vec3(0.5 * n[0] * h, 0.5 * n[1] * h, 0.120 + 0.5 * d);
  s.add_particle(sphere);

  io::CsvWriter csv(out / "trajectory.csv", {"t", "gap_over_d", "settling_velocity"});
  double peak = 0.0;
  auto record = [&](const Solver& q, double t) {
    const auto& P = q.particles();
    const double gap = (P.position[0].z() - P.radius[0]) / d;
    const double v = -P.velocity[0].z();
    peak = std::max(peak, v);
    csv.row({t, gap, v});
  };
  auto obs = std::tuple{record, solver::Progress(t_end)};
  const auto t0 = std::chrono::steady_clock::now();
  s.run(t_end, obs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cell_steps = static_cast<double>(n[0] * n[1] * n[2]) * static_cast<double>(s.steps());
  std::cout << Solver::name() << ", " << cells_per_d << " cells per diameter (" << n[0] << " x " << n[1]
            << " x " << n[2] << "), " << s.steps() << " steps to t = " << s.time() << " s in " << wall
            << " s wall (" << cell_steps / wall << " cell-steps/s)\n"
            << "peak settling velocity " << peak << " m/s; ten Cate measured " << tc.measured_peak
            << " m/s (u_inf " << tc.terminal_velocity << "); relative error " << peak / tc.measured_peak - 1.0
            << " (criterion 10 %)\n";
  {
    io::CsvWriter ref(out / "reference.csv", {"terminal_velocity", "measured_peak"});
    ref.row({tc.terminal_velocity, tc.measured_peak});
  }
  csv.flush();  // the plot script reads trajectory.csv while this writer is still open
  if (plot) io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", out);
  return 0;
}

int run(int argc, char** argv) {
  std::string which = "E1", scheme = "direct-forcing", out_dir = ".", weighting = "interface-stencil";
  int cells_per_d = 16, threads = 1;
  double t_end = 1.2;
  bool no_plot = false;
  proppant::examples::Args args("example_06_settling_sphere",
                                "ten Cate et al. (2002) settling sphere, cases E1-E4");
  args.choice("--case", which, {"E1", "E2", "E3", "E4"}, "experiment of ten Cate et al. (2002)")
      .integer("--cells-per-diameter", cells_per_d, "cells per sphere diameter", 4, 64)
      .choice("--scheme", scheme, {"fictitious-domain", "direct-forcing"}, "coupling scheme")
      .choice("--fd-weighting", weighting, {"interface-stencil", "covered-fraction"},
              "FictitiousDomain's face weighting (FdWeighting)")
      .real("--t-end", t_end, "simulated time [s]", 0.0, 10.0)
      .integer("--threads", threads, "threads of the flow engine (OpenMP)", 1, 256)
      .flag("--no-plot", no_plot, "skip the PNG")
      .text("--out", out_dir, "output directory");
  args.parse(argc, argv);
  const std::filesystem::path out = out_dir;
  std::filesystem::create_directories(out);
  const TenCateCase tc = ten_cate(which);
  if (scheme == "fictitious-domain") {
    coupling::FictitiousDomainParams fp;
    fp.weighting = weighting == "covered-fraction" ? coupling::FdWeighting::covered_fraction
                                                   : coupling::FdWeighting::interface_stencil;
    return simulate<coupling::FictitiousDomain<coupling::WithRotation>>(tc, cells_per_d, t_end, out, !no_plot,
                                                                        threads, fp);
  }
  return simulate<coupling::DirectForcing<>>(tc, cells_per_d, t_end, out, !no_plot, threads);
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
