// 08_settling_column: resolved CFD-DEM settling between close slot walls (dissertation
// chapter 4; the start of issue 12's study).
//
// The column (geometry::SettlingColumn): walls at y = 0, W; cyclic x of length 5d (4.6) with
// DEM walls d/4 inside the cyclic faces (4.2.1; --no-inner-walls makes the DEM periodic
// instead); height 60d (--height-diameters); open ends p = 0 (4.8) or a closed column
// (--column closed). Water-like fluid (rho_f 1000 kg/m^3, mu from --mu), particles d 0.4 mm,
// rho_p 2650 kg/m^3 (4.3.1), E 5 MPa. Fluid at rest initially. Coupling: DirectForcing.
//   --case multi  (default) particles seeded at random to c in the initial region (the top
//                 third of the column, 4.5d long between the inner walls) and released at
//                 rest; the settling velocity is the particle mean of -u_z averaged over the
//                 second half of the run. Writes settling_table.csv (one row:
//                 d_over_w,c,d,rho_p,mu,column,settling_velocity,force_coefficient; column
//                 is open or closed; c is the realised concentration of the initial region),
//                 transient.csv (t, mean settling velocity, mean fluid w at the top face) and
//                 run_summary.csv (Liu (5.1) and Richardson-Zaki (4.5) beside it).
//   --case single one particle at the centre plane (or --wall-offset 1.1 radii from a wall),
//                 released at rest at the middle of the initial region (4.2.2 used its top; a
//                 particle 1.5d below the open top face made the run unstable at 8 cells/d): its terminal
//                 velocity and F_t = u_Stokes / u (4.3), against Faxen's two-wall series at the
//                 centre (the public bound of Ganatos et al.'s values, d/W <= 0.5).
// and settling.png. force_coefficient is F_t of (4.3) from the measured velocity.
//
// Usage: example_08_settling_column [--case multi|single] [--d-over-w X (0.8)] [--c Y (0.15)]
//        [--mu MU (1e-3)] [--rho-p RHO (2650)] [--column open|closed] [--no-inner-walls]
//        [--height-diameters H (60)] [--seed S (1)] [--t-end T (0.1 s)]
//        [--cells-per-diameter N (8)] [--no-plot] --out DIR
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <tuple>

#include "proppant/correlations/hindered_settling.hpp"
#include "proppant/correlations/liu_settling.hpp"
#include "proppant/correlations/settling.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/geometry/settling_column.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/plot.hpp"
#include "proppant/solver.hpp"

#include "run_guarded.hpp"

using namespace proppant;

