#pragma once
/// \file
/// Proppant transport in a planar fracture on a given cell grid, independent of the hydraulic
/// solver: ProppantTransport<Settling, Slip, Scheme> advances the proppant volume per unit area
/// m = c W through one hydraulic step from the widths at its start and end, the slurry fluxes
/// through the cell edges and the injection sources (TransportStep, transport_grid.hpp).
///
/// Model (volume form; both phases incompressible). Proppant balance, eq. (5.10) divided by rho_p:
///     d(cW)/dt + div(c W u_p) = c_in Q / A        (sources: the injected slurry's proppant)
/// with the slurry balance dW/dt + div(q_s) + q_L = Q/A solved by the hydraulic step, where
/// q_s = W[(1 - c) u_f + c u_p] is the slurry volume flux (the sum of the fluid and proppant
/// balances; multiplied by the densities it gives (5.7)-(5.9)). Along the fracture (x and the
/// convective part in z) u_p = h u_f, eq. (5.2), so the proppant flux through an edge is
///     F_conv = q_s * c h / ((1 - c) + c h)   per unit length            (h = 1: F = c q_s)
/// and settling adds, on horizontal edges, the downward flux F_set = c W u_set(c, W).
///
/// Scheme. Cell-centred finite volumes, explicit, sub-stepped inside the hydraulic step
/// (widths linear in time between W^n and W^{n+1}, fluxes constant):
///     m_i <- m_i + (dt_s / A) [ sum_e L_e F_e,in - sum_e L_e F_e,out + c_in Q ]
/// * c on an edge: the donor (upwind) cell's value (DonorCell) or a limited MUSCL face value
///   (Muscl<MinMod>, Muscl<VanLeer>), reconstruction.hpp; h and u_set are evaluated there with the
///   edge aperture w_e = (W_L + W_R)/2 at the middle of the sub-step. Donor for settling: the
///   upper cell.
/// * Packing: a cell at c_max (within 1e-9) is immobile (no outflow); inflows into any cell are cut
///   to its room c_max min(W(t_sub end), W^{n+1}) A - m A (detail/transfers.hpp), so c <= c_max
///   now and for the rest of the step; an injection refused that way is reported as screened out.
/// * Bridging: no proppant crosses an edge whose narrower side is below lambda_b d (at the middle
///   of the sub-step, so that a cell opening from W = 0 takes proppant as soon as it is wide enough).
/// * Positivity: sub-steps obey the Courant limit of TransportParams and dt_s * outflow <= m A.
/// Properties (tested): proppant volume is conserved to rounding (stored = admitted); 0 <= c <=
/// c_max; a uniform c with h = 1 and no settling stays exactly uniform for any consistent fluxes.
///
/// Interface for the hydraulic solver, per step: (1) solve the EHL step with c^n (slurry rheology
/// from slurry_rheology.hpp, density (5.8) in the gravity term) and the contact constraint
/// w >= minimum_width(); (2) call step() with W^n, W^{n+1}, the converged edge fluxes and the
/// sources; (3) read concentration(W^{n+1}) for the next step. After a remesh, map m with the same
/// volume-exact weights as w and call set_proppant_width().
/// Units: SI. References: the dissertation, section 5.2.4, eqs. (5.1), (5.2), (5.7)-(5.10).

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/fracture/proppant/detail/transfers.hpp"
#include "proppant/fracture/proppant/reconstruction.hpp"
#include "proppant/fracture/proppant/settling.hpp"
#include "proppant/fracture/proppant/slip.hpp"
#include "proppant/fracture/proppant/transport_grid.hpp"
#include "proppant/fracture/proppant/transport_params.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::fracture {

/// Proppant transport engine; see the file comment for the model, the scheme and the interface.
template <SettlingModel Settling, SlipModel Slip, Reconstruction Scheme = DonorCell>
class ProppantTransport {
 public:
  using Params = TransportParams;
  static constexpr const char* component = "ProppantTransport";

  explicit ProppantTransport(TransportGrid grid, Params params = {})
      : grid_(validated(grid)), params_(validated(params)), settling_(params_.particle) {
    m_ = VecX::Zero(grid_.cells());
  }

  /// Advance the proppant through one hydraulic step; throws InvalidParameter on bad input
  /// (sizes, non-finite values, a width below the pack) and InstabilityError if the sub-step
  /// budget runs out.
  TransportReport step(const TransportStep& in);

