#pragma once
/// \file
/// The hydraulic simulator and the proppant transport, coupled sequentially per step (docs/
/// fracture.md, "Coupling the proppant"; design note planar_fracture.md section 4):
///  1. the contact width of every cell is set to the pack width m / c_max, so the EHL solve holds
///     a closing cell on its proppant (ehl.hpp's active set; no leak-off in held cells);
///  2. one accepted hydraulic step W^n -> W^{n+1} (PlanarFracture::step);
///  3. if the step re-meshed, m and W^n are mapped to the new mesh with the weights the width used
///     (cell copy for a mesh extension, the volume-exact 1, 1/2, 1/4 weights for a doubling);
///  4. one transport step with the converged EHL edge fluxes, W^n, W^{n+1} and the injection
///     cells' slurry rate and inlet concentration c_in over the step.
/// Before each step the slurry is fed back into the lubrication (SlurryFeedback): per cell the
/// consistency k(c)/k_f of a rheology policy (default KeckSlurry on the fluid: Keck's relative
/// viscosity), capped by a packed cell's Kozeny-Carman conductivity W^2/(12 K_pack), and, when the
/// simulator has gravity, the slurry density (5.8). Proppant volume is tallied across
/// re-meshings: admitted = stored + lost to re-meshing (the doubling's stray volume, reported).
/// Units: SI.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "proppant/fracture/lubrication.hpp"
#include "proppant/fracture/proppant/pack.hpp"
#include "proppant/fracture/proppant/slurry_rheology.hpp"
#include "proppant/fracture/proppant/transport.hpp"
#include "proppant/fracture/remesh.hpp"
#include "proppant/fracture/simulator.hpp"

