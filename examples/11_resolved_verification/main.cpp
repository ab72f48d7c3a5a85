// 11_resolved_verification: the resolved coupling's Stokes verification at full size (issue 11,
// "Verification" items 2 and 3, and the lubrication approach; the small versions are ctests in
// tests/coupling/).
//
//   --case faxen   a sphere towed midway between two parallel walls, d/W = 0.1 ... 0.5, at
//                  several resolutions: drag K = F / (3 pi mu d U) against Faxen's two-wall
//                  series (Happel & Brenner 1965; shared/reference/wall_corrections.md), the
//                  error and its order of convergence in h.
//   --case shear   a free sphere at the centre of a simple shear: its spin against gamma_dot / 2.
//   --case spin    a held sphere spun at omega in a periodic cube (L/a = 6 and 8, extrapolated
//                  to the unbounded fluid): torque / 8 pi mu a^3 omega, at a/h = N/2 ...
//   --case poiseuille  a free neutrally buoyant sphere in plane Poiseuille flow (d/H = 0.2, or
//                  --d-over-w) at y/H = 0, 0.15, 0.3 from the mid-plane: U/U_max against the
//                  small-sphere Faxen limit 1 - (2y/H)^2 - (d/H)^2/3 (an upper bound).
//   --case approach  a held sphere moving towards a wall at gaps 0.05 ... 1 radius, without and
//                  with the lubrication correction: F / (6 pi mu a U) against Brenner (1961).
//
// Geometry, units and run lengths: cases.hpp (W = 1, mu = rho_f = 1, periodic in x and y).
// Writes <case>.csv (one row per scheme, parameter (d/W, or gap/a for approach), resolution
// and lubrication flag; scheme 0 = DirectForcing, 1 = FictitiousDomain<WithRotation>,
// 2 = FictitiousDomain<WithoutRotation>) and <case>.png.
//
// Usage: example_11_resolved_verification --case faxen|shear|spin|approach|poiseuille
//        [--scheme all|direct-forcing|fictitious-domain] [--cells-per-diameter N (8)]
//        [--levels K (3): resolutions N, 1.5 N, 2.25 N ...] [--d-over-w X (0: the list 0.1 ... 0.5)]
//        [--lateral L (2): lateral periods L and 1.5 L, in W] [--sphere-frame]
//        [--t-end T] [--dt DT (in W^2 / nu)] [--no-plot] --out DIR
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cases.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/plot.hpp"
#include "run_guarded.hpp"

using namespace proppant;
using namespace proppant::verification;