  /// Proppant volume per unit area m = c W per cell [m].
  const VecX& proppant_width() const { return m_; }
  /// Replace the state (initial placement, or m mapped onto a new grid after a remesh).
  void set_proppant_width(const VecX& m, const TransportGrid& grid);
  void set_proppant_width(const VecX& m) { set_proppant_width(m, grid_); }

  /// c = m / W per cell [-] (0 where W = 0) for the given widths (size nx nz).
  VecX concentration(std::span<const double> width) const;
  /// Per-cell minimum width m / c_max [m]: the contact constraint on the proppant pack.
  VecX minimum_width() const { return m_ / params_.max_concentration; }
  /// Stored proppant volume sum m A [m^3].
  double stored_volume() const { return m_.sum() * grid_.cell_area(); }
  /// Proppant volume admitted by the sources since construction (or the last set/load) [m^3].
  double admitted_volume() const { return admitted_; }
  /// Proppant volume the sources offered but a full cell refused [m^3].
  double screened_out_volume() const { return screened_out_; }
  /// Time advanced by step() since construction [s].
  double time() const { return time_; }

  const TransportGrid& grid() const { return grid_; }
  const Params& params() const { return params_; }
  const Settling& settling() const { return settling_; }
  const Slip& slip() const { return slip_; }

  /// The state as a checkpoint section body (io/checkpoint.hpp): grid sizes, m, counters.
  void save(io::BinaryOut& out) const {
    out << grid_.nx << grid_.nz << time_ << admitted_ << screened_out_ << m_;
  }
  /// Restore what save() wrote; the grid sizes must match this engine's.
  void load(io::BinaryIn& in) {
    in.expect(grid_.nx, "ProppantTransport nx");
    in.expect(grid_.nz, "ProppantTransport nz");
    VecX m;
    in >> time_ >> admitted_ >> screened_out_ >> m;
    if (m.size() != grid_.cells())
      throw IoError("checkpoint " + in.where() + ": proppant width has the wrong size");
    m_ = m;
  }

 private:
  static TransportGrid validated(const TransportGrid& g) {
    g.validate(component);
    return g;
  }
  static Params validated(const Params& p) {
    p.validate(component);
    return p;
  }
  void check_input(const TransportStep& in) const;
  /// Proppant fraction of the slurry flux, c h / ((1-c) + c h), at face value c and aperture w.
  double carried_fraction(double c, double w) const {
    const double h = slip_.ratio(c, params_.particle.particle_diameter / w);
    return c * h / ((1.0 - c) + c * h);
  }
  /// The proppant velocity over the slurry velocity q/W, h / ((1-c) + c h), for the Courant limit.
  double velocity_ratio(double c, double w) const {
    const double h = slip_.ratio(c, params_.particle.particle_diameter / w);
    return h / ((1.0 - c) + c * h);
  }

  TransportGrid grid_;
  Params params_;
  Settling settling_;
  Slip slip_{};
  VecX m_;
  double time_ = 0.0;
  double admitted_ = 0.0;
  double screened_out_ = 0.0;
};

template <SettlingModel Settling, SlipModel Slip, Reconstruction Scheme>
void ProppantTransport<Settling, Slip, Scheme>::set_proppant_width(const VecX& m, const TransportGrid& grid) {
  grid.validate(component);
  if (m.size() != grid.cells())
    throw InvalidParameter(std::string(component) + ": proppant width has " + std::to_string(m.size()) +
                           " values for " + std::to_string(grid.cells()) + " cells");
  for (Index k = 0; k < m.size(); ++k)
    if (!(std::isfinite(m[k]) && m[k] >= 0.0))
      throw_invalid(component, "proppant_width at cell " + grid.describe(k), m[k], "[0, inf)");
  grid_ = grid;
  m_ = m;
  admitted_ = stored_volume();
  screened_out_ = 0.0;
}

