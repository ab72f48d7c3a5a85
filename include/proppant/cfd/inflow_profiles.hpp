#pragma once
/// \file
/// Inflow profiles for the `Inflow` face condition.
///
/// - `power_law_slot_inflow`: fully developed laminar power-law slot profile (3.1)/(3.6) with the
///   branch factor (1 - beta) of (6.1): u = (1 - beta) u_max {1 - (|y - B| / B)^(1/n + 1)},
///   u_max = <u> (1/n + 2)/(1/n + 1) (3.10), via correlations/slot_flow.hpp; valid for n > 0.
/// - `uniform_inflow`: u = b along the flow direction (3.11).
/// - `turbulent_slot_inflow`: the time-averaged velocity-defect law (6.2) with u_max and u_tau
///   solved from (6.3) and the mean velocity (correlations/turbulent_slot.hpp). At a branch
///   outlet the profile is recomputed for the mean (1 - beta) <u> (section 6.2.1: the turbulent
///   shape depends on Re, so it cannot simply be scaled). The log law is singular at the wall;
///   the profile is clipped at zero in the thin layer y < B exp(-kappa u_max / u_tau) where (6.2)
///   would turn negative.
/// Units: m, m/s.

#include <algorithm>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/core/error.hpp"
#include "proppant/correlations/slot_flow.hpp"
#include "proppant/correlations/turbulent_slot.hpp"

namespace proppant::cfd {

/// Where the slot lies across the face and how the fluid enters.
struct SlotInflow {
  double mean_velocity = 0.125;  ///< <u> before the (1 - beta) factor [m/s]; dissertation 3.3: 0.125
  double slot_width = 1.0e-3;    ///< W [m]
  double wall_position = 0.0;    ///< coordinate of the wall y = 0 of the slot along wall_axis [m]
  int wall_axis = 1;             ///< axis normal to the slot walls (0, 1, 2)
  int flow_axis = 0;             ///< axis of the flow (0, 1, 2)
  double flow_sign = 1.0;        ///< +1: flow towards +flow_axis, -1: towards -flow_axis
  double flow_index = 1.0;       ///< power-law n [-], > 0 (1: Newtonian parabola)
  double branch_fraction = 0.0;  ///< beta (6.1), in [0, 1]
};

namespace detail {
// The wall position must be finite and the flow sign +1 or -1.
inline void check_slot_placement(const char* who, const SlotInflow& s) {
  require_finite(who, "wall_position", s.wall_position);
  if (!(s.flow_sign == 1.0 || s.flow_sign == -1.0)) throw_invalid(who, "flow_sign", s.flow_sign, "{-1, +1}");
}
}  // namespace detail

/// Eq. (3.1)/(6.1) profile on an inflow face; zero outside the slot.
inline Inflow power_law_slot_inflow(const SlotInflow& s) {
  require_positive("power_law_slot_inflow", "slot_width", s.slot_width);
  require_positive("power_law_slot_inflow", "flow_index", s.flow_index);
  require_non_negative("power_law_slot_inflow", "mean_velocity", s.mean_velocity);
  require_in_range("power_law_slot_inflow", "branch_fraction", s.branch_fraction, 0.0, 1.0);
  require_in_range("power_law_slot_inflow", "wall_axis", s.wall_axis, 0, 2);
  require_in_range("power_law_slot_inflow", "flow_axis", s.flow_axis, 0, 2);
  if (s.wall_axis == s.flow_axis)
    throw_invalid("power_law_slot_inflow", "flow_axis", s.flow_axis, "{0, 1, 2} without wall_axis");
  detail::check_slot_placement("power_law_slot_inflow", s);
  const double umax = correlations::slot_max_over_mean_velocity(s.flow_index) * s.mean_velocity;
  return Inflow{[s, umax](const Vec3& x, double) {
    Vec3 u = Vec3::Zero();
    const double y = x[s.wall_axis] - s.wall_position;
    if (y > 0.0 && y < s.slot_width)
      u[s.flow_axis] =
          s.flow_sign * correlations::slot_velocity(y, s.slot_width, umax, s.flow_index, s.branch_fraction);
    return u;
  }};
}

/// Eq. (6.2)/(6.3) turbulent profile on an inflow face; zero outside the slot. `flow_index`
/// must be 1 (the defect law is for Newtonian fluids).
/// \param kinematic_viscosity nu [m^2/s], > 0
inline Inflow turbulent_slot_inflow(const SlotInflow& s, double kinematic_viscosity,
                                    correlations::VelocityDefectLaw law = {}) {
  constexpr const char* who = "turbulent_slot_inflow";
  require_positive(who, "slot_width", s.slot_width);
  require_positive(who, "mean_velocity", s.mean_velocity);
  require_positive(who, "kinematic_viscosity", kinematic_viscosity);
  require_in_range(who, "branch_fraction", s.branch_fraction, 0.0, 1.0, Bound::closed, Bound::open);
  require_in_range(who, "flow_index", s.flow_index, 1.0, 1.0);
  require_in_range(who, "wall_axis", s.wall_axis, 0, 2);
  require_in_range(who, "flow_axis", s.flow_axis, 0, 2);
  if (s.wall_axis == s.flow_axis) throw_invalid(who, "flow_axis", s.flow_axis, "{0, 1, 2} without wall_axis");
  detail::check_slot_placement(who, s);
  const auto profile = correlations::turbulent_slot_profile((1.0 - s.branch_fraction) * s.mean_velocity,
                                                            s.slot_width, kinematic_viscosity, law);
  const double half = 0.5 * s.slot_width;
  return Inflow{[s, law, profile, half](const Vec3& x, double) {
    Vec3 u = Vec3::Zero();
    const double y = x[s.wall_axis] - s.wall_position;
    if (y > 0.0 && y < s.slot_width) {
      const double v = law.velocity(y, half, profile.max_velocity, profile.friction_velocity);
      u[s.flow_axis] = s.flow_sign * std::max(0.0, v);
    }
    return u;
  }};
}

/// Eq. (3.11): uniform velocity b along flow_axis [m/s].
inline Inflow uniform_inflow(double velocity, int flow_axis = 0) {
  require_finite("uniform_inflow", "velocity", velocity);
  require_in_range("uniform_inflow", "flow_axis", flow_axis, 0, 2);
  return Inflow{[velocity, flow_axis](const Vec3&, double) {
    Vec3 u = Vec3::Zero();
    u[flow_axis] = velocity;
    return u;
  }};
}

}  // namespace proppant::cfd
