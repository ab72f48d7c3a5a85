#pragma once
/// \file
/// Closure on the proppant pack: what the hydraulic solver needs to close a fracture onto its
/// proppant, and the propped geometry at the end.
///
/// Contact constraint. A cell holding proppant volume m per unit area cannot close below the pack
/// width m / c_max: the EHL step treats w_i >= m_i / c_max as its per-cell contact constraint (the
/// closed set with a per-cell minimum width instead of one w_c; pressure unknown there; released
/// when p > (C w)_i + sigma_i, ehl.hpp), which also keeps c = m/W <= c_max when the fracture narrows.
/// Propped width. After closure the pack carries the load: w_propped = m / c_max per cell; its
/// height average per column and the propped length (the farthest column from the wellbore whose
/// height-averaged propped width reaches a threshold) summarise the placement (Figure 5.4).
/// Pack flow. A pack filtrates: Kozeny-Carman permeability (Carman 1937, as in the GEOS proppant
/// solver, GEOS-DEV/GEOS ProppantTransport.rst):
///     K = (s d)^2 / 180 * phi^3 / (1 - phi)^2,  phi = 1 - c_max (porosity), s = sphericity
/// so a packed cell of width W conducts q = -(K W / mu) grad p (an open slot: W^3 / (12 mu)).
/// Units: widths [m], K [m^2], lengths [m].

#include <algorithm>
#include <cmath>
#include <string>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/correlations/concentration.hpp"
#include "proppant/fracture/proppant/transport_grid.hpp"

namespace proppant::fracture {

namespace detail {
inline void require_pack_inputs(const char* who, const TransportGrid& grid, const VecX& m, double c_max) {
  grid.validate(who);
  if (m.size() != grid.cells())
    throw InvalidParameter(std::string(who) + ": proppant width has " + std::to_string(m.size()) +
                           " values for " + std::to_string(grid.cells()) + " cells");
  require_in_range(who, "max_concentration", c_max, 0.0, correlations::random_close_packing_fraction,
                   Bound::open, Bound::open);
}
}  // namespace detail

/// Per-cell pack width m / c_max [m]: the minimum width of the contact constraint, and the propped
/// width once the fracture has closed on its proppant.
inline VecX pack_width(const VecX& proppant_width, double c_max) {
  require_in_range("pack_width", "max_concentration", c_max, 0.0, correlations::random_close_packing_fraction,
                   Bound::open, Bound::open);
  return proppant_width / c_max;
}

/// Height-averaged propped width per column i [m] (size nx): mean over j of m / c_max.
inline VecX height_averaged_propped_width(const TransportGrid& grid, const VecX& proppant_width,
                                          double c_max) {
  detail::require_pack_inputs("height_averaged_propped_width", grid, proppant_width, c_max);
  VecX avg = VecX::Zero(grid.nx);
  for (Index j = 0; j < grid.nz; ++j)
    for (Index i = 0; i < grid.nx; ++i) avg[i] += proppant_width[grid.cell(i, j)];
  return avg / (c_max * static_cast<double>(grid.nz));
}

/// Propped width per column i averaged over a given height H [m] (size nx):
/// sum over j of (m / c_max) hz / H — independent of how far the mesh extends beyond the fracture
/// (e.g. H = the pay-zone height). \param height [m], > 0
inline VecX height_averaged_propped_width(const TransportGrid& grid, const VecX& proppant_width, double c_max,
                                          double height) {
  detail::require_pack_inputs("height_averaged_propped_width", grid, proppant_width, c_max);
  require_positive("height_averaged_propped_width", "height", height);
  VecX avg = VecX::Zero(grid.nx);
  for (Index j = 0; j < grid.nz; ++j)
    for (Index i = 0; i < grid.nx; ++i) avg[i] += proppant_width[grid.cell(i, j)];
  return avg * (grid.hz / (c_max * height));
}

/// Propped length [m] with the propped width averaged over a given height H (see above): the
/// largest |x_i - wellbore_x| + hx/2 of a column whose average reaches `threshold`; 0 if none.
inline double propped_length(const TransportGrid& grid, const VecX& proppant_width, double c_max,
                             double threshold, double wellbore_x, double height) {
  require_positive("propped_length", "threshold", threshold);
  require_finite("propped_length", "wellbore_x", wellbore_x);
  const VecX avg = height_averaged_propped_width(grid, proppant_width, c_max, height);
  double length = 0.0;
  for (Index i = 0; i < grid.nx; ++i)
    if (avg[i] >= threshold)
      length = std::max(length, std::abs(grid.x_centre(i) - wellbore_x) + 0.5 * grid.hx);
  return length;
}

/// Propped length [m]: the largest distance |x_i - wellbore_x| from the wellbore to the centre of
/// a column whose height-averaged propped width is at least `threshold`, plus half a cell (the
/// column's outer edge); 0 if none. \param threshold [m], > 0 (e.g. one grain diameter)
inline double propped_length(const TransportGrid& grid, const VecX& proppant_width, double c_max,
                             double threshold, double wellbore_x) {
  require_positive("propped_length", "threshold", threshold);
  require_finite("propped_length", "wellbore_x", wellbore_x);
  const VecX avg = height_averaged_propped_width(grid, proppant_width, c_max);
  double length = 0.0;
  for (Index i = 0; i < grid.nx; ++i)
    if (avg[i] >= threshold)
      length = std::max(length, std::abs(grid.x_centre(i) - wellbore_x) + 0.5 * grid.hx);
  return length;
}

/// Kozeny-Carman permeability of a proppant pack [m^2].
/// \param particle_diameter d [m], > 0
/// \param c_max solid fraction of the pack [-], in (0, 1)
/// \param sphericity s [-], in (0, 1]
inline double pack_permeability(double particle_diameter, double c_max, double sphericity = 1.0) {
  require_positive("pack_permeability", "particle_diameter", particle_diameter);
  require_in_range("pack_permeability", "max_concentration", c_max, 0.0, 1.0, Bound::open, Bound::open);
  require_in_range("pack_permeability", "sphericity", sphericity, 0.0, 1.0, Bound::open, Bound::closed);
  const double phi = 1.0 - c_max;
  const double sd = sphericity * particle_diameter;
  return sd * sd / 180.0 * phi * phi * phi / ((1.0 - phi) * (1.0 - phi));
}

}  // namespace proppant::fracture