template <SettlingModel Settling, SlipModel Slip, Reconstruction Scheme>
VecX ProppantTransport<Settling, Slip, Scheme>::concentration(std::span<const double> width) const {
  if (static_cast<Index>(width.size()) != grid_.cells())
    throw InvalidParameter(std::string(component) + "::concentration: width has " +
                           std::to_string(width.size()) + " values for " + std::to_string(grid_.cells()) +
                           " cells");
  VecX c(grid_.cells());
  for (Index k = 0; k < c.size(); ++k) {
    const double w = width[static_cast<std::size_t>(k)];
    c[k] = w > 0.0 ? std::min(m_[k] / w, params_.max_concentration) : 0.0;
  }
  return c;
}

template <SettlingModel Settling, SlipModel Slip, Reconstruction Scheme>
void ProppantTransport<Settling, Slip, Scheme>::check_input(const TransportStep& in) const {
  const std::string who = std::string(component) + "::step";
  require_positive(who, "dt", in.dt);
  const auto size_check = [&](std::string_view name, std::size_t got, Index want) {
    if (static_cast<Index>(got) != want)
      throw InvalidParameter(who + ": " + std::string(name) + " has " + std::to_string(got) +
                             " values, the grid (" + std::to_string(grid_.nx) + " x " +
                             std::to_string(grid_.nz) + ") needs " + std::to_string(want));
  };
  size_check("width_start", in.width_start.size(), grid_.cells());
  size_check("width_end", in.width_end.size(), grid_.cells());
  size_check("flux_x", in.flux_x.size(), grid_.x_edges());
  size_check("flux_z", in.flux_z.size(), grid_.z_edges());
  const double cmax = params_.max_concentration;
  for (Index k = 0; k < grid_.cells(); ++k) {
    const auto u = static_cast<std::size_t>(k);
    for (auto [name, w] :
         {std::pair{"width_start", in.width_start[u]}, std::pair{"width_end", in.width_end[u]}}) {
      if (!(std::isfinite(w) && w >= 0.0))
        throw_invalid(who, std::string(name) + " at cell " + grid_.describe(k), w, "[0, inf)");
      if (m_[k] - cmax * w > 1e-9 * m_[k])
        throw InvalidParameter(
            who + ": " + name + " = " + proppant::detail::format_value(w) + " m at cell " +
            grid_.describe(k) +
            " is below the pack width m / c_max = " + proppant::detail::format_value(m_[k] / cmax) +
            " m; the hydraulic solve must hold w >= minimum_width() (contact on the proppant)");
    }
  }
  // Names are built only on failure (this runs every step).
  for (std::size_t e = 0; e < in.flux_x.size(); ++e)
    if (!std::isfinite(in.flux_x[e])) require_finite(who, "flux_x[" + std::to_string(e) + "]", in.flux_x[e]);
  for (std::size_t e = 0; e < in.flux_z.size(); ++e)
    if (!std::isfinite(in.flux_z[e])) require_finite(who, "flux_z[" + std::to_string(e) + "]", in.flux_z[e]);
  for (std::size_t s = 0; s < in.sources.size(); ++s) {
    const SlurrySource& src = in.sources[s];
    const std::string tag = "sources[" + std::to_string(s) + "]";
    if (src.cell < 0 || src.cell >= grid_.cells())
      throw_invalid(who, tag + ".cell", static_cast<double>(src.cell),
                    "[0, " + std::to_string(grid_.cells() - 1) + "]");
    require_non_negative(who, tag + ".rate", src.rate);
    require_in_range(who, tag + ".concentration", src.concentration, 0.0, cmax, Bound::closed, Bound::open);
  }
}

