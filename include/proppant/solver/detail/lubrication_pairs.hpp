#pragma once
/// \file
/// The sphere pairs the lubrication correction needs (gap below the cut-off), behind
/// solver/resolved_solver.hpp: from a cell list (dem::NeighbourList built with the cut-off as
/// its skin, O(N)), or by the direct O(N^2) search for a few particles or a periodic box too
/// short for the cell list's unique minimum image. Visits f(i, j, separation x_j - x_i), i < j,
/// for every pair with centre distance < r_i + r_j + reach. Units: m.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/dem/domain.hpp"
#include "proppant/dem/neighbour_list.hpp"

namespace proppant::solver::detail {

template <class F>
void for_lubrication_pairs(const std::vector<Vec3>& x, const std::vector<double>& r, const dem::Domain& dom,
                           double reach, dem::NeighbourList& scratch, F&& f) {
  const std::size_t n = x.size();
  const auto visit = [&](std::size_t i, std::size_t j) {
    const Vec3 sep = dom.separation(x[j], x[i]);
    if (sep.norm() - r[i] - r[j] < reach) f(i, j, sep);
  };
  double rmax = 0.0;
  for (double ri : r) rmax = std::max(rmax, ri);
  bool cells = n > 16;
  for (int k = 0; k < 3; ++k)
    if (dom.periodic(k) && !(dom.length()[k] > 2.0 * (2.0 * rmax + reach))) cells = false;
  if (cells) {
    scratch.build(x, r, dom, reach);
    for (std::size_t i = 0; i < n; ++i)
      for (auto e = scratch.offset[i]; e < scratch.offset[i + 1]; ++e)
        visit(i, static_cast<std::size_t>(scratch.neighbour[static_cast<std::size_t>(e)]));
  } else {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) visit(i, j);
  }
}

}  // namespace proppant::solver::detail
