#pragma once
/// \file
/// Slurry rheology for the fracture-scale lubrication flow, as a policy: the power-law behaviour
/// index n(c) and consistency k(c) of the proppant-laden fluid (tau = k gamma^n), plus the slurry
/// density (5.8) and the edge fluxes of (5.9) split into fluid and proppant.
///
/// The dissertation (section 5.2.4) uses Shah's (1993) correlations for n(c) and k(c); their
/// coefficients are not public, so the default here is a documented relative-viscosity law applied
/// to the carrier fluid's consistency, with n unchanged:
///     n(c) = n_f,   k(c) = k_f mu_r(c)                          (RelativeViscositySlurry<Law>)
/// Relative-viscosity laws:
///     Keck:               mu_r = [1 + 1.25 c / (1 - c/c_s)]^2
///         (Keck, Nehmer & Strumolo, SPE Prod. Eng. 7(1) (1992) 21-28, as quoted by the GEOS proppant
///         solver documentation, GEOS-DEV/GEOS ProppantTransport.rst; it is Eilers' (1941) form)
///     Krieger-Dougherty:  mu_r = (1 - c/c_m)^(-[eta] c_m)
///         (Krieger & Dougherty, Trans. Soc. Rheol. 3 (1959) 137-152; [eta] = 2.5 for spheres)
/// Both tend to Einstein's mu_r = 1 + 2.5 c as c -> 0 and diverge at the packing fraction (c_s, c_m):
/// a pack does not flow as a slurry; the hydraulic solver treats packed cells as a porous medium
/// (pack_permeability() in pack.hpp). To plug in Shah's correlations, write a struct with name(),
/// flow_index(c) and consistency(c) (the SlurryRheology concept) and use it in their place.
///
/// Edge fluxes. With the slurry volume flux q_s = W[(1-c) u_f + c u_p] and u_p = h u_f (5.2):
///     q_p = q_s c h / ((1-c) + c h),  q_f = q_s (1-c) / ((1-c) + c h),
///     mass flux W rho_s <u_s> = rho_f q_f + rho_p q_p                                      (5.9)
/// Validity: 0 <= c < packing fraction; n_f > 0. Units: k [Pa s^n], densities [kg/m^3],
/// fluxes [m^2/s] (volume) and [kg/(m s)] (mass) per unit edge length.

#include <cmath>
#include <concepts>
#include <string_view>

#include "proppant/core/error.hpp"
#include "proppant/correlations/concentration.hpp"
#include "proppant/correlations/slurry.hpp"

namespace proppant::fracture {

/// A slurry rheology gives the power-law index and consistency at proppant concentration c.
template <class R>
concept SlurryRheology = requires(const R r, double c) {
  // The name that appears in reports and file headers.
  { R::name() } -> std::convertible_to<std::string_view>;
  // Behaviour index n(c) [-] of tau = k gamma^n.
  { r.flow_index(c) } -> std::convertible_to<double>;
  // Consistency k(c) [Pa s^n].
  { r.consistency(c) } -> std::convertible_to<double>;
};

/// A relative-viscosity law mu_r(c) = mu_slurry / mu_fluid.
template <class L>
concept RelativeViscosityLaw = requires(const L l, double c) {
  { L::name() } -> std::convertible_to<std::string_view>;
  { l.relative_viscosity(c) } -> std::convertible_to<double>;
};

/// Keck et al. (1992): mu_r = [1 + 1.25 c / (1 - c/c_s)]^2.
struct KeckViscosity {
  struct Params {
    double saturation_concentration = 0.6;  ///< c_s [-], in (0, 1): the packed fraction
  };
  static constexpr std::string_view name() { return "Keck (1992)"; }
  KeckViscosity() = default;
  explicit KeckViscosity(Params p) : params_(p) {
    require_in_range("KeckViscosity", "saturation_concentration", p.saturation_concentration, 0.0, 1.0,
                     Bound::open, Bound::open);
  }
  /// \param concentration c [-], in [0, c_s)
  double relative_viscosity(double concentration) const {
    require_in_range("KeckViscosity", "concentration", concentration, 0.0, params_.saturation_concentration,
                     Bound::closed, Bound::open);
    const double b = 1.0 + 1.25 * concentration / (1.0 - concentration / params_.saturation_concentration);
    return b * b;
  }
  const Params& params() const { return params_; }

