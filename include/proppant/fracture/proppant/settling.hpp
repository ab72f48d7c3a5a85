#pragma once
/// \file
/// Vertical settling of proppant relative to the fluid in fracture-scale transport, as a
/// compile-time policy: the settling speed u_set(c, W) >= 0 (directed downward, -z).
///
/// Models.
///     NoSettling:      u_set = 0 (neutrally buoyant proppant; a tracer; used by the scheme tests)
///     StokesSettling:  u_set = u_Stokes = d^2 (rho_p - rho_f) g / (18 mu)                  (4.2)
///                      ("Stokes settling alone" of section 5.3.1: no concentration or wall factor)
///     LiuSettling:     u_set = u_Stokes F_inertia F_conc(c) F_wall(d/W)                       (5.1)
///                      (Liu's corrected Stokes settling; the factors, their constant m, the cap
///                      F_inertia <= 1 and the floor F_conc >= 0 are documented in
///                      correlations/liu_settling.hpp)
/// mu is the carrier-fluid viscosity (not the slurry's): (5.1) carries its own concentration factor.
/// Validity: Newtonian carrier fluid; c in [0, 0.63); d/W in [0, 1] (the engine evaluates W on
/// edges at least lambda_b d wide). Units: d [m], densities [kg/m^3], mu [Pa s], g [m/s^2], u [m/s].
/// Reference: the dissertation, eqs. (4.2), (5.1) and section 5.3.1; Liu, PhD dissertation, UT
/// Austin (2006).

#include <concepts>
#include <string_view>

#include "proppant/correlations/liu_settling.hpp"
#include "proppant/correlations/settling.hpp"

namespace proppant::fracture {

/// A settling model is built from the particle-in-fluid description and gives u_set(c, W) >= 0.
template <class S>
concept SettlingModel = std::constructible_from<S, const correlations::ParticleInFluid&> &&
    requires(const S s, double c, double width) {
  // The name that appears in reports and file headers.
  { S::name() } -> std::convertible_to<std::string_view>;
  // Downward speed [m/s] of proppant at concentration c in an aperture `width` [m].
  { s.velocity(c, width) } -> std::convertible_to<double>;
};

/// No settling (u_set = 0).
struct NoSettling {
  static constexpr std::string_view name() { return "no settling"; }
  explicit NoSettling(const correlations::ParticleInFluid& p) { p.validate("NoSettling"); }
  double velocity(double /*concentration*/, double /*width*/) const { return 0.0; }
};

/// Stokes' law (4.2), independent of c and W.
class StokesSettling {
 public:
  static constexpr std::string_view name() { return "Stokes"; }
  explicit StokesSettling(const correlations::ParticleInFluid& p)
      : speed_(correlations::stokes_settling_velocity(p)) {}
  double velocity(double /*concentration*/, double /*width*/) const { return speed_; }

 private:
  double speed_;
};

/// Liu's corrected Stokes settling (5.1).
class LiuSettling {
 public:
  static constexpr std::string_view name() { return "Liu corrected Stokes (5.1)"; }
  explicit LiuSettling(const correlations::ParticleInFluid& p)
      : single_(correlations::stokes_settling_velocity(p) * correlations::liu_inertial_factor(p)),
        diameter_(p.particle_diameter) {}
  /// \param width aperture W [m], >= d
  double velocity(double concentration, double width) const {
    return single_ * correlations::liu_concentration_factor(concentration) *
           correlations::liu_wall_factor(diameter_ / width);
  }

 private:
  double single_;    // u_Stokes F_inertia [m/s]
  double diameter_;  // d [m]
};

}  // namespace proppant::fracture
