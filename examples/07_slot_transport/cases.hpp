#pragma once
// One resolved CFD-DEM run of example 07 (chapter 3): a single particle or many particles in the
// periodic slot (geometry::Slot), or many in the fully periodic uniform-flow box
// (geometry::UniformFlow), Newtonian or power-law, with or without gravity. Every figure of the
// study is a list of CaseSpec run through io/sweep.hpp; run_case() depends only on its CaseSpec,
// so the gathered CSV files are byte-identical for any worker count.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <tuple>
#include <vector>

#include "proppant/correlations/liu_settling.hpp"
#include "proppant/correlations/slip.hpp"
#include "proppant/correlations/slot_model.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/geometry/slot.hpp"
#include "proppant/geometry/uniform_flow.hpp"
#include "proppant/rheology/power_law.hpp"
#include "proppant/solver.hpp"

namespace slot07 {
using namespace proppant;

enum class Kind { single, multi, uniform };

/// One run. Defaults: the dissertation's multi-particle case of Figure 3.8 (Re_s 1000, c 0.15,
/// d/W 0.1, d 0.4 mm, water), 6 cells per diameter, 0.1 s simulated.
struct CaseSpec {
  Kind kind = Kind::multi;
  double d_over_w = 0.1, c = 0.15;
  int seed = 1;
  double re = 1000.0;           // Re_s (3.5) in the slot, Re_p (3.15) in the uniform box
  double consistency = 1.0e-3;  // mu [Pa s] or K [Pa s^n]
  double flow_index = 1.0;      // n
  double diameter = 4.0e-4;     // d [m]
  double rho_p = 2650.0;        // [kg/m^3]
  double youngs = 5.0e6;        // E [Pa] (dem::Material's default)
  double poisson = 0.45;        // nu
  double leak = 0.0;            // fluid-loss velocity a (3.9) through each wall [m/s]
  double y0_over_d = -1.0;      // single: centre height above the wall y = 0 in d (< 0: centre plane)
  double min_shear_rate = 1.0;  // power law: the low-shear cut-off [1/s] (run_slot: the slot's)
  bool gravity = false;         // settling along -z while transported (beyond the dissertation)
  bool lubrication = true;      // the solver's sub-grid lubrication (false: as the dissertation)
  double t_end = 0.1;           // simulated time [s]
  int cells_per_d = 6;
  // Target Courant number of the fluid step (max sum_a |u_a| dt / h_a) and the particles' limit
  // (max |v_p| dt / h) of the coupling interval. 0.7 rather than the engines' 0.5: 28 % fewer
  // steps, <u_p>/<u_f> moved by 5e-4 (d/W 0.1, c 0.15, 8 cells/d, 0.01 s; docs/performance.md).
  double cfl = 0.7;
  double average_from = 0.5;      // time averages over [average_from t_end, t_end]
  std::vector<double> snapshots;  // multi: times of the Figure 3.8 / 3.9 snapshots [s]
};

/// A particle snapshot (Figure 3.8) and the 9-bin concentration (Figure 3.9) at time t.
struct Snapshot {
  double t = 0.0;
  std::vector<double> y_over_w, up_over_u, x_over_d, z_over_d;  // per particle
  std::vector<double> bins;                                     // 9 bins across y: c per bin
};

struct CaseResult {
  double c_real = 0.0, particles = 0.0, steps = 0.0, cpu_s = 0.0;
  double up_over_uf = 0.0;    // <u_p,x> / <u_f>, <u_f> = U / (1 - c)
  double up_over_u = 0.0;     // <u_p,x> / U, U = <u_f>(1 - c) the modified mean velocity
  double up_over_umax = 0.0;  // <u_p,x> / u_max (single: against Faxen)
  double faxen = 0.0;         // single: Faxen's free-sphere value u(y) - u_max (d/W)^2 / 3, over u_max
  double u_modified = 0.0;    // U [m/s]
  double settling = 0.0;      // gravity: -<u_p,z> relative to the mixture's z flux [m/s]
  double uf_measured = 0.0;   // gravity: the measured bulk x velocity / (1 - c) [m/s]
  double max_speed = 0.0;     // the largest particle speed over the run / U
  std::vector<std::pair<double, double>> transient;  // (t, mean u_p,x / U)
  std::vector<Snapshot> snaps;
};

namespace detail {

inline dem::Material material(const CaseSpec& s) {
  dem::Material m;
  m.density = s.rho_p;
  m.youngs_modulus = s.youngs;
  m.poisson_ratio = s.poisson;
  return m;
}

/// The fluid model: Newtonian mu, or power law (K, n) with the slot's low-shear cut-off
/// (geometry::Slot::power_law_min_shear_rate: 1e-3 u_max / B, which leaves the profile (3.1)
/// and its centre velocity (3.10) intact; tests/geometry/slot_power_law.test.cpp). The
/// lubrication correction takes the film's viscosity at the film's shear rate |v_rel| / gap
/// (ResolvedSolver::film_viscosity), not the cut-off's. Until 2026-12-15 the cut-off was u_max / B,
/// because the correction then took the viscosity at zero shear; that made the core Newtonian
/// and the centre velocity 1.125 u_max (Figure 3.5's u_p / u_max > 1).
template <class R>
R fluid(const CaseSpec& s);
template <>
inline rheology::Newtonian fluid<rheology::Newtonian>(const CaseSpec& s) {
  return rheology::Newtonian({s.consistency});
}
template <>
inline rheology::PowerLaw fluid<rheology::PowerLaw>(const CaseSpec& s) {
  rheology::PowerLaw::Params p;
  p.consistency = s.consistency;
  p.flow_index = s.flow_index;
  p.min_shear_rate = s.min_shear_rate;
  return rheology::PowerLaw(p);
}

template <class R, class G>
using SolverOf = ResolvedSolver<R, dem::HertzMindlin, coupling::DirectForcing<>, G>;

template <class S, class R, class G>
S make_solver(const G& g, const CaseSpec& s, double fluid_density) {
  typename S::Params p;
  p.flow.density = fluid_density;
  p.flow.max_time_step = 1e-3;  // the Courant number (s.cfl) limits the step below this
  // Power law: at most 0.5 (at 0.7 the d/W 0.1, c 0.15, n 0.2 case of Figure 3.14 passed the
  // monitor's Courant limit 1.0 at step 32: the shear-thinning viscosity lets the velocity jump).
  const double cfl = s.flow_index != 1.0 ? std::min(s.cfl, 0.5) : s.cfl;
  p.flow.cfl = cfl;               // fluid: max sum_a |u_a| dt / h_a
  p.interval.particle_cfl = cfl;  // particles: max |v_p| dt / h
  const dem::Material m = material(s);
  const double r = 0.5 * s.diameter;
  // 0.8 x the DEM's own limit 0.2 min(Rayleigh, Hertz) (the Rayleigh time is the smaller here).
  p.dem.time_step = 0.8 * 0.2 * dem::rayleigh_time(r, m.density, m.shear_modulus(), m.poisson_ratio);
  p.dem.gravity = s.gravity ? Vec3(0.0, 0.0, -gravity_acceleration) : Vec3::Zero();
  p.lubrication.enabled = s.lubrication;
  return S(g, fluid<R>(s), {m}, p);
}

inline std::vector<double> bins9(const std::vector<Vec3>& x, double r, double y0, double w, double lx,
                                 double lz) {
  std::vector<double> b(9, 0.0);
  const double vp = 4.0 / 3.0 * pi * r * r * r, vbin = lx * lz * w / 9.0;
  for (const Vec3& p : x) b[std::clamp(static_cast<int>((p.y() - y0) / w * 9.0), 0, 8)] += vp / vbin;
  return b;
}

/// Seed, run, average. `y0`, `w`: the y origin and width over which the profile is taken.
template <class S>
CaseResult run_solver(S& s, const CaseSpec& spec, const std::vector<Vec3>& centres, double U, double y0,
                      double w, const Vec3& lengths) {
  const double r = 0.5 * spec.diameter;
  for (const Vec3& x : centres) {
    dem::ParticleSpec ps;
    ps.position = x;
    ps.radius = r;
    ps.velocity = Vec3(U, 0.0, 0.0);
    s.add_particle(ps);
  }
  CaseResult out;
  out.u_modified = U;
  out.particles = static_cast<double>(centres.size());
  out.c_real = out.particles * 4.0 / 3.0 * pi * r * r * r / lengths.prod();
  std::size_t next_snap = 0;
  double sx = 0.0, sz = 0.0, sjz = 0.0, sbx = 0.0, wsum = 0.0, last_t = 0.0;
  const double t_avg = spec.average_from * spec.t_end;
  auto record = [&](const S& q, double t) {
    const auto& P = q.particles();
    double mx = 0.0, mz = 0.0;
    for (const auto& v : P.velocity) {
      mx += v.x();
      mz += v.z();
      out.max_speed = std::max(out.max_speed, v.norm() / U);
    }
    const double n = static_cast<double>(P.velocity.size());
    mx /= n;
    mz /= n;
    out.transient.emplace_back(t, mx / U);
    if (t >= t_avg && t > last_t) {  // time average over the last part, weighted by the step
      const double dt = t - last_t;
      sx += mx * dt;
      sz += mz * dt;
      sjz += q.flow().bulk_velocity(2) * dt;
      sbx += q.flow().bulk_velocity(0) * dt;
      wsum += dt;
    }
    last_t = t;
    while (next_snap < spec.snapshots.size() && t >= spec.snapshots[next_snap] - 1e-12) {
      Snapshot sn;
      sn.t = t;
      for (std::size_t i = 0; i < P.position.size(); ++i) {
        sn.y_over_w.push_back((P.position[i].y() - y0) / w);
        sn.up_over_u.push_back(P.velocity[i].x() / U);
        sn.x_over_d.push_back(P.position[i].x() / spec.diameter);
        sn.z_over_d.push_back(P.position[i].z() / spec.diameter);
      }
      sn.bins = bins9(P.position, r, y0, w, lengths.x(), lengths.z());
      out.snaps.push_back(std::move(sn));
      ++next_snap;
    }
  };
  auto obs = std::tuple{record};
  const std::clock_t c0 = std::clock();
  s.run(spec.t_end, obs);
  out.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  out.steps = static_cast<double>(s.steps());
  if (!(wsum > 0.0)) throw InvalidParameter("example 07: no step inside the averaging window; raise t_end");
  const double up = sx / wsum;
  out.up_over_u = up / U;
  out.up_over_uf = up / (U / (1.0 - out.c_real));
  // Settling relative to the zero-volume-flux frame: the particles' z velocity less the
  // mixture's (the grid mean of w, particle interiors included).
  out.settling = -(sz - sjz) / wsum;
  out.uf_measured = sbx / wsum / (1.0 - out.c_real);
  return out;
}

template <class R>
CaseResult run_slot(const CaseSpec& spec) {
  geometry::SlotParams gp;
  gp.particle_diameter = spec.diameter;
  gp.diameter_over_width = spec.d_over_w;
  gp.concentration = spec.kind == Kind::single ? 0.0 : spec.c;
  gp.slot_reynolds = spec.re;
  gp.cells_per_diameter = spec.cells_per_d;
  gp.consistency = spec.consistency;
  gp.flow_index = spec.flow_index;
  if (spec.leak > 0.0) {
    gp.inlet = geometry::SlotInlet::inflow_outflow;
    gp.leak_velocity = spec.leak;
  }
  const geometry::Slot slot(gp);
  using S = SolverOf<R, geometry::Slot>;
  CaseSpec fs = spec;
  fs.min_shear_rate = slot.power_law_min_shear_rate();
  S s = make_solver<S, R>(slot, fs, gp.fluid_density);
  s.flow().set_velocity([&](const Vec3& x) { return Vec3(slot.profile(x.y() - gp.origin.y()), 0, 0); });
  const double U = slot.modified_velocity(), w = slot.width();
  if (spec.gravity) {
    // Flow and gravity together: the mean gradients of the single-phase slot flow along x
    // (wall force balance (3.7)) and of the suspension's excess weight along z, so that the
    // mixture carries no net flux downwards (a closed fracture bottom); the x flux is measured.
    const double G = correlations::slot_pressure_gradient(U, w, spec.consistency, spec.flow_index);
    const double Gz = spec.c * (spec.rho_p - gp.fluid_density) * gravity_acceleration;
    s.flow().set_drive(cfd::MeanPressureGradient{Vec3(G, 0.0, Gz)});
  }
  std::vector<Vec3> centres;
  if (spec.kind == Kind::single) {
    const double y = spec.y0_over_d < 0.0 ? 0.5 * w : spec.y0_over_d * spec.diameter;
    const Vec3 lo = s.dem().domain().lo(), hi = s.dem().domain().hi();
    centres.push_back(Vec3(lo.x() + spec.diameter, y, 0.5 * (lo.z() + hi.z())));
  } else {
    Rng rng(static_cast<std::uint64_t>(spec.seed));
    centres = dem::seed_random(slot.seeding(), rng);
  }
  CaseResult out = run_solver(s, spec, centres, U, gp.origin.y(), w, slot.lengths());
  out.up_over_umax = out.up_over_u * U / slot.max_velocity();
  if (spec.kind == Kind::single) {
    const double y = centres[0].y() - gp.origin.y();
    out.faxen = slot.profile(y) / slot.max_velocity() - spec.d_over_w * spec.d_over_w / 3.0;
  }
  return out;
}

inline CaseResult run_uniform(const CaseSpec& spec) {
  geometry::UniformFlowParams gp;
  gp.particle_diameter = spec.diameter;
  gp.concentration = spec.c;
  gp.viscosity = spec.consistency;
  gp.particle_reynolds = spec.re;
  gp.cells_per_diameter = spec.cells_per_d;
  const geometry::UniformFlow box(gp);
  using S = SolverOf<rheology::Newtonian, geometry::UniformFlow>;
  S s = make_solver<S, rheology::Newtonian>(box, spec, gp.fluid_density);
  const double U = box.modified_velocity();
  s.flow().set_velocity([&](const Vec3&) { return Vec3(U, 0, 0); });
  Rng rng(static_cast<std::uint64_t>(spec.seed));
  const auto centres = dem::seed_random(box.seeding(), rng);
  const Vec3 L = box.lengths();
  return run_solver(s, spec, centres, U, gp.origin.y(), L.y(), L);
}

}  // namespace detail

/// Run one case (throws what the engines throw: InvalidParameter, InstabilityError).
inline CaseResult run_case(const CaseSpec& spec) {
  if (spec.kind == Kind::uniform) return detail::run_uniform(spec);
  if (spec.flow_index != 1.0) return detail::run_slot<rheology::PowerLaw>(spec);
  return detail::run_slot<rheology::Newtonian>(spec);
}

/// h (5.2), the analytic slot model (3.17) uniform (3.22), and Liu's settling (5.1) for a case.
inline double h_5_2(double c, double d_over_w) { return correlations::slip_ratio(c, d_over_w); }
inline double slot_model_3_17(double c, double d_over_w) {
  return correlations::slot_model_closed_form::uniform(c, d_over_w);
}
inline double liu_5_1(const CaseSpec& s) {
  correlations::ParticleInFluid p;
  p.particle_diameter = s.diameter;
  p.particle_density = s.rho_p;
  p.fluid_viscosity = s.consistency;
  return correlations::liu_settling_velocity(p, s.c, s.diameter / s.d_over_w);
}

}  // namespace slot07
