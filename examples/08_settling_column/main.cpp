// 08_settling_column: resolved CFD-DEM settling between close slot walls (dissertation
// chapter 4, issue 12).
//
// The column (geometry::SettlingColumn): walls at y = 0, W; cyclic x of length 5d (4.6) with
// DEM walls d/4 inside the cyclic faces (4.2.1; --no-inner-walls makes the DEM periodic
// instead); height 60d (--height-diameters); open ends p = 0 (4.8) or a closed column
// (--column closed). Water-like fluid (rho_f 1000 kg/m^3, mu from --mu), particles d 0.4 mm,
// rho_p 2650 kg/m^3 (4.3.1), E 5 MPa, nu 0.45 (--youngs-modulus, --poisson-ratio: the
// dissertation's quartz is 99 GPa, 0.06; the DEM step follows E). Fluid at rest initially.
// Coupling: DirectForcing, with the solver's lubrication correction (held over the DEM sub-steps
// as the exactly integrated damper, stable at any c dt / m) and its clamp h_min = 1e-3 a
// (--lubrication-min-gap F sets h_min / a by hand). --trace FILE (one run) writes per step the
// Courant number, the largest face velocity and its face, the fastest particle, the smallest
// gaps and c dt / m of the held lubrication force.
//
// One run (no --figure/--all/--quick):
//   --case multi  (default) particles seeded at random to c in the initial region (the top
//                 third of the column, 4.5d long between the inner walls) and released at
//                 rest; the settling velocity is the particle mean of -u_z averaged over
//                 t >= 0.6 t_end. Writes settling_table.csv (one row:
//                 d_over_w,c,d,rho_p,mu,column,settling_velocity,force_coefficient; column
//                 is open or closed; c is the realised concentration of the initial region),
//                 transient.csv and run_summary.csv (Liu (5.1), Richardson-Zaki (4.5) beside it).
//   --case single one particle at the centre plane (or --wall-offset radii from a wall),
//                 released at rest at the middle of the initial region: its terminal velocity
//                 and F_t = u_Stokes / u (4.3), against Faxen's two-wall series at the centre.
// The figures (cases run by io::run_sweep in --processes worker processes; each case's result
// is kept in DIR/cases/ and read back instead of rerun, --fresh reruns):
//   --figure 4.2  single particle, mu 0.1, d/W 0.5 0.67 0.8, centre and 1.1 radii from a wall,
//                 cyclic x of 5d (the dissertation's) and 15d
//   --figure 4.3  the transient of d/W 0.8, c 0.15 (open and closed column)
//   --figure 4.4  settling velocity vs d/W and c (c 0.05 0.15 0.25), open and closed column;
//                 4.5 (fluid velocity in the particle region vs c) from the same runs
//   --figure 4.6  d 0.4 0.55 0.7 mm (4.7: F_t from Stokes of the same runs)
//   --figure 4.8  rho_p 2650 3125 3600 kg/m^3
//   --figure 4.9  mu 0.8 1.0 1.2 mPa s
//   --all         all of them; --quick a tiny 4.2 + 4.3 for ctest
// Each figure writes fig4_N.csv (one row per run) and fig4_N.png; every invocation writes
// settling_table.csv (d_over_w,c,d,rho_p,mu,column,settling_velocity,force_coefficient, one row
// per multi-particle run) and timing.csv (CPU seconds per figure).
//
// Usage: example_08_settling_column [--case multi|single] [--d-over-w X (0.8)] [--c Y (0.15)]
//        [--mu MU (1e-3)] [--rho-p RHO (2650)] [--d D (4e-4)] [--column open|closed]
//        [--no-inner-walls] [--length-diameters L (5)] [--height-diameters H (60)]
//        [--wall-offset R] [--youngs-modulus E (5e6)] [--poisson-ratio NU (0.45)] [--seed S (1)]
//        [--t-end T (0.1 s)] [--cells-per-diameter N (8)] [--lubrication-min-gap F] [--trace FILE]
//        [--figure 4.2|4.3|4.4|4.6|4.8|4.9 | --all | --quick] [--processes K (2)] [--fresh]
//        [--cached-only]
//        [--no-plot] --out DIR
#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "proppant/io/plot.hpp"
#include "proppant/io/sweep.hpp"
#include "run_guarded.hpp"
#include "settling_case.hpp"

using namespace proppant;
using example08::Case;
using example08::num;
using example08::Result;

