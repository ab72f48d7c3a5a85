#pragma once
/// \file
/// Internal: the plane counters' part of a step (dissertation 6.2.1): after a particle's
/// drift, each counter tests the segment its centre travelled, records a crossing, and flags
/// the particle for removal when the counter deletes what it counts. Include
/// proppant/dem/simulation.hpp instead.

#include <cstddef>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/dem/plane_counter.hpp"

namespace proppant::dem::detail {

/// Particle i (mass m) moved from x0 to x1 in the step ending at time t; remove (resized to n
/// on first use) gets a 1 for it when a deleting counter saw it. Returns true if flagged.
inline bool count_crossings(std::vector<PlaneCounter>& counters, std::size_t i, std::size_t n, const Vec3& x0,
                            const Vec3& x1, double m, double t, std::vector<char>& remove) {
  bool flagged = false;
  for (auto& c : counters) {
    const int dir = c.crossing(x0, x1);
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
