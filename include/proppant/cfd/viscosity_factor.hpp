#pragma once
/// \file
/// A per-cell viscosity factor on top of any fluid policy: eta(x, gamma) = f(x) eta_fluid(gamma),
/// e.g. the relative viscosity of a slurry, f = eta_r(phi(x)) (Einstein, Krieger-Dougherty,
/// Eilers) with the local proppant concentration phi set by the coupling layer between steps.
///
///   IncompressibleFlow<CellViscosityFactor<rheology::PowerLaw>> flow(grid, bc,
///       CellViscosityFactor<rheology::PowerLaw>(rheology::PowerLaw({0.1, 0.2})), params);
///   flow.viscosity_factor()(i, j, k) = eta_r;   // cell-centred, default 1, must stay > 0
///
/// The engine reads the factor when it evaluates the viscosity (once per step, at the mid-step;
/// viscosity_field.hpp): at cell centres f of the cell, on cell edges a power mean of the four
/// cells around the edge, of order -1/n for a power-law base (edge_mean_order: the harmonic mean
/// for a Newtonian one). That mean is what keeps a layered fluid second order: across an
/// interface on a cell face the velocity difference of the two neighbours is then the integral of
/// the shear rate over the two half cells, h (gamma(tau, f_1) + gamma(tau, f_2)) / 2 (an
/// arithmetic mean, or the harmonic one for n != 1, makes it first order). The factor multiplies the fluid's
/// viscosity only (not an eddy viscosity). A fluid with a factor always takes the variable-viscosity path
/// (conjugate-gradient Crank-Nicolson, even when the base fluid is Newtonian); a plain fluid does not see any
/// of it: every use is behind `if constexpr (has_cell_factor<Fluid>)`, so its code is unchanged (zero cost;
/// callgrind counts in docs/cfd.md).

#include <string_view>
#include <utility>

#include "proppant/rheology/concepts.hpp"

namespace proppant::cfd {

/// The fluid policy Fluid with a per-cell viscosity factor (a Rheology itself).
template <rheology::Rheology Fluid>
struct CellViscosityFactor {
  using Params = typename Fluid::Params;
  using Base = Fluid;
  /// The viscosity varies in space even for a Newtonian base: the engine's variable path.
  static constexpr bool shear_dependent = true;
  /// Marks the policy for the engine (has_cell_factor).
  static constexpr bool cell_factor = true;
  static constexpr std::string_view name() { return "CellViscosityFactor"; }

  CellViscosityFactor() = default;
  explicit CellViscosityFactor(Fluid f) : fluid(std::move(f)) {}

  /// The base fluid's eta(gamma) [Pa s] (the factor is applied per cell by the engine).
  double viscosity(double shear_rate) const { return fluid.viscosity(shear_rate); }

  /// The order p of the power mean ((sum f^p) / 4)^(1/p) that gives an edge its factor from the
  /// four cells around it: for eta = f K gamma^(n-1) a stress tau shears a layer at
  /// gamma = (tau / (f K))^(1/n), so the velocity jump across an interface is the sum of the two
  /// half-cell jumps when p = -1/n (-1, the harmonic mean, for a Newtonian base or a fluid
  /// without a flow index).
  double edge_mean_order() const {
    if constexpr (requires { fluid.params().flow_index; })
      return -1.0 / fluid.params().flow_index;
    else
      return -1.0;
  }

  Fluid fluid;
};

namespace detail {
template <class F>
consteval bool cell_factor_of() {
  if constexpr (requires { F::cell_factor; })
    return static_cast<bool>(F::cell_factor);
  else
    return false;
}
}  // namespace detail

/// Whether a fluid policy carries a per-cell viscosity factor.
template <class F>
inline constexpr bool has_cell_factor = detail::cell_factor_of<F>();

}  // namespace proppant::cfd
