#pragma once
/// \file
/// Re-meshing. (1) Domain doubling (PyFrac 1.1.1, fracture.py: remesh; controller.py): when the front
/// reaches the outer rings, the state moves to a mesh with the same nx x nz and twice the extent
/// about the same centre. For odd nx, nz every coarse centre is a fine centre, so:
///  * widths (and w_max, the proppant pack width) coarsen with the volume-exact weights
///    w_C = (w_c + (1/2) sum of the 4 edge neighbours + (1/4) sum of the 4 corner neighbours) / 4
///    (each fine cell's volume goes, in total, to the coarse cells whose support covers it); fluid
///    that lands in coarse cells outside the coarse footprint is added to the nearest crack cell,
///    so the stored volume is unchanged to round-off;
///  * the level set (re-marched over the whole fine mesh first) is sampled at the coarse centres,
///    the coarse footprint re-traced from it, and the tip velocities follow from the sampled
///    current and previous level sets;
///  * arrival times are sampled at the coarse centres; leak-off totals are summed.
/// (2) Extension along x (extend_length) for fractures whose height is contained: the mesh grows
/// by half its cell count on each side at the same cell size.
/// Units: SI.

#include <algorithm>
#include <cmath>
#include <vector>

#include "proppant/fracture/state.hpp"

