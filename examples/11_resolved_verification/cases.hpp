#pragma once
// The verification cases of the resolved coupling (issue 11, "Verification" items 2-5), as
// functions of the scheme and the resolution, shared by the ctests (tests/coupling/*.test.cpp,
// small sizes) and example_11_resolved_verification (full sizes, CSV + PNG).
//
// Every case is a slot: two no-slip walls normal to z at z = 0 and z = W, periodic in x and y
// (lateral period L), unit viscosity and density (mu = rho_f = 1), Stokes flow (Re <= 1e-2).
// The sphere is either held (dem::Fixed: its velocity and angular velocity stay as given and
// the scheme imposes them; the force is the quasi-steady Stokes drag of that configuration) or
// free. Numbers measured with these functions are in docs/validation.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "proppant/coupling.hpp"
#include "proppant/solver.hpp"

namespace proppant::verification {

/// Faxen's series for a sphere midway between two parallel walls, translating parallel to them
/// (Happel & Brenner 1965; shared/reference/wall_corrections.md): F / (3 pi mu d U), L = d / W.
inline double faxen_two_walls(double L) {
  return 1.0 / (1.0 - 1.004 * L + 0.418 * L * L * L + 0.21 * L * L * L * L - 0.169 * std::pow(L, 5));
}

/// Brenner (1961), Chem. Eng. Sci. 16:242-251, eq. (2.19): drag on a sphere moving normal to a
/// plane wall, F = 6 pi mu a U lambda, cosh(alpha) = h / a (h centre to wall).
inline double brenner_normal(double h_over_a) {
  const double al = std::acosh(h_over_a);
  double s = 0.0;
  for (int n = 1; n < 2000; ++n) {
    const double dn = n;
    const double num = 2.0 * std::sinh((2 * dn + 1) * al) + (2 * dn + 1) * std::sinh(2 * al);
    const double den =
        4.0 * std::pow(std::sinh((dn + 0.5) * al), 2) - std::pow((2 * dn + 1) * std::sinh(al), 2);
    const double term = dn * (dn + 1) / ((2 * dn - 1) * (2 * dn + 3)) * (num / den - 1.0);
    s += term;
    if (std::abs(term) < 1e-16 * std::abs(s)) break;
  }
  return 4.0 / 3.0 * std::sinh(al) * s;
}

/// The slot: walls normal to z (optionally moving in their own plane, for simple shear),
/// periodic in x and y. The DEM sees the same box (plane walls at z = 0 and W).
struct Slot : geometry::Box {
  Slot(Vec3 lengths, std::array<Index, 3> cells, Vec3 bottom_velocity = Vec3::Zero(),
       Vec3 top_velocity = Vec3::Zero())
      : geometry::Box(
            {lengths,
             cells,
             {geometry::BoxAxis::periodic, geometry::BoxAxis::periodic, geometry::BoxAxis::walls}}) {
    if (bottom_velocity.squaredNorm() > 0.0 || top_velocity.squaredNorm() > 0.0) {
      moving_.set(cfd::make_face(2, 0), cfd::MovingWall{bottom_velocity});
      moving_.set(cfd::make_face(2, 1), cfd::MovingWall{top_velocity});
    } else {
      moving_.set_axis(2, cfd::NoSlipWall{});
    }
  }
  static constexpr std::string_view name() { return "Slot"; }
  const cfd::BoxBoundary& boundary() const { return moving_; }