template <SettlingModel Settling, SlipModel Slip, Reconstruction Scheme>
TransportReport ProppantTransport<Settling, Slip, Scheme>::step(const TransportStep& in) {
  check_input(in);
  const Index nx = grid_.nx, nz = grid_.nz, n = grid_.cells();
  const auto un = static_cast<std::size_t>(n);
  const double area = grid_.cell_area(), cmax = params_.max_concentration;
  const double bridge = params_.bridging_width();
  std::vector<double> wa(un), wm(un), c(un), rate(un), outflow(un), room(un), in_v(un), out_v(un), alpha(un);
  std::vector<char> mobile(un);
  // A proppant flux out of a donor: convective (q_abs = |q_s|) or settling; nu_rate is the edge
  // Courant number per second, (proppant speed in the donor) / (centre distance).
  struct Candidate {
    Index up, donor, receiver;
    double len, q_abs, nu_rate;
    bool settling;
  };
  // An edge is bridged for the whole step if one of its cells stays narrower than lambda_b d
  // (widths are linear in time, so the ends of the step decide).
  const auto narrow_all_step = [&](Index k) {
    const auto u = static_cast<std::size_t>(k);
    return in.width_start[u] < bridge && in.width_end[u] < bridge;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(static_cast<std::size_t>(grid_.x_edges() + 2 * grid_.z_edges()));
  std::vector<detail::Transfer> transfers;
  transfers.reserve(candidates.capacity() + in.sources.size());
  TransportReport report;
  double t = 0.0;

  while (t < in.dt) {
    if (++report.substeps > params_.max_substeps)
      throw InstabilityError(std::string(component) + ": more than " + std::to_string(params_.max_substeps) +
                             " sub-steps in one step of dt = " + proppant::detail::format_value(in.dt) +
                             " s at t = " + proppant::detail::format_value(time_ + t) +
                             " s (fluxes too fast for the widths; raise max_substeps or shorten dt)");
    const double theta_a = t / in.dt;
    for (std::size_t k = 0; k < un; ++k) {
      wa[k] = in.width_start[k] + theta_a * (in.width_end[k] - in.width_start[k]);
      const double mk = m_[static_cast<Index>(k)];
      c[k] = wa[k] > 0.0 ? std::min(mk / wa[k], cmax) : 0.0;
      mobile[k] = mk > 0.0 && wa[k] > 0.0 && mk < cmax * wa[k] * (1.0 - 1e-9);
      rate[k] = outflow[k] = 0.0;
    }
    // Pass 1: which edges may carry proppant, and the Courant rates (apertures at the sub-step
    // start, at least lambda_b d: an estimate; pass 2 decides bridging at the sub-step's middle).
    candidates.clear();
    const auto candidate = [&](Index u, Index d, Index r, double len, double h_normal, double q_abs,
                               bool settling) {
      const auto ud = static_cast<std::size_t>(d);
      const double w_e = std::max(bridge, 0.5 * (wa[ud] + wa[static_cast<std::size_t>(r)]));
      const double speed = settling ? w_e * settling_.velocity(c[ud], w_e) / wa[ud]
                                    : q_abs * velocity_ratio(c[ud], w_e) / wa[ud];
      const double nu_rate = speed / h_normal;
      rate[ud] += nu_rate;
      candidates.push_back({u, d, r, len, q_abs, nu_rate, settling});
    };
    for (Index j = 0; j < nz; ++j) {
      for (Index i = 0; i + 1 < nx; ++i) {
        const double q = in.flux_x[static_cast<std::size_t>(grid_.x_edge(i, j))];
        if (q == 0.0) continue;
        const Index l = grid_.cell(i, j), r = l + 1;
        if (narrow_all_step(l) || narrow_all_step(r)) continue;
        const bool pos = q > 0.0;
        const Index d = pos ? l : r;
        if (!mobile[static_cast<std::size_t>(d)]) continue;
        const Index u = pos ? (i >= 1 ? l - 1 : -1) : (i + 2 < nx ? r + 1 : -1);
        candidate(u, d, pos ? r : l, grid_.hz, grid_.hx, std::abs(q), false);
      }
    }
    for (Index j = 0; j + 1 < nz; ++j) {
      for (Index i = 0; i < nx; ++i) {
        const Index b = grid_.cell(i, j), top = b + nx;
        if (narrow_all_step(b) || narrow_all_step(top)) continue;
        const double q = in.flux_z[static_cast<std::size_t>(grid_.z_edge(i, j))];
        const bool up = q > 0.0;
        const Index d = up ? b : top;
        if (q != 0.0 && mobile[static_cast<std::size_t>(d)]) {
          const Index u = up ? (j >= 1 ? b - nx : -1) : (j + 2 < nz ? top + nx : -1);
          candidate(u, d, up ? top : b, grid_.hx, grid_.hz, std::abs(q), false);
        }
        if (mobile[static_cast<std::size_t>(top)])  // settling: donor = upper cell
          candidate(j + 2 < nz ? top + nx : -1, top, b, grid_.hx, grid_.hz, 0.0, true);
      }
    }
    // An injecting source replaces its cell's slurry at Q / (W A): part of the Courant limit.
    for (const SlurrySource& s : in.sources) {
      const auto k = static_cast<std::size_t>(s.cell);
      const double w = std::max(wa[k], in.width_end[k]);
      if (s.concentration * s.rate > 0.0 && w > 0.0) rate[k] += s.rate / (w * area);
    }
    double dts = in.dt - t;
    for (std::size_t k = 0; k < un; ++k)
      if (rate[k] > 0.0) dts = std::min(dts, params_.courant / rate[k]);
    if (t + dts >= in.dt * (1.0 - 1e-12)) dts = in.dt - t;
    // Pass 2: bridging and apertures at the sub-step's middle, face values (time-centred with the
    // edge Courant number), flux rates [m^3/s].
    const double theta_m = (t + 0.5 * dts) / in.dt;
    for (std::size_t k = 0; k < un; ++k)
      wm[k] = in.width_start[k] + theta_m * (in.width_end[k] - in.width_start[k]);
    transfers.clear();
    for (const Candidate& e : candidates) {
      const auto ud = static_cast<std::size_t>(e.donor), ur = static_cast<std::size_t>(e.receiver);
      if (std::min(wm[ud], wm[ur]) < bridge) continue;
      const double w_e = 0.5 * (wm[ud] + wm[ur]);
      const double cu =
          (e.up >= 0 && wa[static_cast<std::size_t>(e.up)] > 0.0) ? c[static_cast<std::size_t>(e.up)] : c[ud];
      const double nu = std::min(1.0, e.nu_rate * dts);
      const double cf = std::clamp(Scheme::face(cu, c[ud], c[ur], nu), 0.0, cmax);
      const double flux =
          e.settling ? cf * w_e * settling_.velocity(cf, w_e) : e.q_abs * carried_fraction(cf, w_e);
      if (!(flux > 0.0)) continue;
      outflow[ud] += flux * e.len;
      transfers.push_back({e.donor, e.receiver, flux * e.len});
    }
    // Positivity: no cell sends more than it holds (binds only where a face value exceeds the
    // donor's own concentration).
    for (std::size_t k = 0; k < un; ++k)
      if (outflow[k] > 0.0) dts = std::min(dts, m_[static_cast<Index>(k)] * area / outflow[k]);
    const double theta_b = (t + dts) / in.dt;
    for (std::size_t k = 0; k < un; ++k) {
      const double wb = in.width_start[k] + theta_b * (in.width_end[k] - in.width_start[k]);
      room[k] = std::max(0.0, (cmax * std::min(wb, in.width_end[k]) - m_[static_cast<Index>(k)]) * area);
    }
    for (auto& tr : transfers) tr.volume *= dts;
    const std::size_t first_source = transfers.size();
    double offered = 0.0;
    for (const SlurrySource& s : in.sources) {
      const double v = s.concentration * s.rate * dts;
      if (v <= 0.0) continue;
      offered += v;
      transfers.push_back({-1, s.cell, v});
    }
    if (detail::limit_to_room(transfers, room, in_v, out_v, alpha)) ++report.room_limited;
    double admitted = 0.0;
    for (std::size_t k = first_source; k < transfers.size(); ++k) admitted += transfers[k].volume;
    for (const auto& tr : transfers) {
      if (tr.from >= 0) m_[tr.from] -= tr.volume / area;
      m_[tr.to] += tr.volume / area;
    }
    // Rounding can leave -1e-20 where a cell was emptied exactly; anything larger is a bug.
    for (Index k = 0; k < n; ++k) {
      if (m_[k] < 0.0) {
        if (m_[k] < -1e-12 * cmax *
                        std::max(in.width_start[static_cast<std::size_t>(k)],
                                 in.width_end[static_cast<std::size_t>(k)]))
          throw InstabilityError(std::string(component) + ": proppant width " +
                                 proppant::detail::format_value(m_[k]) + " m < 0 at cell " +
                                 grid_.describe(k) +
                                 ", t = " + proppant::detail::format_value(time_ + t + dts) + " s");
        m_[k] = 0.0;
      }
    }
    report.injected += offered;
    report.admitted += admitted;
    t += dts;
  }
  report.screened_out = report.injected - report.admitted;
  admitted_ += report.admitted;
  screened_out_ += report.screened_out;
  time_ += in.dt;
  return report;
}

}  // namespace proppant::fracture
