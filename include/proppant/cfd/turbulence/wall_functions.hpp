#pragma once
/// \file
/// Log-law wall functions for the k-epsilon closure (Launder & Spalding 1974), as the wall
/// viscosity form of OpenFOAM's nutkWallFunction / epsilonWallFunction (the solver family the
/// dissertation's CFD-DEM ran on).
///
/// Model. In the fluid cell P next to a wall, at distance y_P (half a cell) with velocity U_P
/// tangential to the wall (relative to the wall's own velocity) and kinetic energy k_P:
///     u_k = C_mu^(1/4) sqrt(k_P),   y* = u_k y_P / nu                                  (log law in k)
///     tau_w / rho = kappa u_k U_P / ln(E y*),   E = exp(kappa B)        for y* > y*_lam
///     tau_w / rho = nu U_P / y_P                                        for y* <= y*_lam (sublayer)
/// y*_lam solves y = ln(E y) / kappa (11.06 for kappa 0.41, B 5.2): the log law and u+ = y+
/// meet there. The shear stress enters the momentum flux through the wall as a wall eddy
/// viscosity nu_t,w = nu (kappa y* / ln(E y*) - 1) (0 in the sublayer), so that
/// (nu + nu_t,w) U_P / y_P = tau_w / rho. The kinetic-energy equation of P takes the production
/// G_P = (tau_w / rho) u_k / (kappa y_P) (dU/dy of the log law) and zero flux through the wall;
/// epsilon in P is not solved but set to eps_P = C_mu^(3/4) k_P^(3/2) / (kappa y_P) (the
/// equilibrium value, P = eps in the log layer).
///
/// Variants (WallFunctionKind): `standard` is the above (y*_lam switches only the shear stress,
/// as in OpenFOAM's standard functions); `scalable` (Grotjans & Menter 1998) uses
/// y~* = max(y*, y*_lam) in the log law, tau_w / rho = kappa u_k U_P / ln(E y~*), and the wall
/// distance y_P y~* / y* in G_P and eps_P: a first cell inside the sublayer is treated as if it
/// sat at its edge (the wall is moved out), so u_tau stays on the log-law value when the grid
/// is refined towards the wall (measured: docs/cfd.md). nu_t,w is then negative below y*_lam
/// (nu + nu_t,w = nu y* / y*_lam > 0). Neither variant resolves the sublayer: the velocity of
/// cells below y+ 30 is not the DNS's (a low-Re model would be needed for that).
///
/// Validity: first cell centre in the log layer, y+ of about 30 to 300 (standard; scalable: any
/// y+ for u_tau and the outer profile, the log layer for the near-wall cells), smooth walls,
/// equilibrium boundary layers. Constants: kappa = 0.41, B = 5.2, the dissertation's (6.2)-(6.3).
/// Units: lengths [m], velocities [m/s], nu [m^2/s], k [m^2/s^2], epsilon [m^2/s^3].

#include <algorithm>
#include <cmath>
#include <string_view>

#include "proppant/core/error.hpp"

namespace proppant::cfd {

/// Which log-law wall function (see the file comment).
enum class WallFunctionKind {
  standard,  ///< Launder & Spalding with the y* switch on the shear stress
  scalable   ///< y* limited from below by y*_lam (Grotjans & Menter 1998)
};

/// One near-wall cell's wall-function values.
struct WallFunctionValues {
  double y_star = 0.0;          ///< y* = C_mu^(1/4) sqrt(k) y / nu [-]
  double wall_viscosity = 0.0;  ///< nu_t,w [m^2/s]
  double shear_stress = 0.0;    ///< tau_w / rho [m^2/s^2]
  double production = 0.0;      ///< G_P [m^2/s^3]
  double dissipation = 0.0;     ///< eps_P [m^2/s^3]
};

/// The log-law wall function with its constants.
class LogLawWallFunction {
 public:
  static constexpr std::string_view name() { return "LogLawWallFunction"; }

  /// \param c_mu C_mu of the closure [-], > 0
  /// \param kappa von Karman constant [-], > 0
  /// \param intercept log-law constant B [-], finite, with E = exp(kappa B) > 1
  LogLawWallFunction(double c_mu, double kappa, double intercept, WallFunctionKind kind)
      : kind_(kind), kappa_(kappa) {
    require_positive(name(), "c_mu", c_mu);
    require_positive(name(), "von_karman_constant", kappa);
    require_finite(name(), "log_law_intercept", intercept);
    if (!(kappa * intercept > 0.0))
      throw_invalid(name(), "log_law_intercept", intercept, "(0, inf) (E = exp(kappa B) must exceed 1)");
    e_ = std::exp(kappa * intercept);
    c_mu_quarter_ = std::pow(c_mu, 0.25);
    c_mu_three_quarter_ = std::pow(c_mu, 0.75);
    // y = ln(E y) / kappa by fixed-point iteration: the map's slope 1/(kappa y) is below 1 for
    // the root (y > 1/kappa), and starting above the root it decreases monotonically.
    double y = 11.0 + 1.0 / kappa;
    for (int i = 0; i < 200; ++i) {
      const double next = std::log(e_ * y) / kappa;
      if (std::abs(next - y) < 1e-14 * y) break;
      y = next;
    }
    y_lam_ = y;
  }

  WallFunctionKind kind() const { return kind_; }
  /// E = exp(kappa B) [-].
  double roughness_parameter() const { return e_; }
  /// y*_lam, where the log law meets u+ = y+ [-].
  double laminar_limit() const { return y_lam_; }

  /// Values for kinetic energy k [m^2/s^2], wall distance y [m], molecular kinematic viscosity
  /// nu [m^2/s] and tangential speed relative to the wall u_t [m/s] (all > 0 except u_t >= 0).
  WallFunctionValues evaluate(double k, double y, double nu, double u_t) const {
    WallFunctionValues v;
    const double uk = c_mu_quarter_ * std::sqrt(k);
    const double y_star = uk * y / nu;
    v.y_star = y_star;
    const bool scalable = kind_ == WallFunctionKind::scalable;
    const double ys = scalable ? std::max(y_star, y_lam_) : y_star;
    if (scalable) {
      // tau_w / rho = kappa u_k U_P / ln(E max(y*, y*_lam)): below y*_lam this is less than the
      // laminar nu U_P / y_P, so nu_t,w < 0 there (nu + nu_t,w = nu y* / y*_lam stays > 0).
      v.wall_viscosity = nu * (kappa_ * y_star / std::log(e_ * ys) - 1.0);
    } else if (y_star > y_lam_) {
      v.wall_viscosity = nu * (kappa_ * y_star / std::log(e_ * y_star) - 1.0);
    }
    v.shear_stress = (nu + v.wall_viscosity) * u_t / y;
    // Scalable: the production and dissipation see the wall at the distance where y* = ys.
    const double y_eff = scalable ? y * ys / std::max(y_star, 1e-300) : y;
    v.production = v.shear_stress * uk / (kappa_ * y_eff);
    v.dissipation = c_mu_three_quarter_ * k * std::sqrt(k) / (kappa_ * y_eff);
    return v;
  }

 private:
  WallFunctionKind kind_;
  double kappa_;
  double e_ = 1.0;
  double c_mu_quarter_ = 1.0;
  double c_mu_three_quarter_ = 1.0;
  double y_lam_ = 11.0;
};

}  // namespace proppant::cfd
