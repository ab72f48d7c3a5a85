#pragma once
/// \file
/// Signed distance to the fracture front on the mesh: the Eikonal equation |grad phi| = 1 solved
/// by the fast marching method (Sethian 1996) with a binary heap, first-order upwind:
///   ((phi - a) / hx)^2 + ((phi - b) / hz)^2 = 1,  a = min(phi_left, phi_right), b = min(phi_bottom, phi_top)
/// over known neighbours; where only one direction is known, or the two-sided root would fall
/// below max(a, b) (|a - b| beyond the causal range), the one-sided update min(a + hx, b + hz).
/// A linear phi (a straight front) is reproduced exactly; a curved front to O(h).
///
/// Convention (PyFrac's ILSA, Peirce & Detournay 2008): phi < 0 inside the fracture, phi > 0 outside.
/// march_outward() extends phi from seed cells (the ribbon or tip cells, whose values are known)
/// into cells of a region with larger phi; march_inward() does the same towards the inside (the
/// sign is flipped, marched, flipped back). Cells outside the region keep their value.
/// Units: m.

#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/fracture/mesh.hpp"

namespace proppant::fracture {

/// A value that stands for "not computed" (far from the front).
inline constexpr double far_distance = 1e50;

namespace detail {

/// The upwind update of one cell from the known values in d (far_distance where unknown).
inline double eikonal_update(const Mesh& mesh, const std::vector<double>& d, const std::vector<char>& known,
                             Index c) {
  double a = far_distance, b = far_distance;
  const auto nb = mesh.neighbours(c);
  for (int s = 0; s < 2; ++s)
    if (nb[s] >= 0 && known[static_cast<std::size_t>(nb[s])])
      a = std::min(a, d[static_cast<std::size_t>(nb[s])]);
  for (int s = 2; s < 4; ++s)
    if (nb[s] >= 0 && known[static_cast<std::size_t>(nb[s])])
      b = std::min(b, d[static_cast<std::size_t>(nb[s])]);
  const double hx = mesh.hx(), hz = mesh.hz();
  if (a >= far_distance && b >= far_distance) return far_distance;
  if (a >= far_distance) return b + hz;
  if (b >= far_distance) return a + hx;
  // Two-sided root of (phi - a)^2 / hx^2 + (phi - b)^2 / hz^2 = 1.
  const double ix2 = 1.0 / (hx * hx), iz2 = 1.0 / (hz * hz);
  const double A = ix2 + iz2, B = -2.0 * (a * ix2 + b * iz2), C = a * a * ix2 + b * b * iz2 - 1.0;
  const double disc = B * B - 4.0 * A * C;
  if (disc >= 0.0) {
    const double phi = (-B + std::sqrt(disc)) / (2.0 * A);
    if (phi >= std::max(a, b)) return phi;
  }
  return std::min(a + hx, b + hz);
}

/// March from the seeds into the region cells in order of increasing d (d >= seed values).
inline void march(const Mesh& mesh, std::vector<double>& d, const std::vector<Index>& seeds,
                  const std::vector<char>& region) {
  const std::size_t n = static_cast<std::size_t>(mesh.size());
  std::vector<char> known(n, 0), in_region = region;
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for (Index s : seeds) {
    known[static_cast<std::size_t>(s)] = 1;
    in_region[static_cast<std::size_t>(s)] = 0;
  }
  // Region cells start unknown; each neighbour of a seed gets a tentative value.
  for (std::size_t c = 0; c < n; ++c)
    if (in_region[c]) d[c] = far_distance;
  auto relax_neighbours = [&](Index c) {
    for (Index nb : mesh.neighbours(c)) {
      if (nb < 0 || known[static_cast<std::size_t>(nb)] || !in_region[static_cast<std::size_t>(nb)]) continue;
      const double v = eikonal_update(mesh, d, known, nb);
      if (v < d[static_cast<std::size_t>(nb)]) {
        d[static_cast<std::size_t>(nb)] = v;
        heap.push({v, nb});
      }
    }
  };
  for (Index s : seeds) relax_neighbours(s);
  while (!heap.empty()) {
    const auto [v, c] = heap.top();
    heap.pop();
    if (known[static_cast<std::size_t>(c)] || v > d[static_cast<std::size_t>(c)]) continue;  // stale entry
    known[static_cast<std::size_t>(c)] = 1;
    relax_neighbours(c);
  }
}

}  // namespace detail

/// Extend phi outward (increasing values) from the seed cells into the cells flagged in region.
inline void march_outward(const Mesh& mesh, std::vector<double>& phi, const std::vector<Index>& seeds,
                          const std::vector<char>& region) {
  detail::march(mesh, phi, seeds, region);
}

/// Extend phi inward (decreasing values) from the seed cells into the cells flagged in region.
inline void march_inward(const Mesh& mesh, std::vector<double>& phi, const std::vector<Index>& seeds,
                         const std::vector<char>& region) {
  std::vector<double> flipped(phi.size());
  for (std::size_t c = 0; c < phi.size(); ++c) flipped[c] = -phi[c];
  detail::march(mesh, flipped, seeds, region);
  for (std::size_t c = 0; c < phi.size(); ++c)
    if (region[c]) phi[c] = flipped[c] >= far_distance ? -far_distance : -flipped[c];
}

}  // namespace proppant::fracture