 private:
  Params params_{};
};

/// Krieger & Dougherty (1959): mu_r = (1 - c/c_m)^(-[eta] c_m).
struct KriegerDougherty {
  struct Params {
    double max_packing = 0.6;          ///< c_m [-], in (0, 1)
    double intrinsic_viscosity = 2.5;  ///< [eta] [-], > 0 (2.5: Einstein, rigid spheres)
  };
  static constexpr std::string_view name() { return "Krieger-Dougherty (1959)"; }
  KriegerDougherty() = default;
  explicit KriegerDougherty(Params p) : params_(p) {
    require_in_range("KriegerDougherty", "max_packing", p.max_packing, 0.0, 1.0, Bound::open, Bound::open);
    require_positive("KriegerDougherty", "intrinsic_viscosity", p.intrinsic_viscosity);
  }
  /// \param concentration c [-], in [0, c_m)
  double relative_viscosity(double concentration) const {
    require_in_range("KriegerDougherty", "concentration", concentration, 0.0, params_.max_packing,
                     Bound::closed, Bound::open);
    return std::pow(1.0 - concentration / params_.max_packing,
                    -params_.intrinsic_viscosity * params_.max_packing);
  }
  const Params& params() const { return params_; }

 private:
  Params params_{};
};

/// n(c) = n_f, k(c) = k_f mu_r(c): a carrier fluid thickened by a relative-viscosity law.
template <RelativeViscosityLaw Law>
class RelativeViscositySlurry {
 public:
  struct Params {
    double fluid_consistency =
        1e-3;  ///< k_f [Pa s^n], > 0 (1e-3 with n_f = 1: the 1 cP slickwater of Table 5.1)
    double fluid_flow_index = 1.0;  ///< n_f [-], > 0
    typename Law::Params law{};     ///< the relative-viscosity law's parameters
  };
  static constexpr std::string_view name() { return Law::name(); }
  RelativeViscositySlurry() : RelativeViscositySlurry(Params{}) {}
  explicit RelativeViscositySlurry(Params p) : params_(p), law_(p.law) {
    require_positive("RelativeViscositySlurry", "fluid_consistency", p.fluid_consistency);
    require_positive("RelativeViscositySlurry", "fluid_flow_index", p.fluid_flow_index);
  }
  double flow_index(double /*concentration*/) const { return params_.fluid_flow_index; }
  double consistency(double concentration) const {
    return params_.fluid_consistency * law_.relative_viscosity(concentration);
  }
  const Params& params() const { return params_; }
  const Law& law() const { return law_; }

 private:
  Params params_;
  Law law_;
};

/// The default slurry rheology: Keck's law on the carrier fluid.
using KeckSlurry = RelativeViscositySlurry<KeckViscosity>;
/// Krieger-Dougherty on the carrier fluid.
using KriegerDoughertySlurry = RelativeViscositySlurry<KriegerDougherty>;

/// Eq. (5.8): slurry density rho_s = (1-c) rho_f + c rho_p [kg/m^3] (for the gravity term).
inline double slurry_density(double concentration, double fluid_density, double particle_density) {
  return correlations::slurry_density(concentration, fluid_density, particle_density);
}

/// Proppant volume flux q_p = q_s c h / ((1-c) + c h) [m^2/s] of a slurry flux q_s with slip h.
inline double proppant_volume_flux(double slurry_flux, double concentration, double slip) {
  require_finite("proppant_volume_flux", "slurry_flux", slurry_flux);
  correlations::require_concentration("proppant_volume_flux", "concentration", concentration);
  require_non_negative("proppant_volume_flux", "slip", slip);
  return slurry_flux * concentration * slip / ((1.0 - concentration) + concentration * slip);
}

/// Fluid volume flux q_f = q_s (1-c) / ((1-c) + c h) [m^2/s].
inline double fluid_volume_flux(double slurry_flux, double concentration, double slip) {
  return slurry_flux - proppant_volume_flux(slurry_flux, concentration, slip);
}

/// Eq. (5.9) per unit edge length: the slurry mass flux W rho_s <u_s> = rho_f q_f + rho_p q_p [kg/(m s)].
inline double slurry_mass_flux(double slurry_flux, double concentration, double slip, double fluid_density,
                               double particle_density) {
  require_positive("slurry_mass_flux", "fluid_density", fluid_density);
  require_positive("slurry_mass_flux", "particle_density", particle_density);
  const double qp = proppant_volume_flux(slurry_flux, concentration, slip);
  return fluid_density * (slurry_flux - qp) + particle_density * qp;
}

}  // namespace proppant::fracture
