#pragma once
/// \file
/// Fully developed turbulent channel flow with a k-epsilon closure (the standard one with wall
/// functions, or the low-Re Launder-Sharma one): the verification case of the turbulence
/// policies (tests/cfd/turbulence*.test.cpp), with
/// the two closed-form references it is compared with.
///
///   - The log law u+ = ln(y+) / kappa + B, kappa = 0.41, B = 5.2 (the dissertation's constants,
///     (6.2)-(6.3); Pope, Turbulent Flows, 2000, section 7.1).
///   - Dean's (1978) skin-friction correlation for fully developed channel flow,
///     C_f = tau_w / (rho U_b^2 / 2) = 0.073 Re_m^(-1/4),  Re_m = 2 h U_b / nu,
///     valid for 6000 < Re_m < 6e5 (R. B. Dean, J. Fluids Eng. 100 (1978) 215-223; quoted by
///     Pope 2000, section 7.1).
///
/// The channel: walls normal to y at y = 0 and 2h, periodic along x and z, a few cells in x and z
/// (the RANS solution is uniform there), driven by FlowRateControl at a bulk velocity U_b; the
/// steady driving gradient G gives the friction velocity u_tau = sqrt(G h / rho) (the momentum
/// balance of the whole channel: 2 tau_w = 2 h G). Nondimensional set-up: h = 1, rho = 1,
/// nu = 1 / Re_tau,nominal, U_b given in units of the nominal u_tau = 1.

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/incompressible_flow.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/periodic_drive.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/cfd/turbulence/k_epsilon.hpp"
#include "proppant/core/error.hpp"
#include "proppant/rheology/concepts.hpp"
#include "proppant/rheology/newtonian.hpp"

