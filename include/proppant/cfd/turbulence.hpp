#pragma once
/// \file
/// The turbulence-policy slot of the flow engine. A policy adds an eddy viscosity eta_t [Pa s]
/// to the molecular one (ViscosityField is its only caller). Two shapes fit the slot:
///   - a local closure (LocalTurbulence): eta_t from the local shear rate, density and cell
///     size (NoTurbulence, eta_t = 0; an algebraic mixing-length model would be one);
///   - a transported closure (TransportedTurbulence): the policy owns cell-centred fields
///     (k and epsilon for the standard k-epsilon model, cfd/turbulence/k_epsilon.hpp), gives
///     eta_t at cell centres and on the three edge families (the wall-function value on the
///     edges that lie on a wall), and is advanced once per step from the flow's state.
///
/// Order within a step (viscosity_field.hpp): the engine computes gamma^2 and the molecular
/// viscosity at the mid-step velocity, calls eddy_viscosity(state) (eta_t from the current
/// turbulence fields and the current near-wall velocity), builds eta = eta_fluid + eta_t, and
/// after the step's viscosity is fixed calls advance(state, dt): the turbulence fields move from
/// t^n to t^{n+1} with the mid-step velocity and eta_t of t^n (segregated, first order in time in
/// the coupling, as in the usual RANS solvers; the steady state does not depend on it).

#include <array>
#include <concepts>
#include <string_view>

#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/core/field.hpp"

namespace proppant::cfd {

/// What a transported closure reads from the flow each step (views; valid during the call).
struct TurbulenceFlowState {
  const FaceLayout& layout;                   ///< face flags, solid cells, loops
  const GhostFiller& ghosts;                  ///< box faces (boundary(), grid())
  const VelocityField& velocity;              ///< the mid-step velocity on the faces [m/s]
  const Field3<double>& shear_rate_squared;   ///< gamma^2 = 2 S:S at cell centres [1/s^2]
  const Field3<double>& molecular_viscosity;  ///< eta of the fluid policy at cell centres [Pa s]
  double density;                             ///< rho [kg/m^3]
};

/// Requirements every turbulence policy shares.
template <class T>
concept TurbulenceCommon = requires {
  // A printable model name.
  { T::name() } -> std::convertible_to<std::string_view>;
  // Whether the engine must evaluate eta_t at all (lets laminar runs skip the pass).
  { T::adds_viscosity } -> std::convertible_to<bool>;
};

/// A local (algebraic) closure.
template <class T>
concept LocalTurbulence = TurbulenceCommon<T> &&
    requires(const T& t, double shear_rate, double density, double cell_size) {
  // The eddy viscosity [Pa s] from the local shear rate [1/s], density [kg/m^3], cell size [m].
  { t.eddy_viscosity(shear_rate, density, cell_size) } -> std::convertible_to<double>;
};

/// A closure with its own transported fields (k-epsilon).
template <class T>
concept TransportedTurbulence = TurbulenceCommon<T> &&
    requires(T& m, const T& t, const MacGrid& grid, const TurbulenceFlowState& s, double dt, int family,
             Index q) {
  // Tells the engine to call attach / eddy_viscosity(state) / advance instead of the local form.
  requires T::transported;
  // Allocate the fields on the engine's grid (called once by the engine's constructor).
  m.attach(grid);
  // eta_t at cells and edges from the current fields and the flow state (no time advance).
  m.eddy_viscosity(s);
  // Advance the fields by dt [s].
  m.advance(s, dt);
  // eta_t [Pa s] at cell q and at edge q of family `family` (edges parallel to that axis).
  { t.cell_eddy_viscosity(q) } -> std::convertible_to<double>;
  { t.edge_eddy_viscosity(family, q) } -> std::convertible_to<double>;
};

/// A turbulence closure usable by IncompressibleFlow.
template <class T>
concept TurbulenceModel = LocalTurbulence<T> || TransportedTurbulence<T>;

/// Whether T is a transported closure (false for local ones, including those without the flag).
template <class T>
inline constexpr bool is_transported_turbulence = TransportedTurbulence<T>;

/// Laminar flow: no eddy viscosity.
struct NoTurbulence {
  struct Params {};
  static constexpr bool adds_viscosity = false;
  static constexpr std::string_view name() { return "NoTurbulence"; }
  double eddy_viscosity(double, double, double) const { return 0.0; }
};

}  // namespace proppant::cfd
