// Example 10: the planar 3D hydraulic fracture simulator of chapter 5 (ILSA on the coplanar FFT
// elasticity; docs/fracture.md).
//
//   radial-m   radial fracture in the viscosity-storage vertex with PyFrac 1.1.1's benchmark set-up
//              (41 x 41 cells on +-0.3 m, nu 0.4, E 3.3e10 Pa, Q0 1e-3 m^3/s, mu 1.1e-3 Pa s,
//              K_Ic 0.5, start at R = 0.1 m, re-meshing, explicit front and M tip as in the PyFrac
//              run it is compared with) against Savitski & Detournay (2002)
//   radial-k   the toughness vertex (mu = 0, K_Ic 1e6 Pa m^0.5, start at R = 0.15 m)
//   pkn        height-contained growth against PKN; radial-mt: leak-off dominated radial growth
//              against the M~ radius (verification_cases.hpp)
//
//   example_10_planar_fracture --case radial-m|radial-k|pkn|radial-mt [--n 41] [--end-time 1e5]
//       [--front explicit|implicit|dissertation] [--tip m|k|u1] [--checkpoint FILE] [--restart FILE] --out
//       DIR
//
// Writes front.csv (t,radius,w0,p_net after every step: mean front radius [m], width at the
// injection point [m], net pressure there [Pa]), comparison.csv (radius and w0 against the vertex
// solution at t = 2, 200, 5000, 30000, 1e5 s), a VTK snapshot of the fracture plane at each of
// those times, field_final.csv, and PNGs (plot.py). The last line reports the worst errors and
// the CPU time: bench/peers/pyfrac/ runs this case beside PyFrac.
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "proppant/fracture.hpp"
#include "proppant/fracture/checkpoint.hpp"
#include "proppant/fracture/output.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/plot.hpp"
#include "run_guarded.hpp"
#include "table_5_1.hpp"
#include "verification_cases.hpp"

using namespace proppant;
using namespace proppant::fracture;
namespace fs = std::filesystem;