namespace proppant::cfd {

/// The log law u+ = ln(y+) / kappa + B.
inline double log_law_velocity(double y_plus, double kappa = 0.41, double intercept = 5.2) {
  require_positive("log_law_velocity", "y_plus", y_plus);
  require_positive("log_law_velocity", "kappa", kappa);
  return std::log(y_plus) / kappa + intercept;
}

/// Dean's (1978) friction velocity [m/s] of a channel of half height h [m] at bulk velocity
/// U_b [m/s] and kinematic viscosity nu [m^2/s]: u_tau = U_b sqrt(0.073 Re_m^(-1/4) / 2).
inline double dean_friction_velocity(double bulk_velocity, double half_height, double kinematic_viscosity) {
  constexpr const char* who = "dean_friction_velocity";
  require_positive(who, "bulk_velocity", bulk_velocity);
  require_positive(who, "half_height", half_height);
  require_positive(who, "kinematic_viscosity", kinematic_viscosity);
  const double re_m = 2.0 * half_height * bulk_velocity / kinematic_viscosity;
  require_in_range(who, "Re_m = 2 h U_b / nu", re_m, 6000.0, 6e5);
  return bulk_velocity * std::sqrt(0.5 * 0.073 * std::pow(re_m, -0.25));
}

/// How the channel walls are represented.
enum class ChannelWalls {
  box,  ///< NoSlipWall box faces normal to y
  mask  ///< one layer of solid cells on each side of a y-periodic box (walls on cell faces)
};

/// Set-up of the periodic channel run.
struct TurbulentChannelCase {
  double friction_reynolds = 587.19;       ///< nominal Re_tau = u_tau h / nu (sets nu = 1 / Re_tau) [-]
  double bulk_velocity = 18.654;           ///< U_b in units of the nominal u_tau [-]
  Index cells_across = 20;                 ///< cells over the full height 2h
  Index cells_along = 3;                   ///< cells in x and in z (periodic)
  double length_along = 6.0;               ///< L_x = L_z in units of h
  double end_time = 150.0;                 ///< simulated time in h / u_tau
  double max_time_step = 0.05;             ///< upper bound on dt in h / u_tau
  double steady_tolerance = 1e-6;          ///< relative change of u_tau over 1 h/u_tau that counts as steady
  KEpsilon::Params closure{};              ///< the k-epsilon constants and wall-function variant
  ChannelWalls walls = ChannelWalls::box;  ///< box faces or solid cells
};

/// Result: the friction velocity and the mean profile of the lower half channel.
struct TurbulentChannelResult {
  double friction_velocity = 0.0;       ///< u_tau from the driving gradient [-]
  double wall_friction_velocity = 0.0;  ///< u_tau from the wall function's tau_w (lower wall mean)
  double first_cell_y_plus = 0.0;       ///< y+ of the first cell centre with the measured u_tau
  double end_time = 0.0;                ///< time reached [h/u_tau]
  long steps = 0;
  bool steady = false;               ///< u_tau changed by less than steady_tolerance over 1 h/u_tau
  std::vector<double> y_plus;        ///< cell centres of the lower half, wall units (measured u_tau)
  std::vector<double> u_plus;        ///< U / u_tau there
  std::vector<double> k_plus;        ///< k / u_tau^2 there
  std::vector<double> epsilon_plus;  ///< epsilon nu / u_tau^4 there
};

/// Run the periodic channel with the closure `model` (KEpsilon, LaunderSharmaKEpsilon; c.closure
/// then only sets the initial state's C_mu and kappa) to a steady state (or c.end_time) and
/// return u_tau and u+(y+). `fluid` must have the viscosity 1 / friction_reynolds at the wall
/// shear rate for u+ to mean what it says (a Newtonian fluid by default).
template <TurbulenceModel Model, rheology::Rheology Fluid = rheology::Newtonian>
requires TransportedTurbulence<Model> TurbulentChannelResult
run_turbulent_channel_with(const TurbulentChannelCase& c, Model model, std::optional<Fluid> fluid = {}) {
  constexpr const char* who = "run_turbulent_channel";
  require_positive(who, "friction_reynolds", c.friction_reynolds);
  require_positive(who, "bulk_velocity", c.bulk_velocity);
  if (c.cells_across < 2 || c.cells_across % 2 != 0)
    throw_invalid(who, "cells_across", static_cast<double>(c.cells_across), "even numbers >= 2");
  if (c.cells_along < 1) throw_invalid(who, "cells_along", static_cast<double>(c.cells_along), "[1, inf)");
  require_positive(who, "length_along", c.length_along);
  require_positive(who, "end_time", c.end_time);
  require_positive(who, "max_time_step", c.max_time_step);
  require_non_negative(who, "steady_tolerance", c.steady_tolerance);
  const double h = 1.0, rho = 1.0, nu = 1.0 / c.friction_reynolds;
  const bool masked = c.walls == ChannelWalls::mask;
  const Index ny = c.cells_across + (masked ? 2 : 0);
  const double hy = 2.0 * h / static_cast<double>(c.cells_across);
  const double y0 = masked ? -hy : 0.0;  // masked: the solid layers are the first and last cells
  const MacGrid grid({c.cells_along, ny, c.cells_along},
                     Vec3(c.length_along, hy * static_cast<double>(ny), c.length_along), Vec3(0.0, y0, 0.0));
  BoxBoundary bc;
  if (!masked) bc.set_axis(1, NoSlipWall{});
  SolidMask mask;
  if (masked) mask = SolidMask(grid, [&](const Vec3& x) { return std::min(x[1], 2.0 * h - x[1]); });
  FlowParams fp;
  fp.density = rho;
  fp.max_time_step = c.max_time_step;
  fp.momentum_tolerance = 1e-10;
  using Flow = IncompressibleFlow<Fluid, Model>;
  Fluid f = fluid ? *fluid : Fluid{};
  if constexpr (std::is_same_v<Fluid, rheology::Newtonian>)
    if (!fluid) f = rheology::Newtonian({rho * nu});
  Flow flow(grid, bc, f, fp, mask, std::move(model));
  flow.set_drive(FlowRateControl{0, c.bulk_velocity});
  // Start from the 1/7 power law at the bulk velocity and k, eps of a log layer (u_tau = 1).
  const double ub = c.bulk_velocity;
  flow.set_velocity([&](const Vec3& x) {
    const double yw = std::min(x[1], 2.0 * h - x[1]) / h;
    return Vec3(ub * 8.0 / 7.0 * std::pow(std::max(yw, 1e-6), 1.0 / 7.0), 0.0, 0.0);
  });
  const double c_mu = c.closure.c_mu, kappa = c.closure.von_karman_constant;
  flow.turbulence().set_state([&](const Vec3& x) {
    const double yw = std::min(x[1], 2.0 * h - x[1]);
    const double k = std::max(1.0 - yw / h, 0.2) / std::sqrt(c_mu);
    const double l = std::max(kappa * yw * (1.0 - yw / h), 0.05 * h);
    return KEpsilonValue{k, std::pow(c_mu, 0.75) * k * std::sqrt(k) / l};
  });
  TurbulentChannelResult r;
  double last_check = 0.0, last_u_tau = 0.0;
  // advance_to stops within a relative 1e-14 of its target: the same slack here, or the loop
  // would call it forever a rounding error short of end_time.
  while (flow.time() < c.end_time * (1.0 - 1e-12)) {
    flow.advance_to(std::min(c.end_time, flow.time() + 1.0));
    const double g = flow.driving_pressure_gradient()[0];
    const double u_tau = std::sqrt(std::max(g, 0.0) * h / rho);
    if (last_check > 0.0 && std::abs(u_tau - last_u_tau) < c.steady_tolerance * u_tau) {
      r.steady = true;
      break;
    }
    last_check = flow.time();
    last_u_tau = u_tau;
  }
  r.end_time = flow.time();
  r.steps = flow.steps();
  r.friction_velocity = std::sqrt(std::max(flow.driving_pressure_gradient()[0], 0.0) * h / rho);
  const Index j0 = masked ? 1 : 0;
  if constexpr (requires { flow.turbulence().wall_faces(); }) {
    double tw = 0.0;
    int nw = 0;
    for (const auto& w : flow.turbulence().wall_faces())
      if (w.axis == 1 && w.side == 0) {
        tw += w.shear_stress;
        ++nw;
      }
    r.wall_friction_velocity = nw > 0 ? std::sqrt(tw / nw) : 0.0;
  } else {
    // Wall-resolved: nu dU/dy at the wall from the quadratic through U = 0, the first and the
    // second cell (y = h/2, 3h/2): dU/dy = (9 U_1 - U_2) / (3 h).
    const double u1 = flow.cell_velocity(0, j0, 0)[0], u2 = flow.cell_velocity(0, j0 + 1, 0)[0];
    r.wall_friction_velocity = std::sqrt(std::max(nu * (9.0 * u1 - u2) / (3.0 * hy), 0.0));
  }
  const double ut = r.friction_velocity;
  r.first_cell_y_plus = 0.5 * grid.spacing(1) * ut / nu;
  for (Index j = j0; j < ny / 2; ++j) {
    const double y = grid.cell_centre(0, j, 0)[1];
    r.y_plus.push_back(y * ut / nu);
    r.u_plus.push_back(flow.cell_velocity(0, j, 0)[0] / ut);
    r.k_plus.push_back(flow.turbulence().kinetic_energy(0, j, 0) / (ut * ut));
    r.epsilon_plus.push_back(flow.turbulence().dissipation(0, j, 0) * nu / (ut * ut * ut * ut));
  }
  return r;
}

/// The channel with the standard k-epsilon closure of c.closure (wall functions).
template <rheology::Rheology Fluid = rheology::Newtonian>
TurbulentChannelResult run_turbulent_channel(const TurbulentChannelCase& c, std::optional<Fluid> fluid = {}) {
  return run_turbulent_channel_with<KEpsilon, Fluid>(c, KEpsilon(c.closure), std::move(fluid));
}

}  // namespace proppant::cfd