namespace {
struct Options {
  std::string which = "faxen", scheme = "all";
  int cells_per_d = 8, levels = 3;
  double d_over_w = 0.0, lateral = 2.0, t_end = 0.0, dt = 0.0;
  bool sphere_frame = false;
};

template <class Scheme>
void run_scheme(const Options& o, int scheme_id, io::CsvWriter& csv) {
  std::vector<double> ratios =
      o.d_over_w > 0.0 ? std::vector<double>{o.d_over_w} : std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5};
  if (o.which == "approach" && o.d_over_w == 0.0) ratios = {0.05, 0.1, 0.25, 0.5, 1.0};  // gap / a
  if (o.which == "spin") ratios = {0.0};
  if (o.which == "poiseuille") ratios = {0.0, 0.15, 0.3};  // y / H
  for (const bool lubrication : {false, true}) {
    if (lubrication && o.which != "approach") continue;
    for (const double dw : ratios) {
      double previous_error = 0.0, previous_h = 0.0;
      for (int level = 0; level < o.levels; ++level) {
        const double n = o.cells_per_d * std::pow(1.5, level);
        const auto t0 = std::chrono::steady_clock::now();
        double value = 0.0, reference = 1.0, dh = n;
        if (o.which == "faxen") {
          const FaxenDrag r =
              faxen_drag<Scheme>(n, dw, o.lateral, o.t_end > 0 ? o.t_end : 0.6, o.dt > 0 ? o.dt : 0.01,
                                 o.sphere_frame ? Frame::sphere : Frame::lab);
          value = r.k;
          reference = r.faxen;
          dh = r.narrow.d_over_h;
          std::cout << "  K = " << r.narrow.k << " (L/W = " << o.lateral << "), " << r.wide.k
                    << " (L/W = " << 1.5 * o.lateral << "), extrapolated " << r.k << "\n";
        } else if (o.which == "shear") {
          // density ratio 10: the spin of a torque-free sphere does not depend on it in Stokes
          // flow, and the explicit torque hand-over is stable for dt <~ rho_p a^2 / (15 mu).
          value = free_sphere_in_shear<Scheme>(n, dw, o.lateral, 10.0, o.t_end > 0 ? o.t_end : 0.1,
                                               o.dt > 0 ? o.dt : 1e-3)
                      .spin_over_half_shear;
        } else if (o.which == "poiseuille") {
          // d/H = 0.2 (or --d-over-w), centre offsets y/H = 0, 0.15, 0.3 (the parameter column)
          const double dh_slot = o.d_over_w > 0.0 ? o.d_over_w : 0.2;
          const PoiseuilleSphere r =
              sphere_in_poiseuille<Scheme>(n, dh_slot, dw, o.t_end > 0 ? o.t_end : 0.06);
          value = r.u_over_umax;
          reference = r.faxen;
          std::cout << "  d/H " << dh_slot << ", y/H " << dw << ": U/U_max " << r.u_over_umax
                    << ", Faxen bound " << r.faxen << ", lateral " << r.lateral << "\n";
        } else if (o.which == "approach") {
          const WallApproach r = approach_wall<Scheme>(n, dw, lubrication, 4.0, 2.0 * o.lateral,
                                                       o.t_end > 0 ? o.t_end : 0.3, o.dt > 0 ? o.dt : 0.01);
          value = r.lambda;
          reference = r.brenner;
          std::cout << "  gap/a " << dw << (lubrication ? " with" : " without") << " lubrication: lambda "
                    << r.lambda << " (lubrication " << r.lubrication << "), Brenner " << r.brenner << "\n";
        } else {
          // Periodic cube, L/a = 6 and 8 at a / h = n / 2, extrapolated to the unbounded fluid
          // assuming T(L) = T + c (a/L)^3 (as tests/coupling/rotation.test.cpp).
          const double ac = 0.5 * n;
          const double t6 = -spun_in_periodic_cell<Scheme>(static_cast<Index>(std::lround(6 * ac)), ac);
          const double t8 = -spun_in_periodic_cell<Scheme>(static_cast<Index>(std::lround(8 * ac)), ac);
          value = t8 - (t6 - t8) * 216.0 / (512.0 - 216.0);
          std::cout << "  a/h " << ac << ": T / 8 pi mu a^3 omega " << t6 << " (L/a = 6), " << t8 << " (8)\n";
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double error = value / reference - 1.0, hh = 1.0 / dh;
        const double order = level > 0 && error != 0.0 && previous_error != 0.0
                                 ? std::log(std::abs(previous_error / error)) / std::log(previous_h / hh)
                                 : std::nan("");
        std::cout << o.which << " scheme " << scheme_id << " d/W " << dw << " d/h " << dh << ": value "
                  << value << " reference " << reference << " error " << error << " order " << order << " ("
                  << wall << " s)" << std::endl;
        csv.row({static_cast<double>(scheme_id), dw, dh, value, reference, error, order, wall,
                 lubrication ? 1.0 : 0.0});
        previous_error = error;
        previous_h = hh;
      }
    }
  }
}

int run(int argc, char** argv) {
  Options o;
  std::string out_dir = ".";
  bool no_plot = false;
  proppant::examples::Args args("example_11_resolved_verification",
                                "Stokes verification of the resolved coupling: Faxen's walls, rotation");
  args.choice("--case", o.which, {"faxen", "shear", "spin", "approach", "poiseuille"}, "verification case")
      .choice("--scheme", o.scheme, {"all", "direct-forcing", "fictitious-domain"}, "coupling scheme(s)")
      .integer("--cells-per-diameter", o.cells_per_d, "coarsest cells per sphere diameter", 3, 64)
      .integer("--levels", o.levels, "resolutions, each 1.5 times finer", 1, 5)
      .real("--d-over-w", o.d_over_w, "d / W, or gap / a for approach (0: the list)", 0.0, 1.0)
      .real("--lateral", o.lateral, "lateral period / W (faxen: L and 1.5 L)", 0.5, 8.0)
      .real("--t-end", o.t_end, "simulated time in W^2 / nu (0: the case's default)", 0.0, 100.0)
      .real("--dt", o.dt, "time step in W^2 / nu (0: the case's default)", 0.0, 1.0)
      .flag("--sphere-frame", o.sphere_frame, "faxen: the sphere at rest, walls and stream at -U")
      .flag("--no-plot", no_plot, "skip the PNG")
      .text("--out", out_dir, "output directory");
  args.parse(argc, argv);
  const std::filesystem::path out = out_dir;
  std::filesystem::create_directories(out);
  {
    io::CsvWriter csv(out / (o.which + ".csv"), {"scheme", "parameter", "cells_per_d", "value", "reference",
                                                 "error", "order", "wall_s", "lubrication"});
    if (o.scheme == "all" || o.scheme == "direct-forcing") run_scheme<coupling::DirectForcing<>>(o, 0, csv);
    if (o.scheme == "all" || o.scheme == "fictitious-domain") {
      run_scheme<coupling::FictitiousDomain<coupling::WithRotation>>(o, 1, csv);
      if (o.which == "shear" || o.which == "spin")
        run_scheme<coupling::FictitiousDomain<coupling::WithoutRotation>>(o, 2, csv);
    }
  }  // the CSV is complete before the plot reads it
  if (!no_plot) io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", out);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
