// 09_branched_slot: the particle transport coefficient of a branched slot (dissertation chapter 6).
//
// The branched slot (geometry::BranchedSlot, 6.2.1, Figure 6.1, Table 6.1's defaults): a main
// slot of width W1 = 10 d with a branch of width W2 at angle theta, periodic in z over H = 2 d;
// the laminar profile (3.1)/(6.1) at the inlet and outlet 1, p = 0 at the branch end, so that
// beta of the fluid enters the branch. Particles are inserted 2.5-5 d before the branch at the
// rate (6.7) with x velocity <u_f,x>(1 - c); counters 1 (before the branch), 2 (after it,
// deletes) and 3 (in the branch, deletes) record the cumulative number and mass. Coupling:
// DirectForcing (the validated scheme, docs/coupling.md), no lubrication (the dissertation's
// CFDEM runs had none; --lubrication adds it), no gravity (chapter 6 does not use it), DEM sand
// with dem::Material's defaults (E 5 MPa, rho_p from --rho-p).
//
// One run:
//   example_09_branched_slot --beta B --re-s R [--d-over-w2 X --theta-deg T
//       --rheology newtonian|power-law --n N --K K --c C --d D --rho-p R --mu M --seed S
//       --t-end T (0.5 s) --cells-per-diameter N (4) --lubrication --no-plot] --out DIR
// writes DIR/counters.csv (t,n1,m1,n2,m2,n3,m3, every --sample s), DIR/ptc.csv
// (beta,ptc,ptc_low,ptc_high,n1,n3,jammed: PTC (6.8) +- its regression standard error, the
// too-few-particles rule of 6.2.3 applied; jammed: a bridge across the branch stood for 0.02 s,
// analysis/jamming.hpp), DIR/run_summary.csv (the flow split, times), DIR/time_steps.csv (per
// coupled step: dt, the limit that set it (0 fluid Courant, 1 max_time_step, 2 particle Courant),
// the CG iterations, the velocity maxima and their faces), DIR/profile_before_branch.csv (u_x
// across the main slot 1 d before the branch, z-averaged), DIR/flow_split.csv (the split as the
// time average of the fluid faces' fluxes and at the end, the inflow through the mask's solid
// faces, and the PTC against the measured split), DIR/counter1.csv (each particle at counter 1 with
// its fate: 1 branch, 2 main slot, 0 still in the domain; analysis/counter_tracking.hpp) and
// DIR/counters.png.
// The walls use the immersed solid treatment (cfd/solid_mask.hpp): the box FFT pressure solve.
// A figure:
//   example_09_branched_slot --figure 6.3|6.4|6.5|6.7|6.8|6.9|6.10|6.11|6.12|6.13|6.14|6.15|6.16|all|tiny
//       [--jobs K] [--seeds S] [--t-end T --cells-per-diameter N] --out DIR
// runs that figure's cases (a sweep: io/sweep.hpp in K processes, or over MPI ranks with
// `mpirun -n K` when built with MPI) and writes DIR/figure_<F>.csv (one row per case, in case
// order: byte-identical for any K) and DIR/figure_<F>.png; each case's counters.csv and ptc.csv
// go to DIR/figure_<F>_cases/case_<i>/. Figures 6.5, 6.9 and 6.11 are drawn from the cases of
// 6.4, 6.8 and 6.10. Figure 6.7 (6.3.3: Re_s 2000, mu 5e-4, beta 0.2 and 0.05) writes one row per
// counter-1 crossing and plot_figure_6_7.py draws the particles' velocities against y, marked by
// fate. `tiny` is the two-case test sweep of ctest.
// Turbulent cases (6.3.5, Figures 6.10/6.11: Re_s 4000 and 8000): above Re_s 2800 the run is
// composed with the turbulence slot, ResolvedSolver<..., cfd::KEpsilon> (the standard k-epsilon
// model with the scalable log-law wall function, docs/turbulence.md), the turbulent profile
// (6.2)/(6.3) at the inlet and outlet 1 (BranchedSlot's SlotFlowRegime::turbulent), k and
// epsilon at the inlet from 5 % intensity and a length scale of 0.07 hydraulic diameters (2 W1);
// Newtonian only. theta is taken in [15, 135] deg (Figure 6.8's 120 deg included).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "proppant/analysis/counter_tracking.hpp"
#include "proppant/analysis/jamming.hpp"
#include "proppant/analysis/ptc.hpp"
#include "proppant/cfd/turbulence/k_epsilon.hpp"
#include "proppant/geometry/branched_slot.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/mpi_sweep.hpp"
#include "proppant/io/plot.hpp"
#include "proppant/io/sweep.hpp"
#include "proppant/rheology.hpp"
#include "proppant/solver.hpp"

