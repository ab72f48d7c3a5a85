// 04_cavity: the lid-driven unit cavity (lid speed 1, Re = 1 / nu), one periodic cell in z.
//
// Shows the flow engine on the classic benchmark of Ghia, Ghia & Shin (1982): no-slip walls,
// a MovingWall lid, the FFT projection with Neumann-Neumann pressure axes. Writes
//   u_vertical_centerline.csv   (y,u: face values on x = 0.5 at the cell-centre heights)
//   v_horizontal_centerline.csv (x,v: face values on y = 0.5 at the cell-centre abscissae)
//   cavity.vti                  (velocity, pressure; open in ParaView)
//   cavity_centerlines.png      (with the reference points, when matplotlib is available)
// and prints its wall time and, for Re = 100, 400, 1000, the maximum error against Ghia; for
// Re = 100 also against the grid-converged lines of Marchi, Suero & Araki (2009) and the
// extrema of Botella & Peyret (1998) (tests/cfd/data; Ghia's Re = 100 v line is 0.009 off them).
//
// For Re = 1000 it prints the extrema against Botella & Peyret (1998) and the largest |u|, |v|
// over the run (no overshoot above the lid velocity with a TVD scheme).
//
// Usage: example_04_cavity --n N --re RE --t-end T [--cfl C | --dt DT]
//        [--advection central|vanleer|mc] [--planning measure|estimate] [--no-plot] --out DIR
// (--cfl: adaptive step at that Courant number, default 0.5; --dt: fixed step; --advection: the
// advection policy, central (default) or TVD with the van Leer / monotonized-central limiter)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "proppant/cfd.hpp"
#include "proppant/cfd/validation/cavity.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/plot.hpp"
#include "proppant/rheology.hpp"