namespace {
using Solver = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, coupling::DirectForcing<>,
                              geometry::SettlingColumn>;

struct Options {
  std::string which = "multi", column = "open";
  double d_over_w = 0.8, c = 0.15, mu = 1e-3, rho_p = 2650.0, t_end = 0.1, height = 60.0, wall_offset = 0.0;
  int seed = 1, cells_per_d = 8;
  bool inner_walls = true, plot = true;
};

int simulate(const Options& o, const std::filesystem::path& out) {
  const bool single = o.which == "single";
  geometry::SettlingColumnParams gp;
  gp.diameter_over_width = o.d_over_w;
  gp.concentration = single ? 0.0 : o.c;
  gp.viscosity = o.mu;
  gp.height_diameters = o.height;
  gp.region_height_diameters = o.height / 3.0;  // 4.2.1: 20d of 60d (ending 1d below the top)
  gp.cells_per_diameter = o.cells_per_d;
  gp.ends = o.column == "closed" ? geometry::ColumnEnds::closed : geometry::ColumnEnds::open;
  gp.inner_walls = o.inner_walls;
  const geometry::SettlingColumn col(gp);
  const double d = gp.particle_diameter, r = 0.5 * d;

  Solver::Params p;
  p.flow.density = gp.fluid_density;
  dem::Material m;
  m.density = o.rho_p;
  correlations::ParticleInFluid pf;
  pf.particle_diameter = d;
  pf.particle_density = o.rho_p;
  pf.fluid_density = gp.fluid_density;
  pf.fluid_viscosity = o.mu;
  const double u_stokes = correlations::stokes_settling_velocity(pf);
  const double u_bird = correlations::terminal_velocity(pf).velocity;
  // A quarter cell per step at the unbounded terminal velocity; tau_p / 10 (the held force).
  const double h = col.grid().spacing(0), tau_p = o.rho_p * d * d / (18.0 * o.mu);
  p.flow.max_time_step = std::min(0.25 * h / u_bird, 0.1 * tau_p);
  // Open ends: the flow engine's ConstantPressure faces went unstable at viscous numbers
  // nu dt / h^2 of 0.72 and 0.94 (no particles; stable at 0.5: docs/studies.md), so stay at 0.4.
  if (o.column == "open")
    p.flow.max_time_step = std::min(p.flow.max_time_step, 0.4 * h * h * gp.fluid_density / o.mu);
  p.dem.time_step = 0.8 * 0.2 * dem::rayleigh_time(r, m.density, m.shear_modulus(), m.poisson_ratio);
  p.dem.gravity = col.gravity();
  Solver s(col, rheology::Newtonian({o.mu}), {m}, p);

  const auto sp = col.seeding();
  if (single) {
    dem::ParticleSpec ps;
    ps.radius = r;
    const double y = o.wall_offset > 0.0 ? o.wall_offset * r : 0.5 * col.width();
    ps.position = Vec3(0.5 * col.lengths().x(), y, 0.5 * (sp.lo.z() + sp.hi.z()));
    s.add_particle(ps);
  } else {
    Rng rng(static_cast<std::uint64_t>(o.seed));
    for (const Vec3& x : dem::seed_random(sp, rng)) {
      dem::ParticleSpec ps;
      ps.radius = r;
      ps.position = x;
      s.add_particle(ps);
    }
  }
  const std::size_t n0 = s.particles().position.size();
  const Vec3 region = sp.hi - sp.lo;
  const double c_real = static_cast<double>(n0) * (4.0 / 3.0 * pi * r * r * r) / region.prod();

  io::CsvWriter tr(out / "transient.csv", {"t", "settling_velocity", "fluid_w_top", "particles"});
  const auto n = col.grid().cells();
  double sum = 0.0, weight = 0.0, last_t = 0.0;
  auto record = [&](const Solver& q, double t) {
    const auto& P = q.particles();
    double v = 0.0;
    for (const auto& u : P.velocity) v -= u.z();
    if (!P.velocity.empty()) v /= static_cast<double>(P.velocity.size());
    double w = 0.0;  // mean w on the top face (fluid drawn in: (4.9))
    const auto& wz = q.flow().velocity(2);
    for (Index j = 0; j < n[1]; ++j)
      for (Index i = 0; i < n[0]; ++i) w += wz(i, j, n[2]);
    w /= static_cast<double>(n[0] * n[1]);
    tr.row({t, v, w, static_cast<double>(P.velocity.size())});
    if (t >= 0.5 * o.t_end && !P.velocity.empty()) {
      sum += v * (t - last_t);
      weight += t - last_t;
    }
    last_t = t;
  };
  auto obs = std::tuple{record, solver::Progress(o.t_end)};
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  s.run(o.t_end, obs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const double v = weight > 0.0 ? sum / weight : 0.0;
  const double ft = v > 0.0 ? u_stokes / v : 0.0;
  const bool closed = gp.ends == geometry::ColumnEnds::closed;
  {
    // The summary format: column is the word open or closed (CsvWriter writes numbers only).
    std::ofstream t(out / "settling_table.csv");
    t << "d_over_w,c,d,rho_p,mu,column,settling_velocity,force_coefficient\n";
    const auto num = [](double x) {
      char buf[32];
      const auto end = std::to_chars(buf, buf + sizeof buf, x);
      return std::string(buf, end.ptr);
    };
    t << num(o.d_over_w) << ',' << num(c_real) << ',' << num(d) << ',' << num(o.rho_p) << ',' << num(o.mu)
      << ',' << (closed ? "closed" : "open") << ',' << num(v) << ',' << num(ft) << '\n';
    if (!t) throw IoError("example_08: cannot write " + (out / "settling_table.csv").string());
  }
  const double liu = correlations::liu_settling_velocity(pf, c_real, col.width());
  const double rz = correlations::hindered_settling_velocity(pf, c_real);
  const double faxen = o.d_over_w <= 0.5 ? correlations::slot_centre_stokes_velocity(pf, col.width()) : 0.0;
  const double re_p = gp.fluid_density * v * d / o.mu;
  {
    io::CsvWriter t(out / "run_summary.csv",
                    {"case_single", "column_closed", "inner_walls", "d_over_w", "c", "particles", "t_end",
                     "steps", "settling_velocity", "re_p", "force_coefficient", "u_stokes", "u_bird",
                     "u_liu_5_1", "u_richardson_zaki", "u_faxen_centre", "wall_s", "cpu_s"});
    t.row({single ? 1.0 : 0.0, closed ? 1.0 : 0.0, o.inner_walls ? 1.0 : 0.0, o.d_over_w, c_real,
           static_cast<double>(n0), s.time(), static_cast<double>(s.steps()), v, re_p, ft, u_stokes, u_bird,
           liu, rz, faxen, wall, cpu});
  }
  std::cout << Solver::name() << ": " << (single ? "single particle" : "suspension") << ", " << o.column
            << " column" << (o.inner_walls ? " with inner walls" : ", periodic DEM x") << ", d/W "
            << o.d_over_w << ", c " << c_real << " (" << n0 << " particles), grid " << n[0] << " x " << n[1]
            << " x " << n[2] << ", " << s.steps() << " steps to t = " << s.time() << " s in " << wall
            << " s wall, " << cpu << " s CPU\nsettling velocity " << v << " m/s (Re_p " << re_p << "), F_t "
            << ft << "; Stokes " << u_stokes << ", Bird (4.4) " << u_bird << ", Liu (5.1) " << liu
            << ", Richardson-Zaki (4.5) " << rz;
  if (faxen > 0.0) std::cout << ", Faxen centre " << faxen;
  std::cout << " m/s\n";
  return 0;
}

int run(int argc, char** argv) {
  Options o;
  std::string out_dir = ".";
  bool no_plot = false, no_inner = false;
  proppant::examples::Args args("example_08_settling_column",
                                "resolved CFD-DEM settling between slot walls (chapter 4)");
  args.choice("--case", o.which, {"multi", "single"}, "suspension or single particle")
      .real("--d-over-w", o.d_over_w, "particle diameter / slot width", 0.05, 0.95)
      .real("--c", o.c, "volume concentration in the initial region", 0.0, 0.38)
      .real("--mu", o.mu, "fluid viscosity [Pa s]", 1e-5, 10.0)
      .real("--rho-p", o.rho_p, "particle density [kg/m^3]", 1001.0, 20000.0)
      .choice("--column", o.column, {"open", "closed"}, "ends of the column")
      .flag("--no-inner-walls", no_inner,
            "periodic DEM x instead of the inner walls d/4 inside the cyclic faces")
      .real("--height-diameters", o.height, "column height / d", 6.0, 1000.0)
      .real("--wall-offset", o.wall_offset, "single: centre 1.1 .. radii from the wall (0: centre plane)",
            0.0, 100.0)
      .integer("--seed", o.seed, "seed of the random seeding", 0, 1000000)
      .real("--t-end", o.t_end, "simulated time [s]", 0.0, 10.0)
      .integer("--cells-per-diameter", o.cells_per_d, "cells per particle diameter", 2, 64)
      .flag("--no-plot", no_plot, "skip the PNG")
      .text("--out", out_dir, "output directory");
  args.parse(argc, argv);
  o.inner_walls = !no_inner;
  const std::filesystem::path out = out_dir;
  std::filesystem::create_directories(out);
  const int rc = simulate(o, out);
  if (!no_plot) io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", out);
  return rc;
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
