#pragma once
/// \file
/// Internal: the sphere-sphere force pass of the DEM engine. Include
/// proppant/dem/simulation.hpp instead.
///
/// Two passes per step. Pass 1 tests the squared distance of every neighbour-list entry against
/// (r_i + r_j)^2; in a settled bed only about half of the entries touch, so the test is
/// unpredictable: the touching entries are compacted without a branch, and the history of a
/// separated pair is cleared by a bit mask (it holds no slip once the contact ends). Pass 2
/// evaluates the contact law on the touching entries through contact_block(), the one source
/// of the pair kinematics, force and torque, written over a lane type: `double` (one contact)
/// or, where SSE2 exists and all spheres share one radius, mass and material, `Sse2` (two
/// contacts per step, bitwise the results of the `double` lane). Forces are added to the
/// bodies contact by contact in list order in both traversals.

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/dem/contact/contact_law.hpp"
#include "proppant/dem/contact/detail/contact_lanes.hpp"
#include "proppant/dem/detail/dem_monitor.hpp"
#include "proppant/dem/detail/lanes.hpp"
#include "proppant/dem/material.hpp"
#include "proppant/dem/neighbour_list.hpp"

namespace proppant::dem::detail {

/// A contact law whose formula is written over lanes (HertzMindlin::force_lanes): the pair
/// pass calls it directly, two contacts at a time where L = Sse2.
template <class Law, class L>
concept LaneContactLaw = requires(const Law law, const PairMaterial& pm, const ContactLanes<L>& c, L a, L& b,
                                  double dt) {
  law.force_lanes(pm, c, a, a, b, b, b, dt, b, b, b);
};

/// A touching list entry: first particle i and entry e (the partner is list.neighbour[e]).
struct TouchEntry {
  std::int32_t i;
  std::int32_t e;
};

/// What the pair pass reads and writes (raw views of the engine's arrays).
struct PairPassData {
  const Vec3* x;
  const Vec3* v;
  const Vec3* w;
  const double* r;
  const double* im;
  const Index* mat;
  Vec3* F;
  Vec3* T;
  const NeighbourList* list;
  Vec3* hist;
  const PairMaterial* pair;  ///< n_materials^2 pair properties
  std::size_t n_materials;
  bool periodic;
  double dt;
  double overlap_limit;  ///< max_overlap_fraction
};

/// Pass 1: compact the touching entries of the n particles' rows into touch (resized as
/// needed); clear the history of the others. Returns the number of touching entries.
inline std::size_t find_touching(const PairPassData& d, std::size_t n, std::vector<TouchEntry>& touch) {
  const NeighbourList& list = *d.list;
  const std::size_t ne = list.neighbour.size();
  if (touch.size() < ne) touch.resize(ne);
  TouchEntry* tc = touch.data();
  std::size_t nc = 0;
  if (list.offset.empty()) return 0;
  const std::int32_t* off = list.offset.data();
  const std::int32_t* nb = list.neighbour.data();
  const std::uint8_t* img = list.image.data();
  for (std::size_t i = 0; i < n; ++i) {
    const auto e0 = static_cast<std::size_t>(off[i]);
    const auto e1 = static_cast<std::size_t>(off[i + 1]);
    const double xix = d.x[i].x(), xiy = d.x[i].y(), xiz = d.x[i].z(), ri = d.r[i];
    for (std::size_t e = e0; e < e1; ++e) {
      const auto j = static_cast<std::size_t>(nb[e]);
      double dx = xix - d.x[j].x(), dy = xiy - d.x[j].y(), dz = xiz - d.x[j].z();
      if (d.periodic) {
        const Vec3& sh = list.shift(img[e]);
        dx += sh.x();
        dy += sh.y();
        dz += sh.z();
      }
      const double rs = ri + d.r[j];
      const double d2 = dx * dx + dy * dy + dz * dz;
      const bool touching = d2 < rs * rs;
      tc[nc] = {static_cast<std::int32_t>(i), static_cast<std::int32_t>(e)};
      nc += touching ? 1U : 0U;
      const std::uint64_t keep = std::uint64_t{0} - static_cast<std::uint64_t>(touching);
      double* h = d.hist[e].data();
      for (int q = 0; q < 3; ++q) h[q] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(h[q]) & keep);
    }
  }
  return nc;
}