namespace {
namespace fs = std::filesystem;

/// d/W of the figure sweeps 4.4-4.9 (three of the dissertation's 0.5 ... 0.95: the shared machine's budget).
const std::vector<double> sweep_d_over_w{0.5, 0.8, 0.95};

/// The cases of one figure.
std::vector<Case> figure_cases(const std::string& fig, bool quick) {
  std::vector<Case> v;
  if (quick) {  // ctest: seconds
    Case k;
    k.single = true;
    k.d_over_w = 0.8;
    k.mu = 0.1;
    k.cells = 4;
    k.height = 12.0;
    k.t_end = 0.002;
    if (fig == "4.2") return {k};
    k.single = false;
    k.mu = 1e-3;
    k.c = 0.15;
    k.t_end = 0.004;
    Case c = k;
    c.closed = true;
    return {k, c};
  }
  if (fig == "4.2") {
    // L = 5d as the dissertation (4.6) and 15d: the periodic images along x add ~8 % to F_t at
    // 5d (docs/studies.md), which the dissertation also saw ("a larger domain size in x reduced
    // the difference").
    for (const double length : {5.0, 15.0})
      for (const double dw : {0.5, 0.67, 0.8})
        for (const double off : {0.0, 1.1}) {
          Case k;
          k.length = length;
          k.single = true;
          k.d_over_w = dw;
          k.mu = 0.1;  // 4.2.2: Re_p << 1
          k.wall_offset = off;
          k.height = 20.0;
          k.t_end = 0.003;
          v.push_back(k);
        }
  } else if (fig == "4.3") {
    Case k;  // the defaults: d/W 0.8, c 0.15
    v.push_back(k);
    k.closed = true;
    v.push_back(k);
  } else if (fig == "4.4") {
    for (const bool closed : {false, true})
      for (const double c : {0.05, 0.15, 0.25})
        for (const double dw : sweep_d_over_w) {
          Case k;
          k.d_over_w = dw;
          k.c = c;
          k.closed = closed;
          v.push_back(k);
        }
  } else {
    const std::vector<double> values = fig == "4.6"   ? std::vector<double>{4e-4, 5.5e-4, 7e-4}
                                       : fig == "4.8" ? std::vector<double>{2650.0, 3125.0, 3600.0}
                                                      : std::vector<double>{0.8e-3, 1e-3, 1.2e-3};
    for (const double x : values)
      for (const double dw : sweep_d_over_w) {
        Case k;
        k.d_over_w = dw;
        (fig == "4.6" ? k.d : fig == "4.8" ? k.rho_p : k.mu) = x;
        v.push_back(k);
      }
  }
  return v;
}

/// Read a one-row cached result (the case_columns() CSV) into its values.
bool read_cached(const fs::path& file, std::vector<double>& row) {
  std::ifstream in(file);
  std::string header, line;
  if (!std::getline(in, header) || !std::getline(in, line)) return false;
  row.clear();
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
  const std::size_t n = example08::case_columns().size();
  if (row.size() + 2 == n) {  // a result cached before E and nu were columns: the defaults
    row.push_back(Case{}.youngs_modulus);
    row.push_back(Case{}.poisson_ratio);
  }
  return row.size() == n;
}

struct FigureRun {
  std::string figure;
  double cpu_s = 0.0;   // summed over the cases run now
  double wall_s = 0.0;  // of the sweep
  int cases = 0, ran = 0;
};

/// Run one figure's cases through io::run_sweep; writes fig4_N.csv and returns the timing.
FigureRun run_figure(const std::string& fig, bool quick, bool fresh, bool cached_only, int processes,
                     const std::vector<std::string>& argv, const fs::path& out,
                     std::vector<std::vector<double>>& table) {
  const std::vector<Case> cases = figure_cases(fig, quick);
  const fs::path cache = out / "cases";
  if (!io::in_sweep_worker()) fs::create_directories(cache);
  io::SweepSpec spec;
  spec.columns = example08::case_columns();
  spec.columns.push_back("cached");
  spec.cases = cases.size();
  io::SweepOptions opt;
  opt.processes = cached_only ? 1 : std::min<int>(processes, static_cast<int>(cases.size()));
  opt.argv = argv;
  const auto t0 = std::chrono::steady_clock::now();
  const io::SweepReport rep = io::run_sweep(
      spec,
      [&](const io::SweepCase& sc) -> io::SweepRows {
        const Case& k = cases[sc.index];
        const std::string key = example08::case_key(k);
        std::vector<double> row;
        if (!fresh && read_cached(cache / (key + ".csv"), row)) {
          row.push_back(1.0);
          return {row};
        }
        if (cached_only) return {};  // not run yet: no row
        const Result r = example08::run_case(k, cache / (key + "_transient.csv"));
        row = example08::case_row(k, r);
        {
          io::CsvWriter w(cache / (key + ".csv"), example08::case_columns());
          w.row(row);
        }
        std::cout << "figure " << fig << ": " << key << ": " << r.settling_velocity << " m/s, F_t "
                  << r.force_coefficient << ", " << r.cpu_s << " s CPU\n";
        row.push_back(0.0);
        return {row};
      },
      opt);
  FigureRun fr;
  fr.figure = fig;
  fr.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fr.cases = static_cast<int>(cases.size());
  std::string name = "fig";
  name += fig;
  std::replace(name.begin(), name.end(), '.', '_');
  rep.write(out / (name + ".csv"), std::cerr);
  if (fig == "4.3" && !io::in_sweep_worker()) {  // the transients of its runs in one file
    std::ofstream t(out / "fig4_3_transient.csv");
    t << "closed,t,settling_velocity,fluid_w_top,fluid_w_particle_region,particles\n";
    for (const Case& k : cases) {
      std::ifstream in(cache / (example08::case_key(k) + "_transient.csv"));
      std::string row;
      std::getline(in, row);
      while (std::getline(in, row)) t << (k.closed ? 1 : 0) << ',' << row << '\n';
    }
  }
  // Gather the rows back (CPU of the cases run now, the summary table).
  std::stringstream ss(rep.csv());
  std::string line;
  std::getline(ss, line);
  const auto cols = spec.columns;
  auto at = [&](const std::vector<double>& r, const std::string& c) {
    return r[static_cast<std::size_t>(std::find(cols.begin(), cols.end(), c) - cols.begin())];
  };
  int rows = 0;
  while (std::getline(ss, line)) {
    ++rows;
    std::vector<double> r;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) r.push_back(std::stod(cell));
    if (at(r, "cached") == 0.0) {
      fr.cpu_s += at(r, "cpu_s");
      ++fr.ran;
    }
    if (at(r, "single") == 0.0)
      table.push_back({at(r, "d_over_w"), at(r, "c"), at(r, "d"), at(r, "rho_p"), at(r, "mu"),
                       at(r, "closed"), at(r, "settling_velocity"), at(r, "force_coefficient")});
  }
  if (rep.exit_status() != 0)
    throw InstabilityError("example_08: figure " + fig + ": a case failed (see above)");
  return fr;
}

