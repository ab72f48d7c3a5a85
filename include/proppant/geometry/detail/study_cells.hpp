#pragma once
/// \file
/// Shared pieces of the study geometries (Slot, UniformFlow, SettlingColumn): the random close
/// packing bound on the concentration, the cubic-cell rounding of a domain given in particle
/// diameters, and the seeding region. Units: m.

#include <algorithm>
#include <cmath>
#include <string_view>

#include "proppant/cfd/mac_grid.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/dem/simulation.hpp"

namespace proppant::geometry {

/// Random close packing of monodisperse spheres, c_max ~ 0.63 (Song et al. 2008; dissertation
/// 3.5.2): the largest volume concentration a study geometry accepts (random sequential
/// seeding itself jams near 0.38: dem/seeding.hpp says so when asked for more).
inline constexpr double random_close_packing = 0.63;

namespace detail {

/// Cells along a length L with spacing h: round(L / h), at least 1.
inline Index cells_along(double length, double h) {
  return std::max<Index>(1, static_cast<Index>(std::llround(length / h)));
}

/// The cubic-cell grid of a gap of width w = d / (d/W) along y: round(N W / d) cells across it
/// (N cells per diameter), the same spacing along x and z over the lengths in diameters, the
/// box's low corner at origin (Slot and SettlingColumn).
inline cfd::MacGrid gap_grid(double diameter, double diameter_over_width, int cells_per_diameter,
                             double length_diameters, double height_diameters, const Vec3& origin) {
  const double d = diameter, w = d / diameter_over_width;
  const Index ny = cells_along(cells_per_diameter * w / d, 1.0);
  const double h = w / static_cast<double>(ny);
  const Index nx = cells_along(length_diameters * d, h);
  const Index nz = cells_along(height_diameters * d, h);
  return cfd::MacGrid({nx, ny, nz}, Vec3(static_cast<double>(nx) * h, w, static_cast<double>(nz) * h),
                      origin);
}

/// The checks every study geometry shares: the particle, the resolution and the concentration.
inline void check_particle_and_cells(std::string_view who, double diameter, int cells_per_diameter,
                                     double concentration) {
  require_positive(who, "particle_diameter", diameter);
  require_in_range(who, "cells_per_diameter", cells_per_diameter, 2, 64);
  require_in_range(who, "concentration", concentration, 0.0, random_close_packing, Bound::closed,
                   Bound::open);
}

/// A domain length in particle diameters: at least one particle, at most 10^4 diameters.
inline void check_diameters(std::string_view who, std::string_view parameter, double value) {
  require_in_range(who, parameter, value, 1.0, 1e4);
}

/// The wall with inward normal n through point p (one surface per wall).
inline dem::Wall plane(const Vec3& p, const Vec3& n) { return dem::PlaneWall(p, n); }

}  // namespace detail
}  // namespace proppant::geometry