#include "run_guarded.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {
int run(int argc, char** argv) {
  int cells = 64;
  double re = 100.0, t_end = 10.0, cfl = 0.5, fixed_dt = 0.0;
  bool no_plot = false;
  std::string out_dir = ".", advection = "central", planning = "measure";
  proppant::examples::Args args("example_04_cavity",
                                "Lid-driven cavity against Ghia, Marchi and Botella & Peyret");
  args.integer("--n", cells, "cells per side (even)", 2, 1000000)
      .real("--re", re, "Reynolds number", 1e-6, 1e5)
      .real("--t-end", t_end, "end time [lid lengths / lid velocity]", 0.0, 1e6)
      .real("--cfl", cfl, "Courant number of the adaptive step", 1e-6, 1.0)
      .real("--dt", fixed_dt, "fixed step instead of the adaptive one (0: adaptive)", 0.0, 1e3)
      .choice("--advection", advection, {"central", "vanleer", "mc"}, "advection scheme")
      .choice("--planning", planning, {"measure", "estimate"}, "FFTW planning (measure: timed plans)")
      .flag("--no-plot", no_plot, "skip the PNG")
      .text("--out", out_dir, "output directory");
  args.parse(argc, argv);
  const Index n = cells;
  const bool plot = !no_plot;
  const std::filesystem::path out = out_dir;
  std::filesystem::create_directories(out);

  const auto t0 = std::chrono::steady_clock::now();
  FlowParams params;
  params.density = 1.0;
  params.cfl = cfl;
  // Plans are made once; measuring (the default) pays off over a long run.
  params.planning = planning == "estimate" ? FftPlanning::estimate : FftPlanning::measure;
  // No-slip walls, lid y = 1 at u = 1, z periodic with one cell (a 2D flow); nu = 1 / Re.
  // The largest speed over the run is tracked for Re = 1000 and the TVD schemes only (the
  // default Re = 100 run, timed against OpenFOAM, does no extra pass).
  const bool track_speed = std::abs(re - 1000.0) < 1e-12 || advection != "central";
  auto simulate = [&](auto flow) {
    double speed_max = 0.0;  // largest |u|, |v| on the fluid faces over the run
    auto track = [&] {
      if (!track_speed) return;
      for (int c = 0; c < 2; ++c)
        flow.layout().for_active(
            c, [&](Index q) { speed_max = std::max(speed_max, std::abs(flow.velocity(c)[q])); });
    };
    if (fixed_dt > 0.0) {
      // Fixed step (as OpenFOAM's deltaT): the monitor still guards the Courant number.
      const long steps = std::lround(t_end / fixed_dt);
      for (long s = 0; s < steps; ++s) {
        flow.step(t_end / static_cast<double>(steps));
        track();
      }
    } else {
      while (flow.time() < t_end * (1.0 - 1e-14)) {
        double dt = flow.stable_time_step();
        if (flow.time() + dt > t_end) dt = t_end - flow.time();
        flow.step(dt);
        track();
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const auto lines = validation::cavity_centrelines(flow);
    // The CSVs hold the face values at the cell-centre abscissae (the wall points left out).
    auto write_line = [&](const validation::Profile& p, const std::string& file, const std::string& s_name,
                          const std::string& v_name) {
      io::CsvWriter csv(out / file, {s_name, v_name});
      for (std::size_t q = 1; q + 1 < p.s.size(); ++q) csv.row({p.s[q], p.value[q]});
    };
    write_line(lines.u_vertical, "u_vertical_centerline.csv", "y", "u");
    write_line(lines.v_horizontal, "v_horizontal_centerline.csv", "x", "v");
    write_flow_vtk(flow, out / "cavity.vti");

    std::cout << "04_cavity: n = " << n << ", Re = " << re << ", t_end = " << t_end
              << ", steps = " << flow.steps() << ", relative divergence = " << flow.relative_divergence()
              << "\n";
    // Errors against the references in tests/cfd/data (walls closing our lines: u = 0 / 1, v = 0).
    const std::filesystem::path data =
        std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / ".." / ".." / "tests" / "cfd" / "data";
    const std::string r = std::to_string(std::lround(re));
    const auto ghia_u = io::read_csv(data / "ghia1982_cavity_u_vertical_centerline.csv");
    const auto ghia_v = io::read_csv(data / "ghia1982_cavity_v_horizontal_centerline.csv");
    if (std::abs(re - std::round(re)) < 1e-12 && ghia_u.has_column("u_re" + r)) {
      const auto eu = validation::max_error(lines.u_vertical, ghia_u.column("y"), ghia_u.column("u_re" + r));
      const auto ev =
          validation::max_error(lines.v_horizontal, ghia_v.column("x"), ghia_v.column("v_re" + r));
      std::cout << "04_cavity: max |u - Ghia| on x = 0.5: " << eu.max_abs << " (y = " << eu.at
                << "), max |v - Ghia| on y = 0.5: " << ev.max_abs << " (x = " << ev.at << ")\n";
    }
    if (std::abs(re - 1000.0) < 1e-12) {
      const auto umin = validation::profile_extremum(lines.u_vertical, true);
      const auto vmax = validation::profile_extremum(lines.v_horizontal, false);
      const auto vmin = validation::profile_extremum(lines.v_horizontal, true);
      // Botella & Peyret (1998), Table 9 (Re = 1000, Chebyshev N = 160).
      std::cout
          << "04_cavity: extrema u_min " << umin.value << " (y = " << umin.position << "), v_max "
          << vmax.value << " (x = " << vmax.position << "), v_min " << vmin.value << " (x = " << vmin.position
          << "); Botella & Peyret 1998: -0.3885698 (0.1717), 0.3769447 (0.1578), -0.5270771 (0.9092); errors "
          << std::abs(umin.value + 0.3885698) << ", " << std::abs(vmax.value - 0.3769447) << ", "
          << std::abs(vmin.value + 0.5270771) << "\n";
    }
    if (track_speed)
      std::cout << "04_cavity: advection " << advection << ", max |u|, |v| over the run " << speed_max
                << " (lid 1)\n";
    if (std::abs(re - 100.0) < 1e-12) {
      const auto mt = io::read_csv(data / "marchi2009_cavity_re100_centerlines.csv");
      const auto eu =
          validation::max_error(lines.u_vertical, mt.column("s"), mt.column("u_vertical_centerline"));
      const auto ev =
          validation::max_error(lines.v_horizontal, mt.column("s"), mt.column("v_horizontal_centerline"));
      std::cout << "04_cavity: max |u - Marchi 2009| on x = 0.5: " << eu.max_abs
                << ", max |v - Marchi 2009| on y = 0.5: " << ev.max_abs << "\n";
      const auto umin = validation::profile_extremum(lines.u_vertical, true);
      const auto vmax = validation::profile_extremum(lines.v_horizontal, false);
      const auto vmin = validation::profile_extremum(lines.v_horizontal, true);
      std::cout << "04_cavity: extrema u_min " << umin.value << " (y = " << umin.position << "), v_max "
                << vmax.value << " (x = " << vmax.position << "), v_min " << vmin.value
                << " (x = " << vmin.position
                << "); Botella & Peyret 1998: -0.2140424 (0.4581), 0.1795728 (0.2370), -0.2538030 (0.8104)\n";
    }
    std::cout << "04_cavity: wall time " << wall << " s\n";
  };
  if (advection == "vanleer") {
    simulate(validation::make_unit_cavity<TvdAdvection<VanLeerLimiter>>(n, re, params));
  } else if (advection == "mc") {
    simulate(validation::make_unit_cavity<TvdAdvection<MonotonizedCentralLimiter>>(n, re, params));
  } else {
    simulate(validation::make_unit_cavity(n, re, params));
  }
  if (plot) io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", out);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