/// One block of lane_width<L> touching contacts (first bodies i[], partners j[], entries e[]):
/// gather, kinematics, contact law (history advanced once), torques, scatter in lane order,
/// overlap check. li, lj: lever arms (radii); radius_sum, reff, meff: per lane; over: the
/// overlap that alarms the monitor, rmin the radius it is measured against.
template <class L, class Law>
PROPPANT_DEM_INLINE void contact_block(const Law& law, const PairMaterial& pm, const PairPassData& d,
                                       const std::size_t* i, const std::size_t* j, const std::size_t* e, L li,
                                       L lj, L radius_sum, L reff, L meff, L over, const double* rmin,
                                       DemMonitor& monitor) {
  constexpr std::size_t W = lane_width<L>;
  auto gather = [&](const Vec3* a, const std::size_t* idx, int k) {
    const double* p[W];
    for (std::size_t q = 0; q < W; ++q) p[q] = a[idx[q]].data() + k;
    return load<L>(p);
  };
  L dx = gather(d.x, i, 0) - gather(d.x, j, 0);
  L dy = gather(d.x, i, 1) - gather(d.x, j, 1);
  L dz = gather(d.x, i, 2) - gather(d.x, j, 2);
  if (d.periodic) {
    const double* s[W];
    for (std::size_t q = 0; q < W; ++q) s[q] = d.list->shift(d.list->image[e[q]]).data();
    const double* s1[W];
    const double* s2[W];
    for (std::size_t q = 0; q < W; ++q) {
      s1[q] = s[q] + 1;
      s2[q] = s[q] + 2;
    }
    dx = dx + load<L>(s);
    dy = dy + load<L>(s1);
    dz = dz + load<L>(s2);
  }
  ContactLanes<L> c;
  pair_normal(dx, dy, dz, radius_sum, c);
  const L vrx = gather(d.v, i, 0) - gather(d.v, j, 0);
  const L vry = gather(d.v, i, 1) - gather(d.v, j, 1);
  const L vrz = gather(d.v, i, 2) - gather(d.v, j, 2);
  const L wx = li * gather(d.w, i, 0) + lj * gather(d.w, j, 0);
  const L wy = li * gather(d.w, i, 1) + lj * gather(d.w, j, 1);
  const L wz = li * gather(d.w, i, 2) + lj * gather(d.w, j, 2);
  slip_kinematics(vrx, vry, vrz, wx, wy, wz, c);
  L f0, f1, f2;
  if constexpr (LaneContactLaw<Law, L>) {
    double* hp[3][W];
    for (std::size_t q = 0; q < W; ++q)
      for (int k = 0; k < 3; ++k) hp[k][q] = d.hist[e[q]].data() + k;
    L h0 = load<L>(hp[0]), h1 = load<L>(hp[1]), h2 = load<L>(hp[2]);
    law.force_lanes(pm, c, reff, meff, h0, h1, h2, d.dt, f0, f1, f2);
    lane_store(h0, hp[0]);
    lane_store(h1, hp[1]);
    lane_store(h2, hp[2]);
  } else {
    static_assert(W == 1, "only a LaneContactLaw runs on wide lanes");
    ContactKinematics k;
    k.normal = Vec3(c.nx, c.ny, c.nz);
    k.overlap = c.overlap;
    k.normal_velocity = c.normal_velocity;
    k.tangential_velocity = Vec3(c.tx, c.ty, c.tz);
    k.effective_radius = reff;
    k.effective_mass = meff;
    const Vec3 fv = law.force(pm, k, d.hist[e[0]], d.dt);
    f0 = fv.x();
    f1 = fv.y();
    f2 = fv.z();
  }
  // torques (-l n) x F on i and j: l (F x n)
  const L cx = f1 * c.nz - f2 * c.ny, cy = f2 * c.nx - f0 * c.nz, cz = f0 * c.ny - f1 * c.nx;
  double fa[3][W], ta[3][W], tb[3][W];
  lane_extract(f0, fa[0]);
  lane_extract(f1, fa[1]);
  lane_extract(f2, fa[2]);
  lane_extract(li * cx, ta[0]);
  lane_extract(li * cy, ta[1]);
  lane_extract(li * cz, ta[2]);
  lane_extract(lj * cx, tb[0]);
  lane_extract(lj * cy, tb[1]);
  lane_extract(lj * cz, tb[2]);
  for (std::size_t q = 0; q < W; ++q) {
    double* Fi = d.F[i[q]].data();
    double* Ti = d.T[i[q]].data();
    double* Fj = d.F[j[q]].data();
    double* Tj = d.T[j[q]].data();
    for (int a = 0; a < 3; ++a) Fi[a] += fa[a][q];
    for (int a = 0; a < 3; ++a) Ti[a] += ta[a][q];
    for (int a = 0; a < 3; ++a) Fj[a] -= fa[a][q];
    for (int a = 0; a < 3; ++a) Tj[a] += tb[a][q];
  }
  const auto big = c.overlap > over;
  if (lane_any(big)) {
    double dl[W];
    lane_extract(c.overlap, dl);
    const int bits = lane_bits(big);
    for (std::size_t q = 0; q < W; ++q)
      if (bits & (1 << q)) monitor.note_overlap(dl[q] / rmin[q], i[q], j[q]);
  }
}