void write_table(const fs::path& out, std::vector<std::vector<double>> rows) {
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  std::ofstream t(out / "settling_table.csv");
  t << "d_over_w,c,d,rho_p,mu,column,settling_velocity,force_coefficient\n";
  for (const auto& r : rows)
    t << num(r[0]) << ',' << num(r[1]) << ',' << num(r[2]) << ',' << num(r[3]) << ',' << num(r[4]) << ','
      << (r[5] != 0.0 ? "closed" : "open") << ',' << num(r[6]) << ',' << num(r[7]) << '\n';
  if (!t) throw IoError("example_08: cannot write " + (out / "settling_table.csv").string());
}

int one_run(const Case& k, const fs::path& out) {
  const Result r = example08::run_case(k, out / "transient.csv");
  write_table(out, {{k.d_over_w, r.c_real, k.d, k.rho_p, k.mu, k.closed ? 1.0 : 0.0, r.settling_velocity,
                     r.force_coefficient}});
  {
    io::CsvWriter t(out / "run_summary.csv", example08::case_columns());
    t.row(example08::case_row(k, r));
  }
  std::cout << example08::Solver::name() << ": " << (k.single ? "single particle" : "suspension") << ", "
            << (k.closed ? "closed" : "open") << " column"
            << (k.inner_walls ? " with inner walls" : ", periodic DEM x") << ", d/W " << k.d_over_w << ", c "
            << r.c_real << " (" << r.particles << " particles), " << r.steps << " steps to t = " << k.t_end
            << " s in " << r.wall_s << " s wall, " << r.cpu_s << " s CPU\nsettling velocity "
            << r.settling_velocity << " m/s (Re_p " << r.re_p << "), F_t " << r.force_coefficient
            << ", F_t,B " << r.force_coefficient_bird << ", fluid w (4.9) " << r.fluid_w << "; Stokes "
            << r.u_stokes << ", Bird (4.4) " << r.u_bird << ", Liu (5.1) " << r.u_liu
            << ", Richardson-Zaki (4.5) " << r.u_rz;
  if (r.u_faxen > 0.0) std::cout << ", Faxen centre " << r.u_faxen;
  std::cout << " m/s\n";
  return 0;
}

