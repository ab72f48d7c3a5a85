// 07_slot_transport: resolved CFD-DEM particle transport in a periodic slot (dissertation
// chapter 3; the start of issue 12's study).
//
// The slot (geometry::Slot): walls at y = 0, W; periodic z of height 6d; periodic x of length
// 9d held at the modified mean velocity U = <u_f>(1 - c) by the flow-rate controller (no inlet,
// no recirculation step: none of Appendix B's artefact), U from the slot Reynolds number (3.5).
// Water (mu 1e-3 Pa s, rho_f 1000 kg/m^3), quartz-like particles (d 0.4 mm, rho_p 2650 kg/m^3,
// E 5 MPa: dem::Material's defaults), no gravity (chapter 3). The fluid starts as the slot
// profile (3.6) and the particles at U (3.6.1). Coupling: DirectForcing (regularised-delta
// direct forcing, the validated scheme; docs/coupling.md).
//   --case multi  (default) particles seeded at random to c (6.2.3, seed --seed) and run to
//                 --t-end; <u_p> = the particle mean of u_x averaged over the second half of the
//                 run. Writes h_table.csv (one row: d_over_w,c,seed,up_over_uf,up_over_uf_modified
//                 with <u_f> = U / (1 - c) and the modified velocity U = <u_f>(1 - c), c the
//                 realised concentration N V_p / V), transient.csv (t, mean u_p/U, spread),
//                 particles.csv (final y/W, u_p/U per particle: Figure 3.8) and
//                 run_summary.csv (the closed-form h (5.2) and slot model (3.17) beside it).
//   --case single one particle on the centre plane: its velocity transient (Figure 3.2) and
//                 its steady u_p / u_max against Faxen's small-sphere limit
//                 1 - (d/W)^2 / 3 (a free sphere in the parabola, walls neglected: the bound
//                 that Staben et al.'s wall-corrected values fall below). Writes single.csv
//                 and single_table.csv.
// and transport.png.
//
// Usage: example_07_slot_transport [--case multi|single] [--d-over-w X (0.1)] [--c Y (0.15)]
//        [--seed S (1)] [--t-end T (0.1 s)] [--re-s R (1000)] [--cells-per-diameter N (8)]
//        [--no-plot] --out DIR
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

#include "proppant/correlations/slip.hpp"
#include "proppant/correlations/slot_model.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/geometry/slot.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/plot.hpp"
#include "proppant/solver.hpp"

#include "run_guarded.hpp"

using namespace proppant;

