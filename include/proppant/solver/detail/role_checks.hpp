#pragma once
/// \file
/// The role checks of ResolvedSolver (include proppant/solver/resolved_solver.hpp instead).
/// Reached only when a policy does not fit its slot: each failed check is one static_assert
/// whose sentence names the slot and what fits there; the cross-slot rule stays quiet after a
/// slot error, so the first line a user reads is the real mistake. docs/troubleshooting.md has
/// one section per sentence; tests/compile_fail/ builds each and expects the sentence.

#include "proppant/cfd/turbulence.hpp"
#include "proppant/coupling/coupling_scheme.hpp"
#include "proppant/dem/contact/contact_law.hpp"
#include "proppant/geometry/geometry.hpp"
#include "proppant/rheology/concepts.hpp"

namespace proppant::solver::detail {

template <class R, class L, class C, class G, class T>
struct RoleChecks {
  static constexpr bool is_rheology = rheology::Rheology<R>;
  static_assert(is_rheology,
                "ResolvedSolver: argument 1 must be a Rheology (rheology::Newtonian, rheology::PowerLaw)");
  static constexpr bool is_contact_law = dem::ContactLaw<L>;
  static_assert(
      is_contact_law,
      "ResolvedSolver: argument 2 must be a ContactLaw (dem::HertzMindlin, dem::LinearSpringDashpot)");
  static constexpr bool is_coupling = coupling::CouplingScheme<C>;
  static_assert(is_coupling,
                "ResolvedSolver: argument 3 must be a CouplingScheme "
                "(coupling::FictitiousDomain<coupling::WithRotation>, "
                "coupling::FictitiousDomain<coupling::WithoutRotation>, coupling::DirectForcing<>)");
  static constexpr bool is_geometry = geometry::Geometry<G>;
  static_assert(is_geometry, "ResolvedSolver: argument 4 must be a Geometry (geometry::Box)");
  static constexpr bool is_turbulence = cfd::TurbulenceModel<T>;
  static_assert(is_turbulence,
                "ResolvedSolver: argument 5 must be a TurbulenceModel (cfd::NoTurbulence, the default; "
                "cfd::KEpsilon; cfd::LaunderSharmaKEpsilon)");
  static constexpr bool coupling_accepts_fluid =
      !(is_rheology && is_coupling) || coupling::CouplingAccepts<C, R>;
  static_assert(coupling_accepts_fluid,
                "ResolvedSolver: this coupling's force integral assumes a constant viscosity (2.17); a "
                "shear-dependent Rheology needs one that integrates div tau");
};

}  // namespace proppant::solver::detail
