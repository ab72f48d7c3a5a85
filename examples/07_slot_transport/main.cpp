// 07_slot_transport: resolved CFD-DEM particle transport in a periodic slot (dissertation
// chapter 3, issue 12).
//
// The slot (geometry::Slot): walls at y = 0, W; periodic z of height 6d; periodic x of length
// 9d held at the modified mean velocity U = <u_f>(1 - c) by the flow-rate controller (no inlet,
// no recirculation step: none of Appendix B's artefact), U from the slot Reynolds number (3.5).
// Water (mu 1e-3 Pa s, rho_f 1000 kg/m^3), quartz-like particles (d 0.4 mm, rho_p 2650 kg/m^3,
// E 5 MPa: dem::Material's defaults), no gravity (chapter 3). The fluid starts as the slot
// profile (3.6) and the particles at U (3.6.1). Coupling: DirectForcing. Runs: cases.hpp.
//
// One run (default):
//   --case multi    particles seeded at random to c (6.2.3, --seed); <u_p> = the particle mean of
//                   u_x averaged over the second half of the run. Writes h_table.csv
//                   (d_over_w,c,seed,up_over_uf,up_over_uf_modified; <u_f> = U / (1 - c), c the
//                   realised N V_p / V), transient.csv, particles.csv, run_summary.csv.
//   --case single   one particle on the centre plane against Faxen's free-sphere value
//                   1 - (d/W)^2 / 3 of u_max: single.csv, single_table.csv.
//   --case flagship the README's short case (d/W 0.25, c 0.15, 4 cells per d, 0.02 s): h against
//                   (5.2), flagship.csv (particles at the end) and flagship.png (coloured by u_x).
// Figures (figures.hpp; each a sweep over cases in --workers K processes, byte-identical CSV for
// any K): --figure 3.N (3.2 3.3 3.4 3.5 3.6 3.8 3.9 3.10 3.11 3.13 3.14 3.15) or --all writes
// figure_3_*.csv, h_table.csv (Figures 3.10/3.11), timings.csv and figure_3_*.png;
// --with-settling: flow and gravity together, combined.csv against h (5.2) + Liu (5.1).
// --quick: the ctest scale (3 cells per d, 0.002 s, two points per axis); --stride K: every K-th
// value of each parameter list (a coarser figure); --t-end / --cells-per-diameter override.
//
// Usage: example_07_slot_transport [--case multi|single|flagship] [--d-over-w X] [--c Y] [--seed S]
//        [--t-end T] [--re-s R] [--cells-per-diameter N] [--cfl C] [--figure 3.N | --all] [--with-settling]
//        [--workers K] [--quick] [--stride K] [--no-lubrication] [--no-plot] --out DIR
// run_summary.csv of a run also gives the largest particle speed over the run / U (the particle
// Courant limit of the coupling interval follows it).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cases.hpp"
#include "figures.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/plot.hpp"

#include "run_guarded.hpp"

using namespace proppant;
using namespace slot07;