 private:
  cfd::BoxBoundary moving_;
};

/// The periodic cube (fluid periodic on every axis, the DEM open: the sphere is held).
struct ArrayCell : geometry::Box {
  using geometry::Box::Box;
  static constexpr std::string_view name() { return "ArrayCell"; }
  dem::Domain dem_domain() const { return dem::Domain(params().origin, params().origin + params().lengths); }
};

template <class Scheme>
using SlotSolver = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, Scheme, Slot>;

/// Solver parameters of a Stokes case: unit density, no gravity, DEM step = fluid step.
template <class Scheme>
typename SlotSolver<Scheme>::Params stokes_params(double dt, bool lubrication) {
  typename SlotSolver<Scheme>::Params p;
  p.flow.density = 1.0;
  p.flow.max_time_step = dt;
  p.dem.time_step = dt;
  p.dem.gravity = Vec3::Zero();
  p.dem.time_step_check = dem::TimeStepCheck::allow_unsafe;
  p.lubrication.enabled = lubrication;
  return p;
}

inline dem::Material unit_material(double density) {
  dem::Material m;
  m.density = density;
  return m;
}

// ---- item 2: a sphere towed midway between two walls (Faxen) --------------------------------
struct WallDrag {
  double k = 0.0;         ///< F / (3 pi mu d U), the scheme's force, at lateral period L
  double gradient = 0.0;  ///< the mean pressure gradient that holds the net flux at zero [Pa/m]
  double d_over_h = 0.0;  ///< cells per diameter
  Index cells = 0;        ///< grid cells
};

/// A sphere of diameter d = d_over_w W (W = 1) held midway between the walls and translating at
/// U along x; lateral period L = lateral_over_w W; d / h = cells_per_d (W / h rounded, d set
/// from it). The net flux along x is held at zero (FlowRateControl): in the unbounded slot the
/// flux through any cross-section vanishes (div u = 0 with the fluid at rest far away).
/// Defaults: t_end = 0.6 W^2 / nu (K within 1e-3 of its t = 1 value), dt = 0.01 W^2 / nu.
/// Frame::sphere is the same Stokes problem seen from the sphere (Galilean): the sphere at rest,
/// the walls moving at -U, the mean velocity over all faces -U. Both frames give the same drag
/// (FictitiousDomain to 1e-12 in the field since its near-1 fractions are snapped to 1;
/// docs/coupling.md).
enum class Frame { lab, sphere };

template <class Scheme>
WallDrag towed_between_walls(double cells_per_d, double d_over_w, double lateral_over_w, double t_end = 0.6,
                             double dt = 0.01, Frame frame = Frame::lab,
                             typename Scheme::Params scheme = {}) {
  const Index nw = static_cast<Index>(std::lround(cells_per_d / d_over_w));
  const Index nl = static_cast<Index>(std::lround(lateral_over_w * static_cast<double>(nw)));
  const double h = 1.0 / static_cast<double>(nw), d = d_over_w, U = 1e-2;
  const bool lab = frame == Frame::lab;
  const Vec3 wall = lab ? Vec3::Zero() : Vec3(-U, 0, 0);
  Slot slot(Vec3(nl * h, nl * h, 1.0), {nl, nl, nw}, wall, wall);
  auto params = stokes_params<Scheme>(dt, false);
  params.coupling = scheme;
  SlotSolver<Scheme> s(slot, rheology::Newtonian({1.0}), {unit_material(1.0)}, params);
  s.flow().set_drive(cfd::FlowRateControl{0, lab ? 0.0 : -U});
  if (!lab) s.flow().velocity(0).fill(-U);
  dem::ParticleSpec sp;
  sp.position = Vec3(0.5 * nl * h, 0.5 * nl * h, 0.5);
  sp.radius = 0.5 * d;
  sp.velocity = lab ? Vec3(U, 0, 0) : Vec3::Zero();
  s.add_particle(sp, dem::Fixed{});
  while (s.time() < t_end * (1 - 1e-12)) s.step();
  WallDrag r;
  r.k = -s.particles().external_force[0].x() / (3.0 * pi * d * U);  // drag along -x in both frames
  r.gradient = s.flow().driving_pressure_gradient().x();
  r.d_over_h = d / h;
  r.cells = nl * nl * nw;
  return r;
}

/// The periodic images of the sphere (a lattice of the slot's far field, a 2D potential dipole
/// decaying like 1 / r^2) raise the drag by c (W / L)^2: measured with DirectForcing at
/// d/W = 0.3, 8 cells/D, K = 1.949 / 1.684 / 1.586 / 1.509 / 1.484 / 1.466 at L/W = 1 / 1.5 / 2 /
/// 3 / 4 / 6, fitted by K = 1.452 + 0.516 (W/L)^2 (the pairs 3-6 and 4-6 give the same c).
/// So K of the unbounded slot is extrapolated from L and 1.5 L: K = K_2 + (K_2 - K_1) / 1.25.
struct FaxenDrag {
  WallDrag narrow, wide;  ///< at L and 1.5 L
  double k = 0.0;         ///< extrapolated to an unbounded slot
  double faxen = 0.0;     ///< Faxen's series at this d / W
  double error() const { return k / faxen - 1.0; }
};

template <class Scheme>
FaxenDrag faxen_drag(double cells_per_d, double d_over_w, double lateral_over_w = 2.0, double t_end = 0.6,
                     double dt = 0.01, Frame frame = Frame::lab, typename Scheme::Params scheme = {}) {
  FaxenDrag r;
  r.narrow = towed_between_walls<Scheme>(cells_per_d, d_over_w, lateral_over_w, t_end, dt, frame, scheme);
  r.wide = towed_between_walls<Scheme>(cells_per_d, d_over_w, 1.5 * lateral_over_w, t_end, dt, frame, scheme);
  // K(L) = K + c / L^2 at L and 1.5 L: K = K_wide + (K_wide - K_narrow) / (1.5^2 - 1).
  r.k = r.wide.k + (r.wide.k - r.narrow.k) / 1.25;
  r.faxen = faxen_two_walls(d_over_w);
  return r;
}

// ---- item 3: rotation --------------------------------------------------------------------------
struct ShearSpin {
  double spin_over_half_shear = 0.0;  ///< omega_y / (gamma_dot / 2)
  double lateral_drift = 0.0;         ///< |v_p| / (gamma_dot a) (0 by symmetry)
};

/// A free sphere (density ratio rho_p / rho_f = density, no gravity) at the centre of a simple
/// shear u_x = gamma_dot (z - W/2) between walls moving at -+ gamma_dot W / 2 (W = 1,
/// gamma_dot = 1, Re = gamma_dot a^2 / nu <= 1e-2); the flow starts from the linear profile and
/// the sphere at rest. Returns its spin against gamma_dot / 2 (Stokes: a torque-free sphere
/// rotates with half the vorticity; omega_y = +gamma_dot / 2 for u_x = gamma_dot z).
template <class Scheme>
ShearSpin free_sphere_in_shear(double cells_per_d, double d_over_w, double lateral_over_w, double density,
                               double t_end, double dt) {
  const Index nw = static_cast<Index>(std::lround(cells_per_d / d_over_w));
  const Index nl = static_cast<Index>(std::lround(lateral_over_w * static_cast<double>(nw)));
  const double h = 1.0 / static_cast<double>(nw), gamma = 1.0, a = 0.5 * d_over_w;
  Slot slot(Vec3(nl * h, nl * h, 1.0), {nl, nl, nw}, Vec3(-0.5 * gamma, 0, 0), Vec3(0.5 * gamma, 0, 0));
  SlotSolver<Scheme> s(slot, rheology::Newtonian({1.0}), {unit_material(density)},
                       stokes_params<Scheme>(dt, false));
  auto& u = s.flow().velocity(0);
  const auto& g = s.flow().grid();
  for (Index k = 0; k < u.nz(); ++k)
    for (Index j = 0; j < u.ny(); ++j)
      for (Index i = 0; i < u.nx(); ++i) u(i, j, k) = gamma * (g.face_centre(0, i, j, k).z() - 0.5);
  dem::ParticleSpec sp;
  sp.position = Vec3(0.5 * nl * h, 0.5 * nl * h, 0.5);
  sp.radius = a;
  s.add_particle(sp);
  while (s.time() < t_end * (1 - 1e-12)) s.step();
  ShearSpin r;
  r.spin_over_half_shear = s.particles().angular_velocity[0].y() / (0.5 * gamma);
  r.lateral_drift = s.particles().velocity[0].norm() / (gamma * a);
  return r;
}

// ---- item 4: a sphere approaching a wall (Brenner), with the lubrication correction -----------
struct WallApproach {
  double lambda = 0.0;       ///< F / (6 pi mu a U), resisting the approach (scheme + lubrication)
  double lubrication = 0.0;  ///< the lubrication correction's share of lambda
  double brenner = 0.0;      ///< Brenner's (1961) lambda at this gap
  double error() const { return lambda / brenner - 1.0; }
};

/// A sphere of diameter d = W / w_over_d (W = 1) held with its surface gap_over_a * a above the
/// bottom wall and moving towards it at U (Re = 1e-4), lateral period lateral_over_d * d,
/// d / h = cells_per_d. The far wall and the images change lambda little: near the bottom wall
/// the sphere's far field is a wall-bounded force dipole (Blake 1971) decaying like r^-3.
/// The lubrication correction (coupling/lubrication.hpp, calibrated per scheme) on or off.
template <class Scheme>
WallApproach approach_wall(double cells_per_d, double gap_over_a, bool lubrication, double w_over_d = 4.0,
                           double lateral_over_d = 4.0, double t_end = 0.3, double dt = 0.01) {
  const Index nw = static_cast<Index>(std::lround(cells_per_d * w_over_d));
  const Index nl = static_cast<Index>(std::lround(cells_per_d * lateral_over_d));
  const double d = 1.0 / w_over_d, a = 0.5 * d, h = d / cells_per_d, U = 1e-3;
  Slot slot(Vec3(nl * h, nl * h, nw * h), {nl, nl, nw});
  SlotSolver<Scheme> s(slot, rheology::Newtonian({1.0}), {unit_material(1.0)},
                       stokes_params<Scheme>(dt, lubrication));
  dem::ParticleSpec sp;
  sp.position = Vec3(0.5 * nl * h, 0.5 * nl * h, a * (1.0 + gap_over_a));
  sp.radius = a;
  sp.velocity = Vec3(0, 0, -U);
  s.add_particle(sp, dem::Fixed{});
  while (s.time() < t_end * (1 - 1e-12)) s.step();
  WallApproach r;
  const double stokes = 6.0 * pi * a * U;
  r.lambda = s.particles().external_force[0].z() / stokes;
  if (lubrication)
    r.lubrication =
        s.lubrication().wall_force(1.0, a, gap_over_a * a, Vec3(0, 0, 1), sp.velocity).z() / stokes;
  r.brenner = brenner_normal(1.0 + gap_over_a);
  return r;
}

/// Torque on a held sphere of radius a_cells h spun at omega = 1 about z in a periodic cube of
/// n^3 cells (L = 1), in units of 8 pi mu a^3 omega (negative: resistive); t = 1 = L^2 / nu.
template <class Scheme>
double spun_in_periodic_cell(Index n, double a_cells, double dt = 0.01) {
  using Solver = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, Scheme, ArrayCell>;
  const double a = a_cells / static_cast<double>(n);
  ArrayCell cell({Vec3(1, 1, 1),
                  {n, n, n},
                  {geometry::BoxAxis::periodic, geometry::BoxAxis::periodic, geometry::BoxAxis::periodic}});
  typename Solver::Params p;
  p.flow.density = 1.0;
  p.flow.max_time_step = dt;
  p.dem.time_step = dt;
  p.dem.gravity = Vec3::Zero();
  p.dem.time_step_check = dem::TimeStepCheck::allow_unsafe;
  p.lubrication.enabled = false;
  Solver s(cell, rheology::Newtonian({1.0}), {unit_material(1.0)}, p);
  dem::ParticleSpec sp;
  sp.position = Vec3(0.5, 0.5, 0.5);
  sp.radius = a;
  sp.angular_velocity = Vec3(0, 0, 1);
  s.add_particle(sp, dem::Fixed{});
  while (s.time() < 1.0 - 1e-12) s.step();
  return s.particles().external_torque[0].z() / (8.0 * pi * a * a * a);
}

// ---- item 5: a neutrally buoyant sphere in plane Poiseuille flow ----------------------------
struct PoiseuilleSphere {
  double u_over_umax = 0.0;  ///< the sphere's velocity along the flow / centre-line velocity
  double faxen = 0.0;        ///< small-sphere Faxen limit 1 - (2y/H)^2 - (d/H)^2 / 3 (upper bound)
  double lateral = 0.0;      ///< its wall-normal velocity / U_max (migration; ~0 in Stokes flow)
};

/// A free sphere of the fluid's density (no gravity), diameter d = d_over_h_slot H (H = W = 1),
/// released at rest with its centre y_over_h H from the mid-plane in the plane Poiseuille flow
/// u = 4 U_max z (H - z) / H^2 (driven by the mean gradient G = 8 mu U_max / H^2, started from
/// the profile), U_max = 1e-2 (Re = U_max d / nu <= 5e-3), lateral period 1.5 H; dt <= tau_p / 10
/// (tau_p = rho_p d^2 / (18 mu), DirectForcing's bound for the held force). Returns its velocity
/// at t_end against Faxen's small-sphere limit (seed 3.2; shared/reference/wall_corrections.md),
/// which the walls lower further as d/H grows.
template <class Scheme>
PoiseuilleSphere sphere_in_poiseuille(double cells_per_d, double d_over_h_slot, double y_over_h,
                                      double t_end = 0.06) {
  const Index nw = static_cast<Index>(std::lround(cells_per_d / d_over_h_slot));
  const Index nl = static_cast<Index>(std::lround(1.5 * static_cast<double>(nw)));
  const double h = 1.0 / static_cast<double>(nw), d = d_over_h_slot, umax = 1e-2;
  const double dt = std::min(0.1 * d * d / 18.0, 0.25 * h / umax);
  Slot slot(Vec3(nl * h, nl * h, 1.0), {nl, nl, nw});
  SlotSolver<Scheme> s(slot, rheology::Newtonian({1.0}), {unit_material(1.0)},
                       stokes_params<Scheme>(dt, false));
  s.flow().set_drive(cfd::MeanPressureGradient{Vec3(8.0 * umax, 0, 0)});
  auto& u = s.flow().velocity(0);
  const auto& g = s.flow().grid();
  for (Index k = 0; k < u.nz(); ++k)
    for (Index j = 0; j < u.ny(); ++j)
      for (Index i = 0; i < u.nx(); ++i) {
        const double z = g.face_centre(0, i, j, k).z();
        u(i, j, k) = (z > 0.0 && z < 1.0) ? 4.0 * umax * z * (1.0 - z) : 0.0;
      }
  dem::ParticleSpec sp;
  sp.position = Vec3(0.5 * nl * h, 0.5 * nl * h, 0.5 + y_over_h);
  sp.radius = 0.5 * d;
  s.add_particle(sp);
  while (s.time() < t_end * (1 - 1e-12)) s.step();
  PoiseuilleSphere r;
  r.u_over_umax = s.particles().velocity[0].x() / umax;
  r.lateral = s.particles().velocity[0].z() / umax;
  r.faxen = 1.0 - 4.0 * y_over_h * y_over_h - d * d / 3.0;
  return r;
}

}  // namespace proppant::verification
