#pragma once
/// \file
/// Start-up states of the verification cases: a radial fracture of radius R around the injection
/// point with the width, pressure and front velocity of the M or K vertex solution at the time it
/// reaches R (PyFrac 1.1.1: Geometry('radial'), InitializationParameters(regime = 'M' or 'K')).
/// The footprint is traced from the exact distance to the circle (state.hpp: trace_footprint); the
/// widths are the vertex solution at the cell centres; the viscous pressure follows from the
/// elasticity of those widths, p = C w + sigma (the log-singular vertex pressure is not sampled);
/// the inviscid pressure is the vertex's uniform value.
/// Units: SI.

#include <cmath>

#include "proppant/fracture/elasticity.hpp"
#include "proppant/fracture/properties.hpp"
#include "proppant/fracture/reference/radial.hpp"
#include "proppant/fracture/state.hpp"

namespace proppant::fracture {

/// Which self-similar radial solution starts the run.
enum class RadialVertex { viscosity, toughness };

/// A radial fracture of radius R centred on the injection point.
inline FractureState radial_start(const Mesh& mesh, const Solid& solid, const Fluid& fluid,
                                  const Injection& inj, RadialVertex vertex, double R) {
  solid.validate();
  fluid.validate();
  inj.validate();
  require_positive("radial_start", "radius", R);
  const double Ep = solid.plane_strain_modulus(), Q = inj.rate(0.0), mup = fluid.scaled_consistency(),
               Kp = solid.scaled_toughness();
  require_positive("radial_start", "injection rate", Q);
  if (vertex == RadialVertex::viscosity) require_positive("radial_start", "fluid consistency", mup);
  if (vertex == RadialVertex::toughness) require_positive("radial_start", "toughness", Kp);
  FractureState s(mesh);
  s.time = vertex == RadialVertex::viscosity ? reference::m_vertex_time(Ep, Q, mup, R)
                                             : reference::k_vertex_time(Ep, Q, Kp, R);
  const double v = vertex == RadialVertex::viscosity ? reference::m_vertex_velocity(Ep, Q, mup, s.time)
                                                     : reference::k_vertex_velocity(Ep, Q, Kp, s.time);
  trace_footprint(s, [&](double x, double z) { return std::hypot(x - inj.x, z - inj.z) - R; });
  const Elasticity el(mesh, solid.youngs_modulus, solid.poisson_ratio);
  for (Index c : s.crack()) {
    const double r = std::hypot(mesh.x(c) - inj.x, mesh.z(c) - inj.z);
    s.w[c] = vertex == RadialVertex::viscosity ? reference::m_vertex_width(Ep, Q, mup, s.time, r)
                                               : reference::k_vertex_width(Ep, Q, Kp, s.time, r);
  }
  VecX Cw;
  el.apply(s.w, Cw);
  for (Index c : s.crack()) {
    const double sigma = solid.stress(mesh.z(c));
    s.p[c] = vertex == RadialVertex::viscosity ? Cw[c] + sigma
                                               : reference::k_vertex_net_pressure(Ep, Q, Kp, s.time) + sigma;
    s.arrival[c] = s.time;
  }
  s.tip_velocity.assign(s.footprint.tip.size(), v);
  for (const FrontCell& f : s.footprint.tip) s.vertex_arrival[f.cell] = s.time - f.l / v;
  s.w_max = s.w;
  s.injected_volume = s.volume();
  return s;
}

}  // namespace proppant::fracture
