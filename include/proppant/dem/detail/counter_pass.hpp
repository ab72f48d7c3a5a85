#pragma once
/// \file
/// Internal: the plane counters' part of a step (dissertation 6.2.1): after a particle's
/// drift, each counter tests the segment its centre travelled, records a crossing, and flags
/// the particle for removal when the counter deletes what it counts. Include
/// proppant/dem/simulation.hpp instead.
///
/// On a periodic domain centres are wrapped only at list builds, so the segment is first
/// moved into the box (its start wrapped); where its end leaves the box on a periodic axis the
/// image of the segment across that face is tested too. A crossing counts only if its
/// crossing point lies in [lo, hi) on every periodic axis, so a counter spanning the periodic
/// extent sees each crossing exactly once, whichever image the particle is in.

#include <cstddef>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/dem/domain.hpp"
#include "proppant/dem/plane_counter.hpp"

namespace proppant::dem::detail {

/// Particle i (mass m) moved from x0 to x1 in the step ending at time t; remove (resized to n
/// on first use) gets a 1 for it when a deleting counter saw it. Returns true if flagged.
inline bool count_crossings(std::vector<PlaneCounter>& counters, std::size_t i, std::size_t n, const Vec3& x0,
                            const Vec3& x1, double m, double t, const Domain& domain,
                            std::vector<char>& remove) {
  bool flagged = false;
  Vec3 a[4], b[4];
  int images = 1;
  a[0] = x0;
  b[0] = x1;
  if (domain.any_periodic()) {
    a[0] = domain.wrapped(x0);
    b[0] = a[0] + (x1 - x0);
    for (int k = 0; k < 3 && images < 4; ++k) {
      if (!domain.periodic(k)) continue;
      const double L = domain.hi()[k] - domain.lo()[k];
      const double s = b[0][k] >= domain.hi()[k] ? -L : (b[0][k] < domain.lo()[k] ? L : 0.0);
      if (s == 0.0) continue;
      for (int q = 0, m0 = images; q < m0 && images < 4; ++q) {
        a[images] = a[q];
        b[images] = b[q];
        a[images][k] += s;
        b[images][k] += s;
        ++images;
      }
    }
  }
  auto inside = [&](const Vec3& q) {
    for (int k = 0; k < 3; ++k)
      if (domain.periodic(k) && !(q[k] >= domain.lo()[k] && q[k] < domain.hi()[k])) return false;
    return true;
  };
  for (auto& c : counters) {
    int dir = 0;
    for (int q = 0; q < images && dir == 0; ++q) {
      Vec3 point;
      dir = c.crossing(a[q], b[q], &point);
      if (dir != 0 && images > 1 && !inside(point)) dir = 0;
    }
    if (dir == 0) continue;
    c.record(dir, m, t);
    if (c.action() == CounterAction::count_and_delete) {
      if (remove.size() != n) remove.assign(n, 0);
      remove[i] = 1;
      flagged = true;
    }
  }
  return flagged;
}

}  // namespace proppant::dem::detail