/// Pass 2: the contact law on the nc touching entries tc of n particles; returns the number of
/// contacts evaluated (pairs of two fixed bodies are skipped).
template <class Law>
long long pair_forces(const Law& law, const PairPassData& d, std::size_t n, const TouchEntry* tc,
                      std::size_t nc, DemMonitor& monitor) {
  const std::int32_t* nb = d.list->neighbour.data();
  // Equal spheres (the common case): R* and m* are the same for every pair, no division per
  // contact (same expressions, so the same bits as the per-pair values).
  bool uniform = n > 0;
  const double r0 = n > 0 ? d.r[0] : 0.0, im0 = n > 0 ? d.im[0] : 0.0;
  for (std::size_t i = 0; i < n; ++i) uniform = uniform & (d.r[i] == r0) & (d.im[i] == im0);
  const double inv_msum_u = im0 + im0;
  const double reff_u = r0 * r0 / (r0 + r0);
  const double meff_u = 1.0 / inv_msum_u;
  const bool one_material = d.n_materials == 1;
  const double frac = d.overlap_limit;
  long long contacts = 0;
  std::size_t c0 = 0;
#if defined(__SSE2__)
  if constexpr (LaneContactLaw<Law, Sse2>) {
    if (one_material && uniform && inv_msum_u != 0.0) {
      const Sse2 l2 = splat<Sse2>(r0), rs2 = splat<Sse2>(r0 + r0), reff2 = splat<Sse2>(reff_u),
                 meff2 = splat<Sse2>(meff_u), over2 = splat<Sse2>(frac * r0);
      const double rmin2[2] = {r0, r0};
      for (; c0 + 1 < nc; c0 += 2) {
        const std::size_t is[2] = {static_cast<std::size_t>(tc[c0].i),
                                   static_cast<std::size_t>(tc[c0 + 1].i)};
        const std::size_t es[2] = {static_cast<std::size_t>(tc[c0].e),
                                   static_cast<std::size_t>(tc[c0 + 1].e)};
        const std::size_t js[2] = {static_cast<std::size_t>(nb[es[0]]), static_cast<std::size_t>(nb[es[1]])};
        contact_block<Sse2>(law, d.pair[0], d, is, js, es, l2, l2, rs2, reff2, meff2, over2, rmin2, monitor);
      }
      contacts += static_cast<long long>(c0);
    }
  }
#endif
  const std::size_t nm = d.n_materials;
  for (std::size_t c = c0; c < nc; ++c) {
    const auto i = static_cast<std::size_t>(tc[c].i);
    const auto e = static_cast<std::size_t>(tc[c].e);
    const auto j = static_cast<std::size_t>(nb[e]);
    const double ri = d.r[i], rj = d.r[j];
    const double inv_msum = uniform ? inv_msum_u : d.im[i] + d.im[j];
    if (inv_msum == 0.0) continue;  // two fixed bodies
    ++contacts;
    const double reff = uniform ? reff_u : ri * rj / (ri + rj);
    const double meff = uniform ? meff_u : 1.0 / inv_msum;
    const PairMaterial& pm =
        one_material ? d.pair[0]
                     : d.pair[static_cast<std::size_t>(d.mat[i]) * nm + static_cast<std::size_t>(d.mat[j])];
    const double rmin = std::min(ri, rj);
    contact_block<double>(law, pm, d, &i, &j, &e, ri, rj, ri + rj, reff, meff, frac * rmin, &rmin, monitor);
  }
  return contacts;
}

}  // namespace proppant::dem::detail
