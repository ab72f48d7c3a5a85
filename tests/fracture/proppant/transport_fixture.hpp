#pragma once
// Test inputs for the proppant transport: a hydraulic step made up by hand whose widths and edge
// fluxes satisfy the slurry volume balance exactly (what a converged lubrication solve delivers),
// so the tests do not depend on the hydraulic solver.
#include <algorithm>
#include <vector>

#include "proppant/core/rng.hpp"
#include "proppant/fracture/proppant/transport_grid.hpp"

namespace proppant::fracture::testing {

/// One hydraulic step's data, owning its arrays; input() views them.
struct HydraulicStep {
  double dt = 1.0;
  std::vector<double> w0, w1, qx, qz;
  std::vector<SlurrySource> sources;
  TransportStep input() const { return {dt, as_span(w0), as_span(w1), as_span(qx), as_span(qz), sources}; }
};

/// W^{n+1} from W^n, the fluxes and the sources by the slurry volume balance (no leak-off):
/// W1 = W0 + dt (sum Q - sum_e L_e q_e,out) / A.
inline std::vector<double> balanced_end_width(const TransportGrid& g, const HydraulicStep& s) {
  std::vector<double> w1 = s.w0;
  const double a = g.cell_area();
  for (Index j = 0; j < g.nz; ++j)
    for (Index i = 0; i + 1 < g.nx; ++i) {
      const double v = s.dt * s.qx[static_cast<std::size_t>(g.x_edge(i, j))] * g.hz / a;
      w1[static_cast<std::size_t>(g.cell(i, j))] -= v;
      w1[static_cast<std::size_t>(g.cell(i + 1, j))] += v;
    }
  for (Index j = 0; j + 1 < g.nz; ++j)
    for (Index i = 0; i < g.nx; ++i) {
      const double v = s.dt * s.qz[static_cast<std::size_t>(g.z_edge(i, j))] * g.hx / a;
      w1[static_cast<std::size_t>(g.cell(i, j))] -= v;
      w1[static_cast<std::size_t>(g.cell(i, j + 1))] += v;
    }
  for (const auto& src : s.sources) w1[static_cast<std::size_t>(src.cell)] += s.dt * src.rate / a;
  return w1;
}

/// A step with random edge fluxes: a divergence-free circulation from a random stream function
/// (vertex values up to psi_max [m^3/s], zero on the boundary, q_x = dpsi/dz, q_z = -dpsi/dx) plus
/// a random divergent part of magnitude up to q_max [m^2/s] (either sign), and the given sources;
/// W1 from the balance. The circulation moves proppant far (many sub-steps) without changing the
/// widths much. w0 must be wide enough for W1 >= 0 (the caller checks).
inline HydraulicStep random_step(const TransportGrid& g, const std::vector<double>& w0, double q_max,
                                 double dt, std::vector<SlurrySource> sources, Rng& rng,
                                 double psi_max = 0.0) {
  HydraulicStep s;
  s.dt = dt;
  s.w0 = w0;
  s.qx.resize(static_cast<std::size_t>(g.x_edges()));
  s.qz.resize(static_cast<std::size_t>(g.z_edges()));
  for (auto& q : s.qx) q = rng.uniform(-q_max, q_max);
  for (auto& q : s.qz) q = rng.uniform(-q_max, q_max);
  // psi at vertex (i + 1/2, j + 1/2), i < nx - 1, j < nz - 1; zero outside.
  std::vector<double> psi(static_cast<std::size_t>(std::max<Index>(0, (g.nx - 1) * (g.nz - 1))));
  for (auto& p : psi) p = rng.uniform(-psi_max, psi_max);
  const auto at = [&](Index i, Index j) {
    return (i < 0 || j < 0 || i >= g.nx - 1 || j >= g.nz - 1)
               ? 0.0
               : psi[static_cast<std::size_t>(i + (g.nx - 1) * j)];
  };
  for (Index j = 0; j < g.nz; ++j)
    for (Index i = 0; i + 1 < g.nx; ++i)
      s.qx[static_cast<std::size_t>(g.x_edge(i, j))] += (at(i, j) - at(i, j - 1)) / g.hz;
  for (Index j = 0; j + 1 < g.nz; ++j)
    for (Index i = 0; i < g.nx; ++i)
      s.qz[static_cast<std::size_t>(g.z_edge(i, j))] -= (at(i, j) - at(i - 1, j)) / g.hx;
  s.sources = std::move(sources);
  s.w1 = balanced_end_width(g, s);
  return s;
}

/// A static step (no flux, constant width).
inline HydraulicStep static_step(const TransportGrid& g, const std::vector<double>& w, double dt) {
  HydraulicStep s;
  s.dt = dt;
  s.w0 = s.w1 = w;
  s.qx.assign(static_cast<std::size_t>(g.x_edges()), 0.0);
  s.qz.assign(static_cast<std::size_t>(g.z_edges()), 0.0);
  return s;
}

}  // namespace proppant::fracture::testing