namespace {

struct Options {
  std::string case_name = "radial-m", out = "out", front = "default", tip = "default", checkpoint, restart;
  int n = 41;
  double end_time = 1e5;
  bool quiet = false, all = false;
  double rate_bpm = 25;
  std::string settling = "liu", slip = "h";
};

int table_5_1(const Options& o) {
  std::vector<examples10::TableCase> cases;
  if (o.all) {
    for (double r : {15.0, 25.0})
      for (const char* st : {"stokes", "liu"})
        for (const char* sl : {"none", "h"}) cases.push_back({r, st, sl, o.n, o.front});
  } else {
    cases.push_back({o.rate_bpm, o.settling, o.slip, o.n, o.front});
  }
  std::vector<std::pair<examples10::TableCase, examples10::TableResult>> rows;
  double cpu = 0;
  for (const auto& c : cases) {
    const fs::path dir =
        o.all ? fs::path(o.out) / (std::to_string(int(c.rate_bpm)) + "bpm_" + c.settling + "_" + c.slip)
              : fs::path(o.out);
    const examples10::TableResult r = examples10::run_table_dispatch(c, dir, o.quiet);
    cpu += r.cpu;
    rows.push_back({c, r});
    std::cout << c.rate_bpm << " bbl/min, " << c.settling << ", slip " << c.slip << ": fracture half-length "
              << r.fracture_length << " m, height " << r.height << " m, propped length " << r.propped_length
              << " m, efficiency " << r.efficiency << ", " << r.steps << " steps, proppant balance "
              << r.balance << ", " << r.cpu << " s CPU\n";
    io::run_plot_script(fs::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", dir.string());
  }
  fs::create_directories(o.out);
  examples10::write_summary(fs::path(o.out) / "summary.csv", rows);
  std::cout << "table-5-1: cases=" << rows.size() << " cpu_seconds=" << cpu << "\n";
  return 0;
}

TipAsymptote parse_tip(const std::string& t, TipAsymptote fallback) {
  if (t == "m") return TipAsymptote::viscosity;
  if (t == "k") return TipAsymptote::toughness;
  if (t == "u1") return TipAsymptote::universal;
  return fallback;
}

int radial(const Options& o) {
  const bool k_case = o.case_name == "radial-k";
  benchmarks::Setup b = k_case ? benchmarks::radial_toughness() : benchmarks::radial_viscosity();
  b.controls.step.front = o.front == "implicit"       ? FrontAdvance::implicit_front
                          : o.front == "dissertation" ? FrontAdvance::dissertation
                                                      : FrontAdvance::explicit_front;
  b.controls.step.asymptote = parse_tip(o.tip, b.controls.step.asymptote);
  if (o.n % 2 == 0 || o.n < 11)
    throw examples::UsageError("option --n: " + std::to_string(o.n) + " must be odd and >= 11");
  const Mesh mesh = benchmarks::radial_mesh(o.n);
  PlanarFracture sim(b.solid, b.fluid, b.injection, b.controls, b.start(mesh));
  if (!o.restart.empty()) load_checkpoint(o.restart, sim);
  const Solid& solid = b.solid;
  const double Ep = solid.plane_strain_modulus(), Q = b.injection.rates.front(),
               mup = b.fluid.scaled_consistency(), Kp = solid.scaled_toughness();
  auto radius_ref = [&](double t) {
    return k_case ? reference::k_vertex_radius(Ep, Q, Kp, t) : reference::m_vertex_radius(Ep, Q, mup, t);
  };
  auto w0_ref = [&](double t) {
    return k_case ? reference::k_vertex_width(Ep, Q, Kp, t, 0.0)
                  : reference::m_vertex_width(Ep, Q, mup, t, 0.0);
  };
  fs::create_directories(o.out);
  {  // the CSV writers close (flush) at the end of this block, before plotting
    io::CsvWriter front(fs::path(o.out) / "front.csv", {"t", "radius", "w0", "p_net"});
    io::CsvWriter comp(fs::path(o.out) / "comparison.csv",
                       {"t", "radius", "radius_ref", "radius_error", "w0", "w0_ref", "w0_error"});
    auto record = [&](const PlanarFracture& f) {
      const FractureState& s = f.state();
      const Index src = f.sources().front();
      front.row({s.time, mean_front_radius(s, 0, 0), s.w[src], s.p[src] - f.sigma()[src]});
    };
    record(sim);
    Progress progress(sim.state().time, o.end_time, 2.0, o.quiet ? nullptr : &std::cerr);
    double worst_r = 0, worst_w = 0, worst_mass = 0;
    const std::clock_t cpu0 = std::clock();
    int snapshot = 0;
    for (double t : {2.0, 200.0, 5000.0, 30000.0, 1e5}) {
      if (t > o.end_time * (1 + 1e-12) || t <= sim.state().time) continue;
      sim.advance_to(t, [&](const PlanarFracture& f) {
        record(f);
        worst_mass = std::max(worst_mass, std::abs(f.state().mass_balance_error()));
        progress.report(f.state().time, f.statistics().steps,
                        "R = " + std::to_string(mean_front_radius(f.state(), 0, 0)) + " m");
      });
      const FractureState& s = sim.state();
      const double R = mean_front_radius(s, 0, 0), w0 = s.w[sim.sources().front()];
      const double er = R / radius_ref(s.time) - 1, ew = w0 / w0_ref(s.time) - 1;
      comp.row({s.time, R, radius_ref(s.time), er, w0, w0_ref(s.time), ew});
      worst_r = std::max(worst_r, std::abs(er));
      worst_w = std::max(worst_w, std::abs(ew));
      write_fracture_vtk(fs::path(o.out) / ("snapshot_" + std::to_string(snapshot++) + ".vti"), s,
                         sim.sigma());
      std::cout << "t = " << s.time << " s: R = " << R << " m (" << 100 * er << " %), w0 = " << w0 << " m ("
                << 100 * ew << " %), " << sim.statistics().steps << " steps, " << s.remeshings
                << " re-meshings\n";
    }
    const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    write_fracture_csv(fs::path(o.out) / "field_final.csv", sim.state(), sim.sigma());
    if (!o.checkpoint.empty()) save_checkpoint(o.checkpoint, sim);
    const RunStatistics& st = sim.statistics();
    std::cout << "steps " << st.steps << ", failed attempts " << st.failed_attempts << ", re-meshings "
              << sim.state().remeshings << ", EHL iterations " << st.ehl_iterations << ", GMRES iterations "
              << st.linear_iterations << ", front iterations " << st.front_iterations << "\n";
    std::cout << "radius_error_max=" << worst_r << " w0_error_max=" << worst_w
              << " mass_error_max=" << worst_mass << " cpu_seconds=" << cpu << "\n";
  }
  io::run_plot_script(fs::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", o.out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return examples::run_guarded([&] {
    Options o;
    examples::Args args("example_10_planar_fracture",
                        "Planar 3D hydraulic fracture (chapter 5): verification cases.");
    args.choice("--case", o.case_name, {"radial-m", "radial-k", "pkn", "radial-mt", "table-5-1"},
                "which case to run")
        .integer("--n", o.n,
                 "cells per side of the mesh (odd; pkn: cells across the mesh height, default 33; table-5-1: "
                 "cells across the mesh height, (n-1)/2 across the pay zone, default 21)",
                 11, 401)
        .real("--end-time", o.end_time, "simulated time to stop at [s]", 1e-3, 1e9)
        .choice("--front", o.front, {"default", "explicit", "implicit", "dissertation"},
                "front advance (default: explicit, as PyFrac's benchmark; dissertation: K_I from the "
                "ribbon width (5.5) and the advance (5.6), iterated within each step)")
        .choice("--tip", o.tip, {"default", "m", "k", "u1"},
                "tip asymptote (default: m for radial-m, k for radial-k)")
        .text("--checkpoint", o.checkpoint, "write a checkpoint of the final state to this file")
        .text("--restart", o.restart, "resume from this checkpoint")
        .flag("--quiet", o.quiet, "no progress lines")
        .real("--rate-bpm", o.rate_bpm, "table-5-1: slurry rate into the bi-wing fracture [bbl/min]", 1, 200)
        .choice("--settling", o.settling, {"stokes", "liu"}, "table-5-1: settling law (Stokes or Liu (5.1))")
        .choice("--slip", o.slip, {"none", "h"}, "table-5-1: horizontal slip (none or h(c, d/W) (5.2))")
        .flag("--all", o.all, "table-5-1: run the eight cases (15, 25 bbl/min x settling x slip)")
        .text("--out", o.out, "output directory");
    const bool n_given = [&] {
      for (int k = 1; k < argc; ++k)
        if (std::string(argv[k]) == "--n") return true;
      return false;
    }();
    const bool end_given = [&] {
      for (int k = 1; k < argc; ++k)
        if (std::string(argv[k]) == "--end-time") return true;
      return false;
    }();
    args.parse(argc, argv);
    if (o.case_name == "pkn" || o.case_name == "radial-mt") {
      if (n_given && o.n % 2 == 0)
        throw examples::UsageError("option --n: " + std::to_string(o.n) + " must be odd and >= 11");
      examples10::GrowthOptions g{o.out,   n_given ? o.n : 0, end_given ? o.end_time : 0.0,
                                  o.quiet, o.front,           o.tip};
      return o.case_name == "pkn" ? examples10::run_pkn(g) : examples10::run_radial_mt(g);
    }
    if (o.case_name == "table-5-1") {
      if (!n_given) o.n = 21;
      if (o.n % 2 == 0)
        throw examples::UsageError("option --n: " + std::to_string(o.n) + " must be odd and >= 11");
      return table_5_1(o);
    }
    return radial(o);
  });
}
