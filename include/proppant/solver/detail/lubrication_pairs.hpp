#pragma once
/// \file
/// The sphere pairs the lubrication correction needs (gap below the cut-off), behind
/// solver/resolved_solver.hpp: from a cell list (dem::NeighbourList built with the cut-off as
/// its skin, O(N)), or by the direct O(N^2) search for a few particles or a periodic box too
/// short for the cell list's unique minimum image. Visits f(i, j, separation x_j - x_i), i < j,
/// for every pair with centre distance < r_i + r_j + reach. Units: m.
/// And the film's viscosity the correction takes (film_viscosity).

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

/// The viscosity of the lubrication film [Pa s] between two surfaces at `gap` [m] moving at
/// `relative_velocity` [m/s]: a Newtonian fluid's mu; a shear-dependent fluid's viscosity at the
/// film's shear rate |v_rel| / h (h the gap floored like the correction's, at min_gap_fraction x
/// a_star, a_star the reduced radius [m]), not at zero shear: a sliding or approaching sphere
/// thins the film. |v_rel| / h is the shear rate of plain sliding and the lowest of a squeeze
/// film, so this is an upper estimate of the film's viscosity, itself bounded by the fluid's
/// low-shear cut-off (rheology::PowerLaw::min_shear_rate) for surfaces at rest.
template <class R>
double film_viscosity(const R& fluid, const Vec3& relative_velocity, double gap, double a_star,
                      double min_gap_fraction) {
  if constexpr (!R::shear_dependent) {
    return fluid.viscosity(0.0);
  } else {
    const double h = std::max(gap, min_gap_fraction * a_star);
    return fluid.viscosity(relative_velocity.norm() / h);
  }
}

}  // namespace proppant::solver::detail
