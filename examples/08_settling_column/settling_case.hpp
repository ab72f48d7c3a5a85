#pragma once
// One settling-column run of example 08 (dissertation chapter 4): the case description, its
// result, and run_case(), which builds geometry::SettlingColumn and the resolved solver, seeds
// the particles, runs and averages. Shared by the one-run mode and the figure sweeps.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "proppant/correlations/hindered_settling.hpp"
#include "proppant/correlations/liu_settling.hpp"
#include "proppant/correlations/settling.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/geometry/settling_column.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/solver.hpp"

namespace example08 {
using namespace proppant;

using Solver = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, coupling::DirectForcing<>,
                              geometry::SettlingColumn>;

/// One run. Defaults: the Figure 4.3 case (d/W 0.8, c 0.15, d 0.4 mm, rho_p 2650, water, open).
struct Case {
  bool single = false;               ///< one particle (4.2.2) instead of a seeded suspension
  double d_over_w = 0.8;             ///< d/W [-]
  double c = 0.15;                   ///< target concentration of the initial region [-]
  double d = 4e-4;                   ///< particle diameter [m]
  double rho_p = 2650.0;             ///< particle density [kg/m^3]
  double mu = 1e-3;                  ///< viscosity [Pa s]
  bool closed = false;               ///< closed column (walls at top and bottom) instead of open ends
  bool inner_walls = true;           ///< DEM walls d/4 inside the cyclic faces (4.2.1)
  double wall_offset = 0.0;          ///< single: centre this many radii from the wall y = 0 (0: centre plane)
  double length = 5.0;               ///< L/d (4.6: 5)
  double height = 60.0;              ///< H/d (4.2.1: 60)
  int cells = 8;                     ///< cells per diameter
  double t_end = 0.1;                ///< simulated time [s]
  int seed = 1;                      ///< seeding seed
  double youngs_modulus = 5e6;       ///< particle E [Pa] (soft sand; the dissertation's quartz: 99 GPa)
  double poisson_ratio = 0.45;       ///< particle Poisson ratio [-] (quartz in the dissertation: 0.06)
  double lubrication_min_gap = 0.0;  ///< lubrication clamp h_min / a; 0: the solver's default (1e-3)
  std::string trace;                 ///< per-step diagnostics CSV (not part of the case key)
};

/// What a run measured (velocities in m/s, positive downwards).
struct Result {
  double c_real = 0, particles = 0, settling_velocity = 0, force_coefficient = 0, force_coefficient_bird = 0,
         fluid_w = 0, re_p = 0, steps = 0, cpu_s = 0, wall_s = 0, u_stokes = 0, u_bird = 0, u_liu = 0,
         u_rz = 0, u_faxen = 0;
};

/// The columns a case contributes to a figure's CSV (case, then result; closed and single 0/1).
inline std::vector<std::string> case_columns() {
  return {"single",
          "d_over_w",
          "c_target",
          "d",
          "rho_p",
          "mu",
          "closed",
          "inner",
          "wall_offset",
          "length_d",
          "height_d",
          "cells",
          "t_end",
          "seed",
          "c",
          "particles",
          "settling_velocity",
          "force_coefficient",
          "force_coefficient_bird",
          "fluid_w_particle_region",
          "re_p",
          "steps",
          "cpu_s",
          "wall_s",
          "u_stokes",
          "u_bird",
          "u_liu_5_1",
          "u_richardson_zaki",
          "u_faxen_centre",
          "youngs_modulus",
          "poisson_ratio"};
}
inline std::vector<double> case_row(const Case& k, const Result& r) {
  return {k.single ? 1.0 : 0.0,
          k.d_over_w,
          k.c,
          k.d,
          k.rho_p,
          k.mu,
          k.closed ? 1.0 : 0.0,
          k.inner_walls ? 1.0 : 0.0,
          k.wall_offset,
          k.length,
          k.height,
          static_cast<double>(k.cells),
          k.t_end,
          static_cast<double>(k.seed),
          r.c_real,
          r.particles,
          r.settling_velocity,
          r.force_coefficient,
          r.force_coefficient_bird,
          r.fluid_w,
          r.re_p,
          r.steps,
          r.cpu_s,
          r.wall_s,
          r.u_stokes,
          r.u_bird,
          r.u_liu,
          r.u_rz,
          r.u_faxen,
          k.youngs_modulus,
          k.poisson_ratio};
}

/// Shortest round-trip decimal.
inline std::string num(double x) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, end.ptr);
}

