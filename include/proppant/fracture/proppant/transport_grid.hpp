#pragma once
/// \file
/// The cell grid of proppant transport in the fracture plane and what the hydraulic solver passes
/// to the transport each step (TransportStep): widths, edge slurry fluxes, injection sources.
///
/// Grid. nx cells along x (the fracture length), nz cells in height z (z upward: gravity is -z);
/// spacings hx, hz [m]; cell (i, j) (0 <= i < nx, 0 <= j < nz) is index i + nx j.
///
/// Edges (interior only: no flux crosses the outer boundary of the grid; injection enters through
/// sources, and cells outside the fracture simply have zero width).
///   x-edges: between (i, j) and (i+1, j), 0 <= i < nx-1: index i + (nx-1) j, (nx-1) nz of them,
///            length hz; flux positive in +x (from (i, j) to (i+1, j)).
///   z-edges: between (i, j) and (i, j+1), 0 <= j < nz-1: index i + nx j, nx (nz-1) of them,
///            length hx; flux positive in +z (upward, from (i, j) to (i, j+1)).
/// Fluxes are slurry volume fluxes per unit edge length q_s = W <u_s> [m^2/s], i.e. the edge flux
/// of the slurry volume balance the hydraulic (lubrication) solve satisfies:
///     (W_i^{n+1} - W_i^n) / dt + (1/A) sum_e L_e q_e,out + q_L,i = Q_i / A,   A = hx hz.
/// The transport takes them as constant over the step (the implicit lubrication step's fluxes) and
/// the widths as linear in time between W^n and W^{n+1}; then a uniform concentration is carried
/// exactly (free-stream preservation), whatever the fluxes, as long as the two agree as above with
/// q_L = 0 (leak-off removes fluid only, so it concentrates the slurry, as it should).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::fracture {

/// Uniform Cartesian cell grid in the fracture plane (x along the length, z upward).
struct TransportGrid {
  Index nx = 1;     ///< cells along x [-], >= 1
  Index nz = 1;     ///< cells in height z [-], >= 1
  double hx = 1.0;  ///< cell length along x [m], > 0
  double hz = 1.0;  ///< cell height [m], > 0

  /// Throw InvalidParameter naming `component` and the field if the grid is not valid.
  void validate(std::string_view component) const {
    if (nx < 1) throw_invalid(component, "nx", static_cast<double>(nx), "[1, inf)");
    if (nz < 1) throw_invalid(component, "nz", static_cast<double>(nz), "[1, inf)");
    require_positive(component, "hx", hx);
    require_positive(component, "hz", hz);
  }
  Index cells() const { return nx * nz; }
  Index x_edges() const { return (nx - 1) * nz; }
  Index z_edges() const { return nx * (nz - 1); }
  Index cell(Index i, Index j) const { return i + nx * j; }
  Index x_edge(Index i, Index j) const { return i + (nx - 1) * j; }  ///< between (i, j) and (i+1, j)
  Index z_edge(Index i, Index j) const { return i + nx * j; }        ///< between (i, j) and (i, j+1)
  double cell_area() const { return hx * hz; }
  double x_centre(Index i) const {
    return (static_cast<double>(i) + 0.5) * hx;
  }  ///< from the grid's x = 0 [m]
  double z_centre(Index j) const {
    return (static_cast<double>(j) + 0.5) * hz;
  }  ///< from the grid's bottom [m]
  /// "(i, j)" of a cell index, for messages.
  std::string describe(Index cell_index) const {
    // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on the chained operator+.
    std::string s("(");
    s.append(std::to_string(cell_index % nx))
        .append(", ")
        .append(std::to_string(cell_index / nx))
        .append(")");
    return s;
  }
};

/// Slurry injected into one cell during a step.
struct SlurrySource {
  Index cell = 0;              ///< cell index i + nx j
  double rate = 0.0;           ///< slurry volume rate Q [m^3/s], >= 0
  double concentration = 0.0;  ///< proppant volume fraction of the injected slurry c_in [-], in [0, c_max)
};

/// Everything the transport needs for one step of the hydraulic solver (see the file comment for
/// the layout and signs). The spans are read during step() only.
struct TransportStep {
  double dt = 0.0;                        ///< step [s], > 0
  std::span<const double> width_start;    ///< W^n per cell [m], >= 0, size nx nz
  std::span<const double> width_end;      ///< W^{n+1} per cell [m], >= 0 and >= m / c_max, size nx nz
  std::span<const double> flux_x;         ///< slurry flux through x-edges [m^2/s], size (nx-1) nz
  std::span<const double> flux_z;         ///< slurry flux through z-edges [m^2/s], size nx (nz-1)
  std::span<const SlurrySource> sources;  ///< injection this step (any number, cells may repeat)
};

/// A span over an Eigen vector (what the hydraulic solver stores its fields in).
inline std::span<const double> as_span(const VecX& v) {
  return {v.data(), static_cast<std::size_t>(v.size())};
}
/// A span over a std::vector.
inline std::span<const double> as_span(const std::vector<double>& v) { return {v.data(), v.size()}; }

}  // namespace proppant::fracture