namespace proppant::fracture {

/// Proppant volume fraction of the injected slurry averaged over [t0, t1].
using InletConcentration = std::function<double(double t0, double t1)>;

/// Running totals of the coupled run [m^3 of proppant].
struct ProppantTally {
  double offered = 0, admitted = 0, screened_out = 0, remesh_change = 0;
  Index substeps = 0;
};

inline TransportGrid transport_grid(const Mesh& m) { return TransportGrid{m.nx(), m.nz(), m.hx(), m.hz()}; }

/// Edge fluxes of the last accepted step on the whole grid, in the transport's numbering.
inline void full_grid_fluxes(const PlanarFracture& sim, std::vector<double>& qx, std::vector<double>& qz) {
  const Mesh& m = sim.state().mesh;
  qx.assign(static_cast<std::size_t>((m.nx() - 1) * m.nz()), 0.0);
  qz.assign(static_cast<std::size_t>(m.nx() * (m.nz() - 1)), 0.0);
  const std::vector<Index>& cells = sim.last_flux_cells();
  const std::vector<double>& q = sim.last_edge_flux();
  if (cells.empty()) return;
  const CrackEdges edges(m, cells);
  for (Index e = 0; e < edges.size() && e < static_cast<Index>(q.size()); ++e) {
    const Index a = cells[static_cast<std::size_t>(edges.a[static_cast<std::size_t>(e)])];
    const Index i = m.column(a), k = m.row(a);
    if (edges.vertical[static_cast<std::size_t>(e)])
      qz[static_cast<std::size_t>(i + m.nx() * k)] = q[static_cast<std::size_t>(e)];
    else
      qx[static_cast<std::size_t>(i + (m.nx() - 1) * k)] = q[static_cast<std::size_t>(e)];
  }
}

/// A per-cell field moved from mesh a to mesh b after PlanarFracture re-meshed: a copy for an
/// extension along x (same cells), the volume-exact coarsening for a doubling.
inline VecX map_to_mesh(const Mesh& a, const Mesh& b, const VecX& v) {
  if (a.hx() == b.hx() && a.hz() == b.hz() && a.nz() == b.nz()) {
    VecX out = VecX::Zero(b.size());
    const Index shift = static_cast<Index>(std::lround((a.x_min() - b.x_min()) / a.hx()));
    for (Index c = 0; c < a.size(); ++c) out[b.index(a.column(c) + shift, a.row(c))] = v[c];
    return out;
  }
  return detail::coarsen(a, b, v, true);
}

/// What of the slurry is fed back into the lubrication before each step.
struct SlurryFeedback {
  /// k(c, W) / k_f per cell from its concentration c and width W (empty: the fluid's everywhere).
  std::function<double(double c, double w)> consistency_ratio;
  bool density = true;  ///< slurry density (5.8) in the gravity term (when the simulator has gravity)
};

/// Feedback of a rheology policy (concept SlurryRheology): k(c)/k_f below the packing limit,
/// capped by the pack's conductivity ratio W^2 / (12 K_pack) (pack.hpp: Kozeny-Carman, so a
/// packed cell conducts as a porous medium instead of a diverging suspension), the pack's own
/// ratio at c >= c_max. The lubrication keeps one flow index: the policy's n(c) must be the fluid's.
template <SlurryRheology Rheology>
SlurryFeedback slurry_feedback(const Rheology& rheology, const Fluid& fluid, const TransportParams& tp) {
  for (double c : {0.0, 0.25 * tp.max_concentration, 0.5 * tp.max_concentration})
    if (std::abs(rheology.flow_index(c) - fluid.flow_index) > 1e-12 * fluid.flow_index)
      throw InvalidParameter("slurry_feedback: the rheology's flow index " +
                             proppant::detail::format_value(rheology.flow_index(c)) +
                             " at c = " + proppant::detail::format_value(c) + " differs from the fluid's " +
                             proppant::detail::format_value(fluid.flow_index) +
                             " (the lubrication takes one flow index; valid: equal)");
  if (!(fluid.consistency > 0))
    throw InvalidParameter("slurry_feedback: the fluid's consistency " +
                           proppant::detail::format_value(fluid.consistency) +
                           " must be > 0 (viscous fluid)");
  const double kf = fluid.consistency, cmax = tp.max_concentration;
  const double Kp = pack_permeability(tp.particle.particle_diameter, cmax);
  SlurryFeedback fb;
  fb.consistency_ratio = [rheology, kf, cmax, Kp](double c, double w) {
    const double pack = std::max(1.0, w * w / (12.0 * Kp));
    if (c >= cmax * (1.0 - 1e-9)) return pack;
    return std::min(rheology.consistency(std::max(c, 0.0)) / kf, pack);
  };
  return fb;
}

/// PlanarFracture plus ProppantTransport<...>, stepped together.
template <class Transport>
class ProppantFracture {
 public:
  /// The default feedback: KeckSlurry on the fluid (none for an inviscid fluid).
  ProppantFracture(PlanarFracture& sim, Transport& transport, InletConcentration inlet)
      : ProppantFracture(sim, transport, std::move(inlet), default_feedback(sim, transport)) {}

  ProppantFracture(PlanarFracture& sim, Transport& transport, InletConcentration inlet,
                   SlurryFeedback feedback)
      : sim_(sim), transport_(transport), inlet_(std::move(inlet)), feedback_(std::move(feedback)) {
    const Mesh& m = sim_.state().mesh;
    if (transport_.grid().nx != m.nx() || transport_.grid().nz != m.nz())
      throw InvalidParameter("ProppantFracture: the transport grid (" + std::to_string(transport_.grid().nx) +
                             " x " + std::to_string(transport_.grid().nz) + ") is not the fracture mesh (" +
                             std::to_string(m.nx()) + " x " + std::to_string(m.nz()) + ")");
  }