#include "run_guarded.hpp"

using namespace proppant;

namespace {

/// Above this slot Reynolds number (6.9) a run is turbulent (the laminar-turbulent transition of
/// a slot, Re_m = Re_s / 2 ~ 1400): k-epsilon and the turbulent inlet profile (6.2)/(6.3).
constexpr double turbulent_re_s = 2800.0;

struct Case {
  double beta = 0.2, re_s = 1000.0, d_over_w2 = 0.2, theta_deg = 60.0, c = 0.15, d = 4e-4, rho_p = 2650.0;
  double mu = 1e-3, n = 0.2, K = 0.1;  // K, n: the power-law fluid (6.3.6: 0.1 Pa s^n, 0.2)
  std::string rheology = "newtonian";
  int seed = 1, cells_per_d = 4;
  double t_end = 0.5, sample = 1e-3;
  bool lubrication = false;
};

struct Outcome {
  analysis::PtcResult ptc;
  bool jammed = false;
  double jam_time = 0.0;
  long long inserted = 0;
  double split = 0.0;          ///< branch outflow / inflow, time average over the run (fluid faces)
  double split_end = 0.0;      ///< the same at the last step
  double branch_velocity = 0;  ///< <u_f> in the branch = beta Q / (W2 H) [m/s]
  double mean_velocity = 0;    ///< <u_f,x> at the inlet [m/s]
  double cpu = 0.0, wall = 0.0;
  long steps = 0;
  std::size_t cells = 0;
  std::vector<analysis::CounterCrossing> crossings;  ///< counter 1 (Figure 6.7)
  std::array<long, 3> limit_count{};  ///< steps set by: fluid Courant, max_time_step, particle Courant
  long long pressure_iterations = 0, momentum_iterations = 0;  ///< CG iterations, summed over steps
};

geometry::BranchedSlot make_slot(const Case& k) {
  geometry::BranchedSlot::Params p;
  p.particle_diameter = k.d;
  p.d_over_w2 = k.d_over_w2;
  p.theta_deg = k.theta_deg;
  p.concentration = k.c;
  p.slot_reynolds = k.re_s;
  p.branch_fraction = k.beta;
  p.particle_density = k.rho_p;
  p.cells_per_diameter = k.cells_per_d;
  if (k.re_s > turbulent_re_s) p.regime = geometry::SlotFlowRegime::turbulent;
  if (k.rheology == "power-law") {
    p.consistency = k.K;
    p.flow_index = k.n;
  } else {
    p.consistency = k.mu;
    p.flow_index = 1.0;
  }
  return geometry::BranchedSlot(p);
}

/// The face fluxes of the solved flow (per unit face area): inlet (x_low), outlet 1 (x_high) and
/// branch outlet (y_high), summed over the faces of fluid cells only, and the net flux into the
/// fluid through the faces between fluid and solid cells of the static mask (0 without particles;
/// with them the direct forcing's markers near a wall write these faces, docs/studies.md).
/// Continuity of the fluid cells: in + wall_in = out1 + branch.
struct FaceFluxes {
  double in = 0, out1 = 0, branch = 0, wall_in = 0;
};
template <class Flow>
FaceFluxes face_fluxes(const Flow& flow) {
  const auto& g = flow.grid();
  FaceFluxes f;
  const Index top = g.cells(1) - 1;
  const Index nx = g.cells(0), ny = g.cells(1);
  for (Index k = 0; k < g.cells(2); ++k) {
    for (Index j = 0; j < ny; ++j) {
      if (!flow.is_solid_cell(0, j, k)) f.in += flow.velocity(0)(0, j, k);
      if (!flow.is_solid_cell(nx - 1, j, k)) f.out1 += flow.velocity(0)(nx, j, k);
    }
    for (Index i = 0; i < nx; ++i)
      if (!flow.is_solid_cell(i, top, k)) f.branch += flow.velocity(1)(i, ny, k);
    for (Index j = 0; j < ny; ++j)
      for (Index i = 0; i < nx; ++i) {
        if (flow.is_solid_cell(i, j, k)) continue;
        if (i > 0 && flow.is_solid_cell(i - 1, j, k)) f.wall_in += flow.velocity(0)(i, j, k);
        if (i + 1 < nx && flow.is_solid_cell(i + 1, j, k)) f.wall_in -= flow.velocity(0)(i + 1, j, k);
        if (j > 0 && flow.is_solid_cell(i, j - 1, k)) f.wall_in += flow.velocity(1)(i, j, k);
        if (j + 1 < ny && flow.is_solid_cell(i, j + 1, k)) f.wall_in -= flow.velocity(1)(i, j + 1, k);
      }
  }
  return f;
}

/// The k-epsilon closure of the turbulent cases: standard constants, the scalable wall function
/// (the first cell lies at y+ ~ 2-3 here, where the standard one switches to the laminar shear),
/// inlet k = 3/2 (I U)^2 with I = 5 %, epsilon = C_mu^(3/4) k^(3/2) / l with l = 0.07 (2 W1).
cfd::KEpsilon turbulence_model(const geometry::BranchedSlot& slot) {
  cfd::KEpsilon::Params kp;
  kp.wall_function = cfd::WallFunctionKind::scalable;
  const double u = slot.mean_velocity(), l = 0.07 * 2.0 * slot.width1();
  const double k_in = 1.5 * (0.05 * u) * (0.05 * u);
  const double eps_in = std::pow(kp.c_mu, 0.75) * k_in * std::sqrt(k_in) / l;
  kp.inflow = [k_in, eps_in](const Vec3&) { return cfd::KEpsilonValue{k_in, eps_in}; };
  kp.initial_k = k_in;
  kp.initial_dissipation = eps_in;
  return cfd::KEpsilon(kp);
}

template <class Fluid, class Turbulence = cfd::NoTurbulence>
Outcome run_with(const Case& k, const Fluid& fluid, const std::filesystem::path& out) {
  using Solver =
      ResolvedSolver<Fluid, dem::HertzMindlin, coupling::DirectForcing<>, geometry::BranchedSlot, Turbulence>;
  const geometry::BranchedSlot slot = make_slot(k);
  dem::Material m;  // E 5 MPa, nu 0.3 (as examples 07 and 08)
  m.density = k.rho_p;
  typename Solver::Params p;
  p.flow.density = slot.params().fluid_density;
  // The Courant number limits the step; from rest in the branch its first steps are set by the
  // inlet alone, so cap them by the branch's eventual velocity (narrow branches at large beta).
  const double u_ref = std::max(1.5 * slot.mean_velocity(),
                                3.0 * k.beta * slot.mean_velocity() * slot.width1() / slot.width2());
  p.flow.max_time_step = std::min(1e-3, 0.5 * slot.grid().spacing(0) / u_ref);
  // The branch walls are static: the immersed treatment (cfd/solid_mask.hpp) keeps the box FFT
  // pressure solve direct (one solve per step instead of a masked CG of ~20 FFT solves).
  p.flow.solid_treatment = cfd::SolidTreatment::immersed;
  const double r = 0.5 * k.d;
  // 0.8 x the DEM's own limit 0.2 min(Rayleigh, Hertz) (the Rayleigh time is the smaller here).
  p.dem.time_step = 0.8 * 0.2 * dem::rayleigh_time(r, m.density, m.shear_modulus(), m.poisson_ratio);
  p.dem.gravity = Vec3::Zero();
  p.dem.seed = static_cast<std::uint64_t>(k.seed);
  p.lubrication.enabled = k.lubrication;
  Turbulence turbulence;
  if constexpr (Solver::turbulent) turbulence = turbulence_model(slot);
  Solver s(slot, fluid, {m}, p, dem::HertzMindlin{}, std::move(turbulence));
  s.flow().set_velocity([&](const Vec3& x) { return slot.inlet().velocity(x, 0.0); });
  const auto walls = slot.walls();
  analysis::JamDetector jam(walls[2], walls[3]);  // the two branch walls from the entrance corners
  std::filesystem::create_directories(out);
  io::CsvWriter counters(out / "counters.csv", {"t", "n1", "m1", "n2", "m2", "n3", "m3"});
  double next = 0.0;
  auto record = [&](const Solver& q, double t) {
    if (t + 1e-12 < next) return;
    next += k.sample;
    const auto& c1 = q.dem().counter(0).positive();
    const auto& c2 = q.dem().counter(1).positive();
    const auto& c3 = q.dem().counter(2).positive();
    counters.row({t, static_cast<double>(c1.count), c1.mass, static_cast<double>(c2.count), c2.mass,
                  static_cast<double>(c3.count), c3.mass});
    jam.sample(t, q.particles(), q.dem().domain());
  };
  Outcome o;
  // Which limit sets each coupled step (coupling/coupling_interval.hpp: dt = min(flow's stable
  // step, particle_cfl h / max|v_p|); the flow's stable step = min(cfl / advective rate,
  // max_time_step)): classified from the state the next step starts from, written to
  // time_steps.csv with the step's CG iterations.
  io::CsvWriter steps_csv(
      out / "time_steps.csv",
      {"t", "dt", "limit", "courant", "particle_speed", "pressure_iterations", "momentum_iterations",
       "ux_max", "uy_max", "uz_max", "ix_ux", "jy_ux", "ix_uy", "jy_uy", "ix_uz", "jy_uz", "particles"});
  int next_limit = 0;
  std::array<double, 3> umax{};
  std::array<Vec3, 3> uloc{};
  double next_vmax = 0.0;
  auto step_log = [&](const Solver& q, double t) {
    if (q.steps() > 0) {
      const auto& rep = q.flow().last_step();
      const double dt = q.last_plan().fluid_step;
      ++o.limit_count[static_cast<std::size_t>(next_limit)];
      o.pressure_iterations += rep.pressure_iterations;
      o.momentum_iterations += rep.momentum_iterations;
      steps_csv.row({t, dt, static_cast<double>(next_limit), rep.courant, next_vmax,
                     static_cast<double>(rep.pressure_iterations),
                     static_cast<double>(rep.momentum_iterations), umax[0], umax[1], umax[2], uloc[0][0],
                     uloc[0][1], uloc[1][0], uloc[1][1], uloc[2][0], uloc[2][1],
                     static_cast<double>(q.particles().position.size())});
    }
    const double cap = q.params().flow.max_time_step, fluid_dt = q.flow().stable_time_step();
    double vmax = 0.0;
    for (const auto& v : q.particles().velocity) vmax = std::max(vmax, v.norm());
    const double part = vmax > 0.0 ? q.params().interval.particle_cfl * q.geometry().grid().spacing(0) / vmax
                                   : std::numeric_limits<double>::infinity();
    next_limit = part < fluid_dt ? 2 : (fluid_dt < cap ? 0 : 1);
    // Where the advective rate's maxima sit (the rate is sum_c max|u_c| / h).
    const auto& g = q.flow().grid();
    for (int c = 0; c < 3; ++c) {
      umax[c] = 0.0;
      const Index ni = g.cells(0) + (c == 0), nj = g.cells(1) + (c == 1), nk = g.cells(2);
      for (Index kk = 0; kk < nk; ++kk)
        for (Index j = 0; j < nj; ++j)
          for (Index i = 0; i < ni; ++i) {
            const double v = std::abs(q.flow().velocity(c)(i, j, kk));
            if (v > umax[c]) {
              umax[c] = v;
              uloc[c] = Vec3(static_cast<double>(i), static_cast<double>(j), static_cast<double>(kk));
            }
          }
    }
    next_vmax = vmax;
  };
  // Every step: the face fluxes (their time integrals give the run's split) and counter 1.
  analysis::CounterOneTracker tracker(slot.opening_start() - k.d, slot.width1());
  double q_in = 0.0, q_branch = 0.0, q_wall = 0.0, worst_balance = 0.0, t_last = 0.0;
  auto track = [&](const Solver& q, double t) {
    const FaceFluxes f = face_fluxes(q.flow());
    q_in += f.in * (t - t_last);
    q_branch += f.branch * (t - t_last);
    q_wall += f.wall_in * (t - t_last);
    if (q.steps() > 0 && f.in > 0)  // not the initial field (the branch at rest, not projected)
      worst_balance = std::max(worst_balance, std::abs(f.in + f.wall_in - f.out1 - f.branch) / f.in);
    t_last = t;
    tracker.sample(t, q.particles());
  };
  auto obs = std::tuple{record, step_log, track, solver::Progress(k.t_end)};
  const std::clock_t c0 = std::clock();
  const auto w0 = std::chrono::steady_clock::now();
  s.run(k.t_end, obs);
  o.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  o.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  o.steps = s.steps();
  const auto nc = slot.grid().cells();
  o.cells = static_cast<std::size_t>(nc[0] * nc[1] * nc[2]);
  o.ptc = analysis::particle_transport_coefficient(s.dem().counter(0).positive(),
                                                   s.dem().counter(2).positive(), k.beta);
  o.jammed = jam.jammed();
  o.jam_time = jam.jammed() ? jam.jam_time() : -1.0;
  o.inserted = s.dem().insertion_report(0).inserted;
  o.split = q_in > 0 ? q_branch / q_in : 0.0;
  {
    const FaceFluxes f = face_fluxes(s.flow());
    o.split_end = f.in > 0 ? f.branch / f.in : 0.0;
  }
  o.crossings = tracker.crossings();
  {
    // The split with particles: time average and end value of the fluid faces' fluxes, and the
    // PTC (6.8) against the measured split instead of the nominal beta.
    // wall_in_mean: the time-averaged inflow through the mask's solid faces / the inlet's;
    // balance_error: the largest |in + wall_in - out1 - branch| / in over the steps.
    io::CsvWriter c(out / "flow_split.csv", {"beta", "split_mean", "split_end", "wall_in_mean",
                                             "balance_error", "ptc", "ptc_measured_split"});
    c.row({k.beta, o.split, o.split_end, q_in > 0 ? q_wall / q_in : 0.0, worst_balance, o.ptc.ptc,
           o.split > 0 ? o.ptc.ptc * k.beta / o.split : 0.0});
  }
  {
    io::CsvWriter c(out / "counter1.csv", {"order", "id", "t", "x", "y", "z", "vx", "vy", "vz", "fate"});
    for (std::size_t i = 0; i < o.crossings.size(); ++i) {
      const auto& x = o.crossings[i];
      c.row({static_cast<double>(i), static_cast<double>(x.id), x.time, x.position[0], x.position[1],
             x.position[2], x.velocity[0], x.velocity[1], x.velocity[2],
             static_cast<double>(static_cast<int>(x.fate))});
    }
  }
  {
    // u_x across the main slot on the face column nearest counter 1 (1 d before the branch),
    // averaged over z: the flow peer's profile (bench/peers/openfoam/branched_slot_vs_openfoam.py).
    const auto& g = s.flow().grid();
    const double h = g.spacing(0);
    const Index i = static_cast<Index>(std::lround((slot.opening_start() - k.d) / h));
    io::CsvWriter prof(out / "profile_before_branch.csv", {"x", "y", "u"});
    for (Index j = 0; j < static_cast<Index>(std::lround(slot.width1() / h)); ++j) {
      double u = 0.0;
      for (Index kk = 0; kk < g.cells(2); ++kk) u += s.flow().velocity(0)(i, j, kk);
      prof.row({i * h, (j + 0.5) * h, u / static_cast<double>(g.cells(2))});
    }
  }
  o.mean_velocity = slot.mean_velocity();
  o.branch_velocity = k.beta * slot.mean_velocity() * slot.width1() / slot.width2();
  {
    io::CsvWriter t(out / "ptc.csv", {"beta", "ptc", "ptc_low", "ptc_high", "n1", "n3", "jammed"});
    const double se = o.ptc.standard_error;
    t.row({k.beta, o.ptc.ptc, o.ptc.ptc - se, o.ptc.ptc + se, static_cast<double>(o.ptc.n1),
           static_cast<double>(o.ptc.n3), o.jammed ? 1.0 : 0.0});
  }
  return o;
}

Outcome run_case(const Case& k, const std::filesystem::path& out) {
  if (k.rheology == "power-law") {
    rheology::PowerLaw::Params q;
    q.consistency = k.K;
    q.flow_index = k.n;
    return run_with(k, rheology::PowerLaw(q), out);
  }
  if (k.re_s > turbulent_re_s)
    return run_with<rheology::Newtonian, cfd::KEpsilon>(k, rheology::Newtonian({k.mu}), out);
  return run_with(k, rheology::Newtonian({k.mu}), out);
}

const char* status_name(analysis::PtcStatus s) {
  switch (s) {
    case analysis::PtcStatus::reported: return "reported";
    case analysis::PtcStatus::zero_none: return "zero (none arrived)";
    case analysis::PtcStatus::zero_few: return "zero (a few arrived)";
    case analysis::PtcStatus::not_reported: return "not reported";
  }
  return "?";
}

// ---- figures -------------------------------------------------------------------------------------

const std::vector<double> table_6_1_betas{0.2, 0.1, 0.05, 0.04, 0.03, 0.02, 0.01, 0.005};

/// The cases of a figure (the dissertation's parameter grids; seeds: 3 for 6.3, else 1 unless
/// --seeds says otherwise).
std::vector<Case> figure_cases(const std::string& f, const Case& base, int seeds) {
  std::vector<Case> v;
  auto add = [&](Case k, int n_seeds) {
    for (int s = 1; s <= n_seeds; ++s) {
      k.seed = s;
      v.push_back(k);
    }
  };
  auto over_betas = [&](Case k, const std::vector<double>& betas, int n_seeds) {
    for (double b : betas) {
      k.beta = b;
      add(k, n_seeds);
    }
  };
  const int s1 = seeds > 0 ? seeds : 1;
  if (f == "tiny") {
    over_betas(base, {0.2, 0.05}, 1);
  } else if (f == "6.7") {  // 6.3.3: Re_s 2000, mu 5e-4, beta 0.2 and 0.05 (PTC 1.0 and 1.3)
    Case k = base;
    k.re_s = 2000.0;
    k.mu = 5e-4;
    over_betas(k, {0.2, 0.05}, s1);
  } else if (f == "6.3") {
    over_betas(base, table_6_1_betas, seeds > 0 ? seeds : 3);
  } else if (f == "6.4" || f == "6.5") {
    for (double x : {0.2, 0.3, 0.4, 0.6, 0.8, 0.95}) {
      Case k = base;
      k.d_over_w2 = x;
      over_betas(k, {0.2, 0.1, 0.05, 0.02, 0.01, 0.005}, s1);
    }
  } else if (f == "6.8" || f == "6.9") {
    for (double th : {60.0, 90.0, 120.0}) {
      Case k = base;
      k.theta_deg = th;
      over_betas(k, table_6_1_betas, s1);
    }
  } else if (f == "6.10" || f == "6.11") {
    for (double re : {1000.0, 2000.0, 4000.0, 8000.0}) {  // 4000, 8000: k-epsilon (turbulent_re_s)
      Case k = base;
      k.re_s = re;
      over_betas(k, table_6_1_betas, s1);
    }
  } else if (f == "6.12") {
    for (double mu : {1e-3, 5e-4})
      for (double re : {1000.0, 2000.0}) {
        Case k = base;
        k.mu = mu;
        k.re_s = re;
        over_betas(k, {0.2, 0.1, 0.05, 0.03, 0.02}, s1);
      }
  } else if (f == "6.13") {
    for (const char* rh : {"newtonian", "power-law"}) {
      Case k = base;
      k.rheology = rh;
      over_betas(k, table_6_1_betas, s1);
    }
  } else if (f == "6.14") {
    for (double c : {0.05, 0.15}) {
      Case k = base;
      k.c = c;
      over_betas(k, table_6_1_betas, s1);
    }
  } else if (f == "6.15") {
    for (double d : {4e-4, 1e-3}) {
      Case k = base;
      k.d = d;
      over_betas(k, table_6_1_betas, s1);
    }
  } else if (f == "6.16") {
    for (double rho : {2650.0, 3600.0}) {
      Case k = base;
      k.rho_p = rho;
      over_betas(k, table_6_1_betas, s1);
    }
  }
  return v;
}

const std::vector<std::string> figure_columns{"case",
                                              "beta",
                                              "re_s",
                                              "d_over_w2",
                                              "theta_deg",
                                              "c",
                                              "d",
                                              "rho_p",
                                              "mu",
                                              "flow_index",
                                              "seed",
                                              "cells_per_diameter",
                                              "ptc",
                                              "ptc_se",
                                              "status",
                                              "n1",
                                              "n3",
                                              "jammed",
                                              "jam_time",
                                              "inserted",
                                              "split",
                                              "split_end",
                                              "mean_velocity",
                                              "branch_velocity"};

/// MPI ranks of a figure run (size 1: none, or not started under mpirun).
struct Ranks {
  int rank = 0, size = 1;
  std::vector<std::string> argv;  ///< the command line, run again by worker processes
};

/// Figure 6.7's rows: one per counter-1 crossing (fate 0 unresolved, 1 branch, 2 main slot).
const std::vector<std::string> crossing_columns{"case",   "beta",  "re_s",  "mu",  "seed", "ptc",
                                                "ptc_se", "split", "order", "id",  "t",    "y",
                                                "z",      "vx",    "vy",    "fate"};

int run_figure(const std::string& f, const Case& base, int seeds, int jobs, const std::filesystem::path& out,
               bool plot, Ranks ranks) {
  const auto cases = figure_cases(f, base, seeds);
  const bool crossings = f == "6.7";
  io::SweepSpec spec;
  spec.columns = crossings ? crossing_columns : figure_columns;
  spec.cases = cases.size();
  spec.base_seed = 0;
  const std::filesystem::path case_dir = out / ("figure_" + f + "_cases");
  const io::SweepFunction fn = [&](const io::SweepCase& sc) -> io::SweepRows {
    const Case& k = cases[sc.index];
    char name[32];
    std::snprintf(name, sizeof name, "case_%03zu", sc.index);
    const Outcome o = run_case(k, case_dir / name);
    std::fprintf(
        stderr,
        "figure %s case %zu: beta %g Re_s %g d/W2 %g theta %g c %g d %g rho_p %g %s seed %d: PTC %.4g "
        "(%s, n3 %lld)%s, %.1f s CPU, %ld steps\n",
        f.c_str(), sc.index, k.beta, k.re_s, k.d_over_w2, k.theta_deg, k.c, k.d, k.rho_p, k.rheology.c_str(),
        k.seed, o.ptc.ptc, status_name(o.ptc.status), o.ptc.n3, o.jammed ? ", jammed" : "", o.cpu, o.steps);
    if (crossings) {
      io::SweepRows rows;
      for (std::size_t i = 0; i < o.crossings.size(); ++i) {
        const auto& x = o.crossings[i];
        rows.push_back({static_cast<double>(sc.index), k.beta, k.re_s, k.mu, static_cast<double>(k.seed),
                        o.ptc.ptc, o.ptc.standard_error, o.split, static_cast<double>(i),
                        static_cast<double>(x.id), x.time, x.position[1], x.position[2], x.velocity[0],
                        x.velocity[1], static_cast<double>(static_cast<int>(x.fate))});
      }
      return rows;
    }
    return {{static_cast<double>(sc.index),
             k.beta,
             k.re_s,
             k.d_over_w2,
             k.theta_deg,
             k.c,
             k.d,
             k.rho_p,
             k.rheology == "power-law" ? k.K : k.mu,
             k.rheology == "power-law" ? k.n : 1.0,
             static_cast<double>(k.seed),
             static_cast<double>(k.cells_per_d),
             o.ptc.ptc,
             o.ptc.standard_error,
             static_cast<double>(static_cast<int>(o.ptc.status)),
             static_cast<double>(o.ptc.n1),
             static_cast<double>(o.ptc.n3),
             o.jammed ? 1.0 : 0.0,
             o.jam_time,
             static_cast<double>(o.inserted),
             o.split,
             o.split_end,
             o.mean_velocity,
             o.branch_velocity}};
  };
  const std::filesystem::path csv = out / ("figure_" + f + ".csv");
  int status = 0;
  const bool root = ranks.rank == 0;
#ifdef PROPPANT_HAVE_MPI
  if (ranks.size > 1) {
    const auto report = io::run_sweep_mpi(spec, fn);
    if (root) report.write(csv, std::cerr);
    status = report.exit_status();
  } else
#endif
  {
    io::SweepOptions opt;
    opt.processes = jobs;
    opt.argv = ranks.argv;
    const auto report = io::run_sweep(spec, fn, opt);
    report.write(csv, std::cerr);
    status = report.exit_status();
  }
  if (root && plot && !io::in_sweep_worker())
    io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) /
                            (crossings ? "plot_figure_6_7.py" : "plot_figure.py"),
                        csv);
  return status;
}

