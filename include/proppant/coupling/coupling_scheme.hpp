#pragma once
/// \file
/// The `CouplingScheme` role: a policy that advances the fluid by one coupled step with the
/// particles in it and hands the hydrodynamic force and torque to the particles' external
/// force/torque hooks (dissertation 2.5.1 steps ii-v). `CouplingAccepts<C, R>` is the rule that
/// spans two slots: a scheme whose force integral assumes a constant viscosity (2.17, nu
/// laplacian u) declares `needs_constant_viscosity`, and a shear-dependent Rheology is then refused.

#include <concepts>
#include <string_view>

#include "proppant/cfd/incompressible_flow.hpp"
#include "proppant/dem/particle_set.hpp"
#include "proppant/io/checkpoint.hpp"
#include "proppant/rheology/concepts.hpp"
#include "proppant/rheology/newtonian.hpp"

namespace proppant::coupling {

/// The flow type used to check a scheme's interface (a scheme's fluid_step is a template over
/// the flow; the check instantiates it with this one).
using ReferenceFlow = cfd::IncompressibleFlow<rheology::Newtonian>;

template <class C>
concept CouplingScheme = requires(C& c, const C& cc, ReferenceFlow& flow, dem::ParticleSet& p, double dt,
                                  io::BinaryOut& out, io::BinaryIn& in) {
  // A printable name: logs, checkpoint headers and the solver's own name.
  { C::name() } -> std::convertible_to<std::string_view>;
  // Runtime parameters as one documented aggregate, validated at construction.
  typename C::Params;
  // Whether the force integral needs a constant viscosity (2.17); checked against the Rheology.
  { C::needs_constant_viscosity } -> std::convertible_to<bool>;
  // One coupled fluid step of length dt with the particles' current state; sets the
  // particles' external force and torque for the next DEM sub-steps.
  c.fluid_step(flow, p, dt);
  // What the next step reads (held forces, previous inner momentum) for checkpoints.
  cc.save(out);
  c.load(in);
};

/// Whether coupling C can be used with fluid R.
template <class C, class R>
concept CouplingAccepts = !C::needs_constant_viscosity || !R::shear_dependent;

}  // namespace proppant::coupling