  /// One coupled step, not beyond t_stop.
  void step(double t_stop) {
    FractureState& s = sim_.state();
    const Mesh m0 = s.mesh;
    const VecX w0 = s.w;
    s.min_width = transport_.minimum_width();
    feed_back(s);
    const double t0 = s.time;
    sim_.step(t_stop);
    const FractureState& s1 = sim_.state();
    const double dt = s1.time - t0;
    VecX wn = w0;
    if (!same_mesh(m0, s1.mesh)) {
      const double before = transport_.stored_volume();
      VecX m = map_to_mesh(m0, s1.mesh, transport_.proppant_width());
      wn = map_to_mesh(m0, s1.mesh, w0);
      // The mapped widths may hold a coarse cell below its pack: keep c <= c_max.
      const double cmax = transport_.params().max_concentration;
      for (Index c = 0; c < m.size(); ++c) wn[c] = std::max(wn[c], m[c] / cmax);
      for (Index c = 0; c < m.size(); ++c) m[c] = std::min(m[c], cmax * s1.w[c]);
      transport_.set_proppant_width(m, transport_grid(s1.mesh));
      tally_.remesh_change += transport_.stored_volume() - before;
    }
    full_grid_fluxes(sim_, qx_, qz_);
    std::vector<SlurrySource> src;
    const double Q = sim_.injection().volume(t0, s1.time) / dt;
    const double cin = Q > 0 ? inlet_(t0, s1.time) : 0.0;
    for (Index c : sim_.sources()) src.push_back({c, Q / static_cast<double>(sim_.sources().size()), cin});
    const TransportReport r = transport_.step(TransportStep{dt, as_span(wn), as_span(s1.w), qx_, qz_, src});
    tally_.offered += r.injected;
    tally_.admitted += r.admitted;
    tally_.screened_out += r.screened_out;
    tally_.substeps += r.substeps;
  }

  /// Advance to t_end exactly (observer after each coupled step).
  void advance_to(double t_end, const std::function<void(const ProppantFracture&)>& observer = {}) {
    while (sim_.state().time < t_end * (1 - 1e-12)) {
      step(t_end);
      if (observer) observer(*this);
    }
  }

  const PlanarFracture& fracture() const { return sim_; }
  const Transport& transport() const { return transport_; }
  const SlurryFeedback& feedback() const { return feedback_; }
  const ProppantTally& tally() const { return tally_; }
  /// admitted - stored - re-meshing change, relative to admitted (0 to rounding).
  double proppant_balance_error() const {
    const double a = tally_.admitted;
    return a > 0 ? (a + tally_.remesh_change - transport_.stored_volume()) / a : 0.0;
  }

 private:
  static bool same_mesh(const Mesh& a, const Mesh& b) {
    return a.nx() == b.nx() && a.nz() == b.nz() && a.hx() == b.hx() && a.hz() == b.hz() &&
           a.x_min() == b.x_min() && a.z_min() == b.z_min();
  }
  static SlurryFeedback default_feedback(const PlanarFracture& sim, const Transport& transport) {
    if (sim.fluid().inviscid()) return SlurryFeedback{};
    KeckSlurry::Params kp;
    kp.fluid_consistency = sim.fluid().consistency;
    kp.fluid_flow_index = sim.fluid().flow_index;
    kp.law.saturation_concentration = transport.params().max_concentration;
    return slurry_feedback(KeckSlurry(kp), sim.fluid(), transport.params());
  }

  // Slurry consistency and density of the current concentrations into the simulator.
  void feed_back(const FractureState& s) {
    if (!feedback_.consistency_ratio && !(feedback_.density && sim_.controls().gravity > 0)) return;
    const VecX c = transport_.concentration(as_span(s.w));
    if (feedback_.consistency_ratio) {
      VecX r(c.size());
      for (Index k = 0; k < c.size(); ++k)
        r[k] = s.w[k] > 0 ? feedback_.consistency_ratio(c[k], s.w[k]) : 1.0;
      sim_.set_consistency_ratio(std::move(r));
    }
    if (feedback_.density && sim_.controls().gravity > 0) {
      const auto& pp = transport_.params().particle;
      VecX rho(c.size());
      for (Index k = 0; k < c.size(); ++k)
        rho[k] = slurry_density(c[k], pp.fluid_density, pp.particle_density);
      sim_.set_density(std::move(rho));
    }
  }

  PlanarFracture& sim_;
  Transport& transport_;
  InletConcentration inlet_;
  SlurryFeedback feedback_;
  ProppantTally tally_;
  std::vector<double> qx_, qz_;
};

}  // namespace proppant::fracture