int run(int argc, char** argv) {
  Case k;
  std::string out_dir = ".", figure = "";
  int seeds = 0, jobs = 1;
  bool no_plot = false;
  proppant::examples::Args args("example_09_branched_slot",
                                "particle transport coefficient of a branched slot (chapter 6)");
  args.real("--beta", k.beta, "fraction of the fluid entering the branch", 1e-4, 0.9)
      .real("--re-s", k.re_s, "slot Reynolds number (6.9); above 2800 turbulent (k-epsilon, Newtonian only)",
            1.0, 1e4)
      .real("--d-over-w2", k.d_over_w2, "particle diameter / branch width", 0.05, 1.0)
      .real("--theta-deg", k.theta_deg, "branch angle [deg]", 15.0, 135.0)
      .choice("--rheology", k.rheology, {"newtonian", "power-law"}, "fluid")
      .real("--n", k.n, "power-law flow index", 0.05, 1.95)
      .real("--K", k.K, "power-law consistency [Pa s^n]", 1e-6, 1e3)
      .real("--c", k.c, "volume concentration of the insertion (6.7)", 0.0, 0.4)
      .real("--d", k.d, "particle diameter [m]", 1e-5, 1e-2)
      .real("--rho-p", k.rho_p, "particle density [kg/m^3]", 1.0, 2e4)
      .real("--mu", k.mu, "Newtonian viscosity [Pa s]", 1e-6, 1e3)
      .integer("--seed", k.seed, "insertion seed", 0, 1000000)
      .real("--t-end", k.t_end, "simulated time [s]", 1e-4, 100.0)
      .real("--sample", k.sample, "counter sampling interval [s]", 1e-5, 1.0)
      .integer("--cells-per-diameter", k.cells_per_d, "fluid cells per particle diameter", 1, 64)
      .flag("--lubrication", k.lubrication, "add the sub-grid lubrication correction")
      .choice("--figure", figure,
              {"6.3", "6.4", "6.5", "6.7", "6.8", "6.9", "6.10", "6.11", "6.12", "6.13", "6.14", "6.15",
               "6.16", "all", "tiny"},
              "run a figure's cases instead of one run")
      .integer("--seeds", seeds, "seeds per case of a figure (0: the figure's own)", 0, 100)
      .integer("--jobs", jobs, "worker processes for a figure (without mpirun)", 1, 256)
      .flag("--no-plot", no_plot, "skip the PNG")
      .text("--out", out_dir, "output directory");
  args.parse(argc, argv);
  if (k.re_s > turbulent_re_s && k.rheology != "newtonian")
    throw proppant::examples::UsageError("option --re-s: " + std::to_string(k.re_s) + " with --rheology " +
                                         k.rheology +
                                         "; expected [1, 2800] (the turbulent cases are Newtonian)");
  const std::filesystem::path out = out_dir;
  if (!io::in_sweep_worker()) std::filesystem::create_directories(out);
  if (!figure.empty()) {
    Ranks ranks;
    ranks.argv.assign(argv, argv + argc);
#ifdef PROPPANT_HAVE_MPI
    std::optional<io::MpiSession> mpi;
    if (!io::in_sweep_worker()) {
      mpi.emplace(argc, argv);
      ranks.rank = mpi->rank();
      ranks.size = mpi->size();
      if (ranks.size > 1 && jobs > 1)
        throw proppant::examples::UsageError(
            "option --jobs: " + std::to_string(jobs) + " with " + std::to_string(ranks.size) +
            " MPI ranks; expected --jobs 1 under mpirun (the ranks are the workers)");
    }
#endif
    if (figure != "all") return run_figure(figure, k, seeds, jobs, out, !no_plot, ranks);
    int status = 0;
    for (const char* f : {"6.3", "6.4", "6.7", "6.8", "6.10", "6.12", "6.13", "6.14", "6.15", "6.16"})
      status |= run_figure(f, k, seeds, jobs, out, !no_plot, ranks);
    return status;
  }
  const Outcome o = run_case(k, out);
  {
    io::CsvWriter sm(out / "run_summary.csv",
                     {"beta", "re_s", "cells_per_diameter", "cells", "t_end", "steps", "inserted", "split",
                      "split_end", "ptc", "ptc_se", "status", "n1", "n3", "jammed", "cpu_s", "wall_s"});
    sm.row({k.beta, k.re_s, static_cast<double>(k.cells_per_d), static_cast<double>(o.cells), k.t_end,
            static_cast<double>(o.steps), static_cast<double>(o.inserted), o.split, o.split_end, o.ptc.ptc,
            o.ptc.standard_error, static_cast<double>(static_cast<int>(o.ptc.status)),
            static_cast<double>(o.ptc.n1), static_cast<double>(o.ptc.n3), o.jammed ? 1.0 : 0.0, o.cpu,
            o.wall});
  }
  std::cout << "branched slot: beta " << k.beta << ", Re_s " << k.re_s << ", d/W2 " << k.d_over_w2
            << ", theta " << k.theta_deg << ", " << k.rheology << ", seed " << k.seed << ", " << k.cells_per_d
            << " cells/d (" << o.cells << " cells), t_end " << k.t_end << " s: " << o.steps << " steps, "
            << o.inserted << " inserted, split " << o.split << " (time average of the fluid faces; "
            << o.split_end << " at the end)\n"
            << "PTC " << o.ptc.ptc << " +- " << o.ptc.standard_error << " (" << status_name(o.ptc.status)
            << "; " << o.ptc.note << "), n1 " << o.ptc.n1 << ", n3 " << o.ptc.n3
            << (o.jammed ? ", jammed" : ", not jammed") << "\n"
            << "steps set by: fluid Courant " << o.limit_count[0] << ", max_time_step " << o.limit_count[1]
            << ", particle Courant " << o.limit_count[2] << "; CG iterations: pressure "
            << o.pressure_iterations << ", momentum " << o.momentum_iterations << "\n"
            << "CPU " << o.cpu << " s, wall " << o.wall << " s\n";
  if (!no_plot) io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", out);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