namespace {

const std::filesystem::path source_dir = PROPPANT_EXAMPLE_SOURCE_DIR;

int run_one(const std::string& which, CaseSpec s, const std::filesystem::path& out) {
  if (which == "single") {
    s.kind = Kind::single;
    s.average_from = 0.75;
  }
  if (which == "flagship") {
    s.d_over_w = 0.25;
    s.c = 0.15;
    s.cells_per_d = 4;
    s.t_end = 0.02;
  }
  if (s.kind == Kind::multi) s.snapshots = {s.t_end};
  const CaseResult r = run_case(s);
  const double c = s.kind == Kind::single ? 0.0 : r.c_real;
  const double h52 = h_5_2(c, s.d_over_w), model = slot_model_3_17(c, s.d_over_w);
  if (s.kind == Kind::single) {
    io::CsvWriter tr(out / "single.csv", {"t", "up_over_u_modified"});
    for (const auto& [t, v] : r.transient) tr.row({t, v});
    io::CsvWriter t(out / "single_table.csv",
                    {"d_over_w", "re_s", "up_over_uf_modified", "up_over_umax", "faxen_up_over_umax"});
    t.row({s.d_over_w, s.re, r.up_over_u, r.up_over_umax, r.faxen});
    std::cout << "single particle on the centre plane, d/W " << s.d_over_w << ", Re_s " << s.re
              << ": u_p/u_max = " << r.up_over_umax << " (Faxen free-sphere value " << r.faxen
              << "), u_p/U = " << r.up_over_u << ", " << r.steps << " steps, " << r.cpu_s << " s CPU\n";
    return 0;
  }
  {
    io::CsvWriter h(out / "h_table.csv", {"d_over_w", "c", "seed", "up_over_uf", "up_over_uf_modified"});
    h.row({s.d_over_w, c, static_cast<double>(s.seed), r.up_over_uf, r.up_over_u});
    io::CsvWriter tr(out / "transient.csv", {"t", "up_over_u_modified"});
    for (const auto& [t, v] : r.transient) tr.row({t, v});
    io::CsvWriter pc(out / (which == "flagship" ? "flagship.csv" : "particles.csv"),
                     {"y_over_w", "up_over_u_modified", "x_over_d", "z_over_d"});
    const Snapshot& sn = r.snaps.back();
    for (std::size_t i = 0; i < sn.y_over_w.size(); ++i)
      pc.row({sn.y_over_w[i], sn.up_over_u[i], sn.x_over_d[i], sn.z_over_d[i]});
    io::CsvWriter sm(out / "run_summary.csv",
                     {"d_over_w", "c_nominal", "c", "particles", "re_s", "cells_per_diameter", "t_end",
                      "steps", "up_over_uf", "h_5_2", "slot_model_3_17", "max_speed_over_u", "cpu_s"});
    sm.row({s.d_over_w, s.c, c, r.particles, s.re, static_cast<double>(s.cells_per_d), s.t_end, r.steps,
            r.up_over_uf, h52, model, r.max_speed, r.cpu_s});
  }
  std::cout << "d/W " << s.d_over_w << ", c " << c << " (" << r.particles << " particles), Re_s " << s.re
            << ", " << s.cells_per_d << " cells per d, " << r.steps << " steps to t = " << s.t_end << " s in "
            << r.cpu_s << " s CPU; largest particle speed " << r.max_speed << " U\n"
            << "<u_p>/<u_f> = " << r.up_over_uf << " (h (5.2) " << h52 << ", "
            << 100.0 * (r.up_over_uf / h52 - 1.0) << " %; slot model (3.17) uniform " << model
            << "); <u_p>/(<u_f>(1-c)) = " << r.up_over_u << "\n";
  return 0;
}

/// h_table.csv (issue 12's columns) from the Figures 3.10 and 3.11 sweeps (those present).
void write_h_table(const std::filesystem::path& out) {
  io::CsvWriter h(out / "h_table.csv", {"d_over_w", "c", "seed", "up_over_uf", "up_over_uf_modified"});
  for (const char* name : {"figure_3_10.csv", "figure_3_11.csv"}) {
    if (!std::filesystem::exists(out / name)) continue;
    for (const auto& r : read_rows(out / name))
      h.row({r[0], r[11], r[2], r[13], r[14]});  // summary_columns() order
  }
}

int run(int argc, char** argv) {
  std::string which = "multi", figure, out_dir = ".";
  CaseSpec s;
  s.cells_per_d = 8;
  bool all = false, settling = false, quick = false, no_plot = false, no_lub = false;
  int cells = 0, workers = 1, stride = 1;
  double t_end = 0.0, cfl = 0.0;
  examples::Args args("example_07_slot_transport",
                      "resolved CFD-DEM particle transport in a periodic slot (chapter 3)");
  args.choice("--case", which, {"multi", "single", "flagship"},
              "one run: many particles, one on the centre plane, or the README's short case")
      .real("--d-over-w", s.d_over_w, "particle diameter / slot width", 0.01, 0.95)
      .real("--c", s.c, "volume concentration", 0.0, 0.38)
      .integer("--seed", s.seed, "seed of the random seeding", 0, 1000000)
      .real("--t-end", t_end, "simulated time [s] (0: 0.1 s, figures: their own)", 0.0, 10.0)
      .real("--re-s", s.re, "slot Reynolds number (3.5)", 0.0, 1e5)
      .real("--cfl", cfl, "Courant number of the fluid step and of the particles (0: 0.7)", 0.0, 0.9)
      .integer("--cells-per-diameter", cells, "cells per diameter (0: 8 for one run, 6 for figures)", 2, 64)
      .choice("--figure", figure,
              {"3.2", "3.3", "3.4", "3.5", "3.6", "3.8", "3.9", "3.10", "3.11", "3.13", "3.14", "3.15"},
              "one chapter 3 figure as a sweep")
      .flag("--all", all, "every chapter 3 figure")
      .flag("--with-settling", settling, "flow and gravity together: combined.csv")
      .integer("--workers", workers, "worker processes of the sweeps", 1, 256)
      .flag("--quick", quick, "the ctest scale of the figures")
      .integer("--stride", stride, "figures: every K-th value of each parameter list", 1, 9)
      .flag("--no-lubrication", no_lub, "one run: without the sub-grid lubrication (as the dissertation)")
      .flag("--no-plot", no_plot, "skip the PNG")
      .text("--out", out_dir, "output directory");
  args.parse(argc, argv);
  const std::filesystem::path out = out_dir;
  if (!io::in_sweep_worker()) std::filesystem::create_directories(out);
  if (figure.empty() && !all && !settling) {
    if (cells > 0) s.cells_per_d = cells;
    if (cfl > 0.0) s.cfl = cfl;
    s.lubrication = !no_lub;
    s.t_end = t_end > 0.0 ? t_end : 0.1;
    const int rc = run_one(which, s, out);
    if (!no_plot) io::run_plot_script(source_dir / "plot.py", out);
    return rc;
  }
  Scale sc;
  sc.quick = quick;
  sc.t_end = t_end;
  sc.cells_per_d = cells;
  sc.cfl = cfl;
  sc.workers = workers;
  sc.stride = stride;
  sc.argv.assign(argv, argv + argc);
  sc.out = out;
  if (!io::in_sweep_worker()) std::filesystem::remove(out / "timings.csv");
  std::vector<std::string> names;
  if (all)
    names = {"3.2", "3.3", "3.6", "3.8", "3.4", "3.5", "3.10", "3.11", "3.13", "3.14", "3.15"};
  else if (!figure.empty())
    names = {figure == "3.9" ? "3.8" : figure};
  int rc = 0;
  for (const auto& n : names) {
    Figure f = n == "3.2"    ? figure_3_2(sc)
               : n == "3.3"  ? figure_3_3(sc)
               : n == "3.4"  ? figure_3_4(sc, false)
               : n == "3.5"  ? figure_3_4(sc, true)
               : n == "3.6"  ? figure_3_6(sc)
               : n == "3.8"  ? figure_3_8(sc)
               : n == "3.10" ? figure_h(sc, true)
               : n == "3.11" ? figure_h(sc, false)
                             : figure_3_13(sc, n == "3.13"   ? "3_13"
                                               : n == "3.14" ? "3_14"
                                                             : "3_15");
    rc |= run_figure(f, sc, std::cerr);
    if ((n == "3.10" || n == "3.11") && !io::in_sweep_worker()) write_h_table(out);
  }
  if (settling) {
    rc |= run_figure(figure_settling(sc), sc, std::cerr);
    if (!io::in_sweep_worker()) {  // combined.csv (issue 12's columns) and the models beside it
      std::filesystem::copy_file(out / "figure_combined.csv", out / "combined.csv",
                                 std::filesystem::copy_options::overwrite_existing);
      io::CsvWriter m(out / "combined_models.csv", {"d_over_w", "c", "h_5_2", "settling_velocity_liu"});
      for (const auto& r : read_rows(out / "combined.csv")) m.row({r[0], r[1], h_5_2(r[1], r[0]), r[4]});
    }
  }
  if (!no_plot && !io::in_sweep_worker()) io::run_plot_script(source_dir / "figures.py", out);
  return rc;
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
