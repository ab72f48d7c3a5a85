#pragma once
/// \file
/// Runtime parameters of fracture-scale proppant transport (ProppantTransport, transport.hpp) and
/// the per-step report it returns.
///
/// Packing limit c_max. A cell whose concentration reaches c_max is a pack: immobile (its proppant
/// neither convects nor settles; its fluid still filtrates, which the hydraulic solver models, e.g.
/// with pack_permeability() of pack.hpp) and full (it takes no more proppant). The default 0.6 is a
/// typical sand-pack solid fraction (porosity 0.4); it must stay below the 0.63 random close
/// packing at which the correlations of (5.1)/(5.2) stop.
///
/// Bridging. Proppant cannot enter an aperture of a few grain diameters: an edge whose narrower
/// side has W < lambda_b d carries no proppant (convection or settling); the slurry's fluid still
/// passes. lambda_b = 3 is the default of the GEOS proppant solver's older documentation
/// (GEOS-DEV/GEOS, src/coreComponents/physicsSolvers/docs/ProppantTransport.rst: h_b = lambda_b d);
/// lambda_b >= 1 also keeps d/W <= 1 wherever (5.1)/(5.2) are evaluated. This is what makes a
/// tip screen-out: proppant stops where the fracture narrows towards its front.
///
/// Courant number. The explicit scheme sub-steps each hydraulic step so that in every cell holding
/// proppant dt_sub * sum_out(u_p L_e) / A <= courant (u_p: the proppant's velocity through the edge)
/// and dt_sub * (outflow) <= m A (positivity, exact). 1/2 keeps the limited scheme TVD.

#include <cmath>
#include <string_view>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/correlations/concentration.hpp"
#include "proppant/correlations/settling.hpp"

namespace proppant::fracture {

/// Parameters of ProppantTransport. Defaults: the proppant and fluid of Table 5.1 (40/70 sand,
/// d = 0.3 mm, rho_p 2650 kg/m^3, 1 cP water), c_max = 0.6, lambda_b = 3, Courant 1/2.
struct TransportParams {
  correlations::ParticleInFluid particle{};  ///< d, rho_p, rho_f, mu (carrier fluid), g
  double max_concentration = 0.6;            ///< c_max [-], in (0, 0.63)
  double bridging_factor = 3.0;              ///< lambda_b [-], >= 1 (bridging where W < lambda_b d)
  double courant = 0.5;                      ///< sub-step Courant number [-], in (0, 1]
  Index max_substeps = 1000000;              ///< sub-steps allowed per step() [-], >= 1

  /// Throw InvalidParameter naming `component` and the field if a value is outside its range.
  void validate(std::string_view component) const {
    particle.validate(component);
    require_in_range(component, "max_concentration", max_concentration, 0.0,
                     correlations::random_close_packing_fraction, Bound::open, Bound::open);
    if (!(bridging_factor >= 1.0) || !std::isfinite(bridging_factor))
      throw_invalid(component, "bridging_factor", bridging_factor, "[1, inf)");
    require_in_range(component, "courant", courant, 0.0, 1.0, Bound::open, Bound::closed);
    if (max_substeps < 1)
      throw_invalid(component, "max_substeps", static_cast<double>(max_substeps), "[1, inf)");
  }
  /// The bridging aperture lambda_b d [m].
  double bridging_width() const { return bridging_factor * particle.particle_diameter; }
};

/// What one step() did. Volumes are proppant (solid) volumes [m^3].
struct TransportReport {
  Index substeps = 0;         ///< explicit sub-steps taken
  double injected = 0.0;      ///< proppant offered by the sources, sum c_in Q dt
  double admitted = 0.0;      ///< proppant that entered the grid
  double screened_out = 0.0;  ///< injected - admitted: refused by a full (packed) source cell
  Index room_limited = 0;     ///< sub-steps in which some inflow was cut to a cell's remaining room
};

}  // namespace proppant::fracture
