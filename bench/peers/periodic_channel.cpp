// peer_periodic_channel: our side of the 3D peer comparisons (bench/peers/openfoam/slot_vs_openfoam.py,
// bench/peers/cans/channel_vs_cans.py).
//
// A plane channel (slot): no-slip walls normal to one axis (--wall-axis, 1 = y or 2 = z), the other
// two axes periodic, streamwise x, started from rest (or from a uniform plug, --initial uniform) and driven
// either by a constant mean pressure gradient (--gradient G [Pa/m]) or by the flow-rate controller at a bulk
// velocity (--bulk U [m/s]). Density 1, so the dynamic viscosity --viscosity is the kinematic one. Steps:
// fixed (--dt) or adaptive at a Courant number (--cfl). Writes <out>/profile.csv: the wall-normal cell-centre
// coordinate and, over each homogeneous plane, the minimum and maximum of the cell-centred
// streamwise velocity (the scripts compare both with the analytical start-up solution), and prints
//   steps=S time=T wall_s=W max_cross_velocity=V
// where wall_s covers construction (FFTW planning) and time stepping, not the output.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "proppant/cfd.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/rheology.hpp"

#include "run_guarded.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {
int run(int argc, char** argv) {
  int nx = 128, ny = 64, nz = 32, wall_axis = 1;
  double lx = 2.0, ly = 1.0, lz = 0.5, viscosity = 0.01, gradient = 0.0, bulk = 0.0;
  double dt = 0.0, cfl = 0.5, t_end = 1.0;
  std::string out_dir = ".", planning = "measure", initial = "rest";
  proppant::examples::Args args("peer_periodic_channel", "Periodic channel from rest, for the peer scripts");
  args.integer("--nx", nx, "cells along x (streamwise)", 1, 4096)
      .integer("--ny", ny, "cells along y", 1, 4096)
      .integer("--nz", nz, "cells along z", 1, 4096)
      .real("--lx", lx, "box length along x [m]", 1e-9, 1e9)
      .real("--ly", ly, "box length along y [m]", 1e-9, 1e9)
      .real("--lz", lz, "box length along z [m]", 1e-9, 1e9)
      .integer("--wall-axis", wall_axis, "axis normal to the two walls (1 = y, 2 = z)", 1, 2)
      .real("--viscosity", viscosity, "kinematic viscosity [m^2/s] (density 1)", 1e-12, 1e6)
      .real("--gradient", gradient, "mean pressure gradient -dp/dx [Pa/m] (0: use --bulk)", -1e9, 1e9)
      .real("--bulk", bulk, "bulk velocity held by the flow-rate controller [m/s] (0: use --gradient)", -1e9,
            1e9)
      .real("--dt", dt, "fixed time step [s] (0: adaptive at --cfl)", 0.0, 1e6)
      .real("--cfl", cfl, "Courant number of the adaptive step", 1e-6, 1.0)
      .real("--t-end", t_end, "end time [s]", 0.0, 1e9)
      .choice("--initial", initial, {"rest", "uniform"},
              "initial velocity: at rest, or u = --bulk everywhere off the walls (impulsive start)")
      .choice("--planning", planning, {"estimate", "measure"}, "FFTW planning effort")
      .text("--out", out_dir, "output directory");
  args.parse(argc, argv);
  if ((gradient == 0.0) == (bulk == 0.0))
    throw proppant::examples::UsageError("give exactly one of --gradient and --bulk (non-zero)");
  const std::filesystem::path out = out_dir;
  std::filesystem::create_directories(out);

  const auto t0 = std::chrono::steady_clock::now();
  const MacGrid grid({nx, ny, nz}, Vec3(lx, ly, lz));
  BoxBoundary bc;
  bc.set_axis(wall_axis, NoSlipWall{});
  FlowParams p;
  p.density = 1.0;
  p.cfl = cfl;
  p.planning = planning == "measure" ? FftPlanning::measure : FftPlanning::estimate;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({viscosity}), p);
  if (gradient != 0.0) {
    flow.set_drive(MeanPressureGradient{Vec3(gradient, 0.0, 0.0)});
  } else {
    flow.set_drive(FlowRateControl{0, bulk});
  }
  if (initial == "uniform") {
    if (bulk == 0.0) throw proppant::examples::UsageError("--initial uniform needs --bulk");
    flow.set_velocity([&](const Vec3&) { return Vec3(bulk, 0.0, 0.0); });
  }
  if (dt > 0.0) {
    const long steps = std::lround(t_end / dt);
    for (long s = 0; s < steps; ++s) flow.step(t_end / static_cast<double>(steps));
  } else {
    flow.advance_to(t_end);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const int nw = wall_axis == 1 ? ny : nz;
  const int other = wall_axis == 1 ? 2 : 1;
  const int no = other == 1 ? ny : nz;
  io::CsvWriter csv(out / "profile.csv", {"s", "u_min", "u_max"});
  double cross = 0.0;
  for (int w = 0; w < nw; ++w) {
    double umin = 1e300, umax = -1e300;
    for (int o = 0; o < no; ++o)
      for (int i = 0; i < nx; ++i) {
        const Index j = wall_axis == 1 ? w : o, k = wall_axis == 1 ? o : w;
        const Vec3 v = flow.cell_velocity(i, j, k);
        umin = std::min(umin, v[0]);
        umax = std::max(umax, v[0]);
        cross = std::max({cross, std::abs(v[1]), std::abs(v[2])});
      }
    csv.row({grid.cell_centre(0, wall_axis == 1 ? w : 0, wall_axis == 1 ? 0 : w)[wall_axis], umin, umax});
  }
  std::cout << "steps=" << flow.steps() << " time=" << flow.time() << " wall_s=" << wall
            << " max_cross_velocity=" << cross << '\n';
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