namespace proppant::fracture {

namespace detail {

// Signed distance on the whole mesh from the ribbon (inward over the channel) and the tip cells
// (outward over the rest).
inline std::vector<double> full_level_set(const FractureState& s, const std::vector<double>& phi) {
  const Mesh& m = s.mesh;
  std::vector<double> out = phi;
  std::vector<char> inward(static_cast<std::size_t>(m.size()), 0), outward(inward.size(), 0);
  std::vector<Index> seeds_in = s.footprint.ribbon, seeds_out;
  for (const FrontCell& f : s.footprint.tip) seeds_out.push_back(f.cell);
  for (Index c = 0; c < m.size(); ++c) {
    const int st = s.footprint.status[static_cast<std::size_t>(c)];
    if (st == 1 && !std::binary_search(s.footprint.ribbon.begin(), s.footprint.ribbon.end(), c))
      inward[static_cast<std::size_t>(c)] = 1;
    if (st == 0) outward[static_cast<std::size_t>(c)] = 1;
  }
  march_inward(m, out, seeds_in, inward);
  march_outward(m, out, seeds_out, outward);
  return out;
}

// Coarse value at each coarse cell from the fine cells of its support, with weights 1, 1/2, 1/4.
inline VecX coarsen(const Mesh& fine, const Mesh& coarse, const VecX& v, bool average) {
  VecX out = VecX::Zero(coarse.size());
  for (Index C = 0; C < coarse.size(); ++C) {
    const Index c = fine.locate(coarse.x(C), coarse.z(C));
    if (c < 0) continue;
    const Index i = fine.column(c), k = fine.row(c);
    double sum = 0;
    for (Index dk = -1; dk <= 1; ++dk)
      for (Index di = -1; di <= 1; ++di) {
        if (i + di < 0 || k + dk < 0 || i + di >= fine.nx() || k + dk >= fine.nz()) continue;
        const double wgt = (di == 0 ? 1.0 : 0.5) * (dk == 0 ? 1.0 : 0.5);
        sum += wgt * v[fine.index(i + di, k + dk)];
      }
    out[C] = average ? 0.25 * sum : sum;
  }
  return out;
}

inline std::vector<double> sample(const Mesh& fine, const Mesh& coarse, const std::vector<double>& phi) {
  std::vector<double> out(static_cast<std::size_t>(coarse.size()), far_distance);
  for (Index C = 0; C < coarse.size(); ++C) {
    const Index c = fine.locate(coarse.x(C), coarse.z(C));
    if (c >= 0) out[static_cast<std::size_t>(C)] = phi[static_cast<std::size_t>(c)];
  }
  return out;
}

// Re-march a sampled level set from its cells near the front (the accurate samples).
inline void remarch(const Mesh& m, std::vector<double>& phi) {
  std::vector<Index> seeds;
  std::vector<char> out(static_cast<std::size_t>(m.size()), 0), in(out.size(), 0);
  for (Index c = 0; c < m.size(); ++c) {
    const double v = phi[static_cast<std::size_t>(c)];
    if (std::abs(v) < 2.0 * m.diagonal()) {
      seeds.push_back(c);
    } else if (v > 0) {
      out[static_cast<std::size_t>(c)] = 1;
    } else {
      in[static_cast<std::size_t>(c)] = 1;
    }
  }
  march_outward(m, phi, seeds, out);
  march_inward(m, phi, seeds, in);
}

/// The scalar history a new mesh inherits from the old one (time, volumes, last step, counters),
/// with the remeshing counted.
inline void carry_bookkeeping(const FractureState& s, FractureState& c) {
  c.time = s.time;
  c.injected_volume = s.injected_volume;
  c.leaked_volume = s.leaked_volume;
  c.last_dt = s.last_dt;
  c.last_volume_change = s.last_volume_change;
  c.last_leak_volume = s.last_leak_volume;
  c.steps = s.steps;
  c.remeshings = s.remeshings + 1;
}

}  // namespace detail

/// The state on the doubled mesh (see the file comment).
inline FractureState remesh(const FractureState& s) {
  const Mesh& fine = s.mesh;
  const Mesh coarse = fine.coarsened(2.0);
  FractureState c(coarse);
  detail::carry_bookkeeping(s, c);
  // Level sets and footprint.
  c.phi = detail::sample(fine, coarse, detail::full_level_set(s, s.phi));
  detail::remarch(coarse, c.phi);
  c.phi_prev = detail::sample(fine, coarse, detail::full_level_set(s, s.phi_prev));
  detail::remarch(coarse, c.phi_prev);
  std::vector<Index> inner, candidates;
  for (Index k = 0; k < coarse.size(); ++k)
    (c.phi[static_cast<std::size_t>(k)] <= -0.5 * coarse.diagonal() ? inner : candidates).push_back(k);
  c.footprint = update_lists(coarse, inner, reconstruct_front(coarse, c.phi, candidates), c.phi);
  for (const FrontCell& f : c.footprint.tip) {
    const double dt = s.last_dt > 0 ? s.last_dt : 1.0;
    c.tip_velocity.push_back(std::max(
        0.0, -(c.phi[static_cast<std::size_t>(f.cell)] - c.phi_prev[static_cast<std::size_t>(f.cell)]) / dt));
  }
  // Widths: volume-exact coarsening, stray volume to the nearest crack cell.
  c.w = detail::coarsen(fine, coarse, s.w, true);
  c.w_max = detail::coarsen(fine, coarse, s.w_max, true);
  c.min_width = detail::coarsen(fine, coarse, s.min_width, true);
  c.leaked = detail::coarsen(fine, coarse, s.leaked, false);
  c.last_dw = detail::coarsen(fine, coarse, s.last_dw, true);
  for (Index k = 0; k < coarse.size(); ++k) {
    if (c.footprint.status[static_cast<std::size_t>(k)] != 0 || c.w[k] == 0.0) continue;
    Index best = -1;
    double dist = 1e300;
    for (Index q : c.crack()) {
      const double d = std::hypot(coarse.x(q) - coarse.x(k), coarse.z(q) - coarse.z(k));
      if (d < dist) dist = d, best = q;
    }
    if (best >= 0) c.w[best] += c.w[k];
    c.w[k] = 0.0;
  }
  // Times.
  for (Index k = 0; k < coarse.size(); ++k) {
    const Index f = fine.locate(coarse.x(k), coarse.z(k));
    if (f >= 0) {
      c.arrival[k] = s.arrival[f];
      c.vertex_arrival[k] = s.vertex_arrival[f];
    }
    if (c.footprint.status[static_cast<std::size_t>(k)] != 0 && std::isnan(c.arrival[k]))
      c.arrival[k] = s.time;
  }
  for (std::size_t k = 0; k < c.footprint.tip.size(); ++k) {
    const FrontCell& f = c.footprint.tip[k];
    const double v = c.tip_velocity[k];
    if (std::isnan(c.vertex_arrival[f.cell])) c.vertex_arrival[f.cell] = v > 0 ? s.time - f.l / v : s.time;
  }
  // Pressures are set by the caller from the coarse elasticity (p = C w + sigma).
  return c;
}

/// The state on a mesh extended along x (mesh extension for height-contained growth, PyFrac's
/// meshExtension): the same cells, (nx - 1)/2 more on each side, so nx -> 2 nx - 1. Every field is
/// copied cell by cell; nothing is interpolated and the stored volume is unchanged exactly.
inline FractureState extend_length(const FractureState& s) {
  const Mesh& m = s.mesh;
  const Index ext = (m.nx() - 1) / 2;
  const Mesh big = Mesh::from_cells(m.nx() + 2 * ext, m.nz(), m.x_min() - static_cast<double>(ext) * m.hx(),
                                    m.z_min(), m.hx(), m.hz());
  FractureState c(big);
  auto map = [&](Index cell) { return big.index(m.column(cell) + ext, m.row(cell)); };
  for (Index k = 0; k < m.size(); ++k) {
    const Index K = map(k);
    c.w[K] = s.w[k];
    c.p[K] = s.p[k];
    c.phi[static_cast<std::size_t>(K)] = s.phi[static_cast<std::size_t>(k)];
    c.phi_prev[static_cast<std::size_t>(K)] = s.phi_prev[static_cast<std::size_t>(k)];
    c.arrival[K] = s.arrival[k];
    c.vertex_arrival[K] = s.vertex_arrival[k];
    c.w_max[K] = s.w_max[k];
    c.leaked[K] = s.leaked[k];
    c.min_width[K] = s.min_width[k];
    c.last_dw[K] = s.last_dw[k];
  }
  Footprint& f = c.footprint;
  f.status.assign(static_cast<std::size_t>(big.size()), 0);
  for (Index k = 0; k < m.size(); ++k)
    f.status[static_cast<std::size_t>(map(k))] = s.footprint.status[static_cast<std::size_t>(k)];
  for (Index q : s.footprint.channel) f.channel.push_back(map(q));
  for (Index q : s.footprint.ribbon) f.ribbon.push_back(map(q));
  for (Index q : s.footprint.newly_channel) f.newly_channel.push_back(map(q));
  for (FrontCell t : s.footprint.tip) {
    t.cell = map(t.cell);
    f.tip.push_back(t);
  }
  for (FrontCell t : s.footprint.traversed) {
    t.cell = map(t.cell);
    f.traversed.push_back(t);
  }
  std::sort(f.ribbon.begin(), f.ribbon.end());
  for (Index q : s.closed) c.closed.push_back(map(q));
  c.tip_velocity = s.tip_velocity;
  detail::carry_bookkeeping(s, c);
  return c;
}

}  // namespace proppant::fracture