int run(int argc, char** argv) {
  Case k;
  std::string which = "multi", column = "open", out_dir = ".", figure;
  bool no_plot = false, no_inner = false, all = false, quick = false, fresh = false, cached_only = false;
  int processes = 2;
  proppant::examples::Args args("example_08_settling_column",
                                "resolved CFD-DEM settling between slot walls (chapter 4)");
  args.choice("--case", which, {"multi", "single"}, "suspension or single particle")
      .real("--d-over-w", k.d_over_w, "particle diameter / slot width", 0.05, 0.95)
      .real("--c", k.c, "volume concentration in the initial region", 0.0, 0.38)
      .real("--mu", k.mu, "fluid viscosity [Pa s]", 1e-5, 10.0)
      .real("--rho-p", k.rho_p, "particle density [kg/m^3]", 1001.0, 20000.0)
      .real("--d", k.d, "particle diameter [m]", 1e-5, 1e-2)
      .choice("--column", column, {"open", "closed"}, "ends of the column")
      .flag("--no-inner-walls", no_inner,
            "periodic DEM x instead of the inner walls d/4 inside the cyclic faces")
      .real("--length-diameters", k.length, "column length (cyclic x) / d", 1.0, 1000.0)
      .real("--height-diameters", k.height, "column height / d", 6.0, 1000.0)
      .real("--wall-offset", k.wall_offset, "single: centre 1.1 .. radii from the wall (0: centre plane)",
            0.0, 100.0)
      .real("--youngs-modulus", k.youngs_modulus,
            "particle Young's modulus [Pa] (the DEM step follows: 0.16 Rayleigh times)", 1e5, 1e12)
      .real("--poisson-ratio", k.poisson_ratio, "particle Poisson ratio [-]", 0.0, 0.49)
      .real("--lubrication-min-gap", k.lubrication_min_gap,
            "lubrication clamp h_min / a (0: the solver's default 1e-3)", 0.0, 0.5)
      .text("--trace", k.trace, "one run: per-step diagnostics CSV (Courant, fastest particle, gaps)")
      .integer("--seed", k.seed, "seed of the random seeding", 0, 1000000)
      .real("--t-end", k.t_end, "simulated time [s]", 0.0, 10.0)
      .integer("--cells-per-diameter", k.cells, "cells per particle diameter", 2, 64)
      .choice("--figure", figure, {"4.2", "4.3", "4.4", "4.5", "4.6", "4.7", "4.8", "4.9"},
              "one figure of chapter 4 (4.5 is run with 4.4, 4.7 with 4.6)")
      .flag("--all", all, "every figure 4.2-4.9")
      .flag("--quick", quick, "a tiny 4.2 and 4.3 (ctest)")
      .integer("--processes", processes, "worker processes of the figure sweeps", 1, 64)
      .flag("--fresh", fresh, "rerun the cases whose results are in DIR/cases")
      .flag("--cached-only", cached_only,
            "compose the figures from the cases in DIR/cases only (those not run yet are left out)")
      .flag("--no-plot", no_plot, "skip the PNG")
      .text("--out", out_dir, "output directory");
  args.parse(argc, argv);
  k.single = which == "single";
  k.closed = column == "closed";
  k.inner_walls = !no_inner;
  const fs::path out = out_dir;
  if (!io::in_sweep_worker()) fs::create_directories(out);
  const fs::path script = fs::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py";
  if (figure.empty() && !all && !quick) {
    const int rc = one_run(k, out);
    if (!no_plot) io::run_plot_script(script, out);
    return rc;
  }
  std::vector<std::string> figures;
  if (all)
    figures = {"4.2", "4.3", "4.4", "4.6", "4.8", "4.9"};
  else if (quick)
    figures = {"4.2", "4.3"};
  else
    figures = {figure == "4.5" ? "4.4" : figure == "4.7" ? "4.6" : figure};
  const std::vector<std::string> argv_v(argv, argv + argc);
  std::vector<std::vector<double>> table;
  std::vector<FigureRun> runs;
  for (const auto& f : figures)
    runs.push_back(run_figure(f, quick, fresh, cached_only, processes, argv_v, out, table));
  if (io::in_sweep_worker()) return 0;
  write_table(out, table);
  {
    io::CsvWriter t(out / "timing.csv", {"figure", "cases", "cases_run", "cpu_s", "wall_s"});
    double cpu = 0.0, wall = 0.0;
    for (const auto& r : runs) {
      t.row(
          {std::stod(r.figure), static_cast<double>(r.cases), static_cast<double>(r.ran), r.cpu_s, r.wall_s});
      cpu += r.cpu_s;
      wall += r.wall_s;
      std::cout << "figure " << r.figure << ": " << r.cases << " cases (" << r.ran << " run now), " << r.cpu_s
                << " s CPU in the cases, " << r.wall_s << " s wall\n";
    }
    std::cout << "total: " << cpu << " s CPU in the cases, " << wall << " s wall\n";
  }
  if (!no_plot) io::run_plot_script(fs::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot_figures.py", out);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