namespace {
using Solver =
    ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, coupling::DirectForcing<>, geometry::Slot>;

struct Options {
  std::string which = "multi";
  double d_over_w = 0.1, c = 0.15, t_end = 0.1, re_s = 1000.0;
  int seed = 1, cells_per_d = 8;
  bool plot = true;
};

Solver make_solver(const geometry::Slot& slot) {
  Solver::Params p;
  p.flow.density = slot.params().fluid_density;
  p.flow.max_time_step = 1e-3;  // the Courant number (0.5) limits the step below this
  const dem::Material m;        // 2650 kg/m^3, E 5 MPa
  const double r = 0.5 * slot.params().particle_diameter;
  // 0.8 x the DEM's own limit 0.2 min(Rayleigh, Hertz) (the Rayleigh time is the smaller here).
  p.dem.time_step = 0.8 * 0.2 * dem::rayleigh_time(r, m.density, m.shear_modulus(), m.poisson_ratio);
  p.dem.gravity = slot.gravity();
  Solver s(slot, rheology::Newtonian({slot.params().consistency}), {m}, p);
  s.flow().set_velocity(
      [&](const Vec3& x) { return Vec3(slot.profile(x.y() - slot.params().origin.y()), 0, 0); });
  return s;
}

int run_multi(const Options& o, const std::filesystem::path& out) {
  geometry::SlotParams gp;
  gp.diameter_over_width = o.d_over_w;
  gp.concentration = o.c;
  gp.slot_reynolds = o.re_s;
  gp.cells_per_diameter = o.cells_per_d;
  const geometry::Slot slot(gp);
  Solver s = make_solver(slot);
  Rng rng(static_cast<std::uint64_t>(o.seed));
  const auto centres = dem::seed_random(slot.seeding(), rng);
  const double r = 0.5 * gp.particle_diameter, U = slot.modified_velocity();
  for (const Vec3& x : centres) {
    dem::ParticleSpec ps;
    ps.position = x;
    ps.radius = r;
    ps.velocity = Vec3(U, 0.0, 0.0);
    s.add_particle(ps);
  }
  const double vp = 4.0 / 3.0 * pi * r * r * r;
  const double c_real = static_cast<double>(centres.size()) * vp / slot.lengths().prod();

  io::CsvWriter tr(out / "transient.csv", {"t", "up_over_u_modified", "spread"});
  double sum = 0.0, weight = 0.0, last_t = 0.0;
  auto record = [&](const Solver& q, double t) {
    const auto& P = q.particles();
    double m = 0.0, m2 = 0.0;
    for (const auto& v : P.velocity) {
      m += v.x();
      m2 += v.x() * v.x();
    }
    const double n = static_cast<double>(P.velocity.size());
    m /= n;
    const double spread = std::sqrt(std::max(0.0, m2 / n - m * m));
    tr.row({t, m / U, spread / U});
    if (t >= 0.5 * o.t_end) {  // second half: time average weighted by the step
      sum += m * (t - last_t);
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
  const double up = weight > 0.0 ? sum / weight : 0.0;
  const double uf = U / (1.0 - c_real);
  {
    io::CsvWriter h(out / "h_table.csv", {"d_over_w", "c", "seed", "up_over_uf", "up_over_uf_modified"});
    h.row({o.d_over_w, c_real, static_cast<double>(o.seed), up / uf, up / U});
  }
  {
    io::CsvWriter pc(out / "particles.csv", {"y_over_w", "up_over_u_modified"});
    for (std::size_t i = 0; i < s.particles().position.size(); ++i)
      pc.row({s.particles().position[i].y() / slot.width(), s.particles().velocity[i].x() / U});
  }
  const double h52 = correlations::slip_ratio(c_real, o.d_over_w);
  const double model = correlations::slot_model_closed_form::uniform(c_real, o.d_over_w);
  {
    io::CsvWriter sm(out / "run_summary.csv",
                     {"d_over_w", "c_nominal", "c", "particles", "re_s", "cells_per_diameter", "t_end",
                      "steps", "up_over_uf", "h_5_2", "slot_model_3_17", "wall_s", "cpu_s"});
    sm.row({o.d_over_w, o.c, c_real, static_cast<double>(centres.size()), o.re_s,
            static_cast<double>(o.cells_per_d), s.time(), static_cast<double>(s.steps()), up / uf, h52, model,
            wall, cpu});
  }
  const auto n = slot.grid().cells();
  std::cout << Solver::name() << ": d/W " << o.d_over_w << ", c " << c_real << " (" << centres.size()
            << " particles), Re_s " << o.re_s << ", grid " << n[0] << " x " << n[1] << " x " << n[2] << ", "
            << s.steps() << " steps to t = " << s.time() << " s in " << wall << " s wall, " << cpu
            << " s CPU\n"
            << "<u_p>/<u_f> = " << up / uf << " (h (5.2) " << h52 << ", slot model (3.17) uniform " << model
            << "); <u_p>/(<u_f>(1-c)) = " << up / U << "\n";
  return 0;
}

int run_single(const Options& o, const std::filesystem::path& out) {
  geometry::SlotParams gp;
  gp.diameter_over_width = o.d_over_w;
  gp.concentration = 0.0;
  gp.slot_reynolds = o.re_s;
  gp.cells_per_diameter = o.cells_per_d;
  const geometry::Slot slot(gp);
  Solver s = make_solver(slot);
  const double U = slot.modified_velocity(), umax = slot.max_velocity();
  dem::ParticleSpec ps;
  ps.position = Vec3(gp.particle_diameter, 0.5 * slot.width(), 0.5 * slot.lengths().z());
  ps.radius = 0.5 * gp.particle_diameter;
  ps.velocity = Vec3(U, 0.0, 0.0);
  s.add_particle(ps);
  io::CsvWriter tr(out / "single.csv", {"t", "up_over_u_modified", "y_over_w"});
  double sum = 0.0, weight = 0.0, last_t = 0.0;
  auto record = [&](const Solver& q, double t) {
    const double v = q.particles().velocity[0].x();
    tr.row({t, v / U, q.particles().position[0].y() / slot.width()});
    if (t >= 0.5 * o.t_end) {
      sum += v * (t - last_t);
      weight += t - last_t;
    }
    last_t = t;
  };
  auto obs = std::tuple{record, solver::Progress(o.t_end)};
  s.run(o.t_end, obs);
  const double up = weight > 0.0 ? sum / weight : 0.0;
  const double faxen = 1.0 - o.d_over_w * o.d_over_w / 3.0;
  {
    io::CsvWriter t(out / "single_table.csv",
                    {"d_over_w", "re_s", "up_over_uf_modified", "up_over_umax", "faxen_up_over_umax"});
    t.row({o.d_over_w, o.re_s, up / U, up / umax, faxen});
  }
  std::cout << Solver::name() << ": single particle on the centre plane, d/W " << o.d_over_w << ", Re_s "
            << o.re_s << ": u_p/u_max = " << up / umax << " (Faxen small-sphere limit " << faxen
            << "), u_p/U = " << up / U << ", " << s.steps() << " steps\n";
  return 0;
}

int run(int argc, char** argv) {
  Options o;
  std::string out_dir = ".";
  bool no_plot = false;
  proppant::examples::Args args("example_07_slot_transport",
                                "resolved CFD-DEM particle transport in a periodic slot (chapter 3)");
  args.choice("--case", o.which, {"multi", "single"},
              "multi-particle run or single particle on the centre plane")
      .real("--d-over-w", o.d_over_w, "particle diameter / slot width", 0.01, 0.95)
      .real("--c", o.c, "volume concentration", 0.0, 0.38)
      .integer("--seed", o.seed, "seed of the random seeding", 0, 1000000)
      .real("--t-end", o.t_end, "simulated time [s]", 0.0, 10.0)
      .real("--re-s", o.re_s, "slot Reynolds number (3.5)", 0.0, 1e5)
      .integer("--cells-per-diameter", o.cells_per_d, "cells per particle diameter", 2, 64)
      .flag("--no-plot", no_plot, "skip the PNG")
      .text("--out", out_dir, "output directory");
  args.parse(argc, argv);
  const std::filesystem::path out = out_dir;
  std::filesystem::create_directories(out);
  const int rc = o.which == "single" ? run_single(o, out) : run_multi(o, out);
  if (!no_plot) io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", out);
  return rc;
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