/// A file-name key naming every parameter of the case (the result cache of the sweeps).
inline std::string case_key(const Case& k) {
  std::string s = k.single ? "single" : "multi";
  for (double v : {k.d_over_w, k.c, k.d, k.rho_p, k.mu, k.wall_offset, k.length, k.height,
                   static_cast<double>(k.cells), k.t_end, static_cast<double>(k.seed)}) {
    s += '_';
    s += num(v);
  }
  s += k.closed ? "_closed" : "_open";
  s += k.inner_walls ? "_inner" : "_periodic";
  if (k.youngs_modulus != Case{}.youngs_modulus || k.poisson_ratio != Case{}.poisson_ratio)
    s += "_E" + num(k.youngs_modulus) + "_nu" + num(k.poisson_ratio);  // the default keeps older keys
  // The lubrication clamp, and "held": the solver's exactly integrated held force (results cached
  // with the explicit held force, keys "_lubstable" / "_lubmin<F>", do not match).
  s += "_lubmin" +
       num(k.lubrication_min_gap > 0.0 ? k.lubrication_min_gap
                                       : Solver::Params{}.lubrication.min_gap_fraction) +
       "_held";
  return s;
}

/// Run one case; writes its transient (t, mean settling velocity, top-face fluid w, count) to
/// `transient` when not empty. The settling velocity is the particle mean of -u_z averaged over
/// t >= 0.6 t_end (steady from ~0.06 s of 0.1 s, 4.2.3); fluid_w is (4.9) over the same window.
inline Result run_case(const Case& o, const std::filesystem::path& transient = {}) {
  geometry::SettlingColumnParams gp;
  gp.particle_diameter = o.d;
  gp.diameter_over_width = o.d_over_w;
  gp.concentration = o.single ? 0.0 : o.c;
  gp.viscosity = o.mu;
  gp.length_diameters = o.length;
  gp.height_diameters = o.height;
  gp.region_height_diameters = o.height / 3.0;  // 4.2.1: 20d of 60d (ending 1d below the top)
  gp.cells_per_diameter = o.cells;
  gp.ends = o.closed ? geometry::ColumnEnds::closed : geometry::ColumnEnds::open;
  gp.inner_walls = o.inner_walls;
  const geometry::SettlingColumn col(gp);
  const double d = gp.particle_diameter, r = 0.5 * d;

  Solver::Params p;
  p.flow.density = gp.fluid_density;
  dem::Material m;
  m.density = o.rho_p;
  m.youngs_modulus = o.youngs_modulus;
  m.poisson_ratio = o.poisson_ratio;
  correlations::ParticleInFluid pf;
  pf.particle_diameter = d;
  pf.particle_density = o.rho_p;
  pf.fluid_density = gp.fluid_density;
  pf.fluid_viscosity = o.mu;
  Result res;
  res.u_stokes = correlations::stokes_settling_velocity(pf);
  res.u_bird = correlations::terminal_velocity(pf).velocity;
  // A quarter cell per step at the unbounded terminal velocity; tau_p / 10 (the held force).
  const double h = col.grid().spacing(0), tau_p = o.rho_p * d * d / (18.0 * o.mu);
  p.flow.max_time_step = std::min(0.25 * h / res.u_bird, 0.1 * tau_p);
  p.dem.time_step = 0.8 * 0.2 * dem::rayleigh_time(r, m.density, m.shear_modulus(), m.poisson_ratio);
  p.dem.gravity = col.gravity();
  // The solver holds the exactly integrated lubrication damper over the DEM sub-steps
  // (Lubrication::held_*_force: stable at any c dt / m), so its default clamp h_min = 1e-3 a
  // needs no stability rule here (docs/studies.md, chapter 4, "Found on the way").
  if (o.lubrication_min_gap > 0.0) p.lubrication.min_gap_fraction = o.lubrication_min_gap;
  Solver s(col, rheology::Newtonian({o.mu}), {m}, p);

  auto sp = col.seeding();
  // c 0.25 at d/W 0.5 between the inner walls is close to where random sequential addition jams
  // in so thin a region (85 of 86 placed with 10^4 draws): allow more draws.
  sp.max_attempts_per_particle = 1000000;
  if (o.single) {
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
  res.particles = static_cast<double>(n0);
  res.c_real = o.single ? 0.0 : static_cast<double>(n0) * (4.0 / 3.0 * pi * r * r * r) / region.prod();

  std::unique_ptr<io::CsvWriter> tr;
  if (!transient.empty())
    tr = std::make_unique<io::CsvWriter>(transient,
                                         std::vector<std::string>{"t", "settling_velocity", "fluid_w_top",
                                                                  "fluid_w_particle_region", "particles"});
  const auto n = col.grid().cells();
  double sum = 0.0, sum_w = 0.0, weight = 0.0, last_t = 0.0;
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
    const double w_region = w / (1.0 - res.c_real);  // (4.9)
    if (tr) tr->row({t, v, w, w_region, static_cast<double>(P.velocity.size())});
    if (t >= 0.6 * o.t_end && !P.velocity.empty()) {
      sum += v * (t - last_t);
      sum_w += w_region * (t - last_t);
      weight += t - last_t;
    }
    last_t = t;
  };
  // Per-step diagnostics (--trace): the flow's Courant number and where its largest face
  // velocity is, the fastest particle, the smallest gaps, and c dt / m of the lubrication force
  // held over the step (c from the positions at its start).
  std::unique_ptr<io::CsvWriter> trace;
  if (!o.trace.empty())
    trace = std::make_unique<io::CsvWriter>(
        o.trace,
        std::vector<std::string>{"t", "dt", "substeps", "courant", "u_max", "u_comp", "u_i", "u_j", "u_k",
                                 "vp_max", "vp_index", "vp_x", "vp_y", "vp_z", "vp_wall_gap_over_a",
                                 "min_wall_gap_over_a", "min_pair_gap_over_a", "lub_cdt_over_m"});
  const auto walls = col.walls();
  double lub_rate = 0.0, trace_t = 0.0;  // max c / m at the previous call
  auto tracer = [&](const Solver& q, double t) {
    if (!trace) return;
    const auto& P = q.particles();
    const double dt = t - trace_t;
    trace_t = t;
    double courant = 0.0, umax = 0.0;
    Index ui[4] = {0, 0, 0, 0};
    for (int c = 0; c < 3; ++c) {
      const auto& f = q.flow().velocity(c);
      double um = 0.0;
      for (Index k = 0; k < f.nz(); ++k)
        for (Index j = 0; j < f.ny(); ++j)
          for (Index i = 0; i < f.nx(); ++i) {
            const double a = std::abs(f(i, j, k));
            um = std::max(um, a);
            if (a > umax) {
              umax = a;
              ui[0] = c, ui[1] = i, ui[2] = j, ui[3] = k;
            }
          }
      courant += um * dt / q.geometry().grid().spacing(c);
    }
    const std::size_t np = P.position.size();
    double vp = -1.0, min_wall = 1e300, min_pair = 1e300, rate = 0.0, vp_gap = 0.0;
    std::size_t iv = 0;
    for (std::size_t i = 0; i < np; ++i) {
      const double a = P.radius[i], mass = o.rho_p * 4.0 / 3.0 * pi * a * a * a;
      double gw = 1e300;
      for (const auto& w : walls) {
        const dem::WallTouch tw = std::visit([&](const auto& x) { return x.closest(P.position[i]); }, w);
        const double g = tw.distance - a;
        gw = std::min(gw, g);
        rate = std::max(rate, q.lubrication().wall_coefficient(o.mu, a, g) / mass);
      }
      min_wall = std::min(min_wall, gw / a);
      if (P.velocity[i].norm() > vp) vp = P.velocity[i].norm(), iv = i, vp_gap = gw / a;
      for (std::size_t j = i + 1; j < np; ++j) {
        const double g = (P.position[j] - P.position[i]).norm() - a - P.radius[j];
        min_pair = std::min(min_pair, g / a);
        rate = std::max(rate, q.lubrication().pair_coefficient(o.mu, a, P.radius[j], g) / (0.5 * mass));
      }
    }
    const Vec3 x = np > 0 ? P.position[iv] : Vec3::Zero();
    trace->row({t, dt, static_cast<double>(q.last_plan().substeps), courant, umax, static_cast<double>(ui[0]),
                static_cast<double>(ui[1]), static_cast<double>(ui[2]), static_cast<double>(ui[3]), vp,
                static_cast<double>(iv), x.x(), x.y(), x.z(), vp_gap, min_wall, min_pair, lub_rate * dt});
    lub_rate = rate;
  };
  auto obs = std::tuple{record, tracer, solver::Progress(o.t_end)};
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  s.run(o.t_end, obs);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  res.steps = static_cast<double>(s.steps());
  res.settling_velocity = weight > 0.0 ? sum / weight : 0.0;
  res.fluid_w = weight > 0.0 ? sum_w / weight : 0.0;
  res.force_coefficient = res.settling_velocity > 0.0 ? res.u_stokes / res.settling_velocity : 0.0;
  res.force_coefficient_bird = res.settling_velocity > 0.0 ? res.u_bird / res.settling_velocity : 0.0;
  res.re_p = gp.fluid_density * res.settling_velocity * d / o.mu;
  res.u_liu = correlations::liu_settling_velocity(pf, res.c_real, col.width());
  res.u_rz = correlations::hindered_settling_velocity(pf, res.c_real);
  res.u_faxen = o.d_over_w <= 0.5 ? correlations::slot_centre_stokes_velocity(pf, col.width()) : 0.0;
  return res;
}

}  // namespace example08
