#pragma once
/// \file
/// Construction-time memory check of the flow engine (incompressible_flow.hpp): estimate the
/// bytes the engine will hold and refuse a grid this machine cannot hold, instead of
/// std::bad_alloc or the OOM killer halfway through the constructor.

#include <sstream>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/fft_poisson.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/core/memory.hpp"

namespace proppant::cfd::detail {

/// The bytes of an engine on grid g (constant_viscosity: Newtonian laminar, no eta fields;
/// line_solves: a non-periodic axis, so the FFT solvers keep tridiagonal pivots).
inline double flow_memory_bytes(const MacGrid& g, bool masked, bool constant_viscosity, bool line_solves) {
  const double n0 = static_cast<double>(g.cells(0)), n1 = static_cast<double>(g.cells(1)),
               n2 = static_cast<double>(g.cells(2));
  const double storage = (n0 + 3.0) * (n1 + 3.0) * (n2 + 3.0);  // a field: n + 1 values + 2 ghosts per axis
  const double cells = n0 * n1 * n2;
  // u, force, two AB2 terms (3 each), p, rhs, phi, div u*, one solver scratch (+ masked scratch);
  // shear-dependent: eta at cells and edges, gamma^2 work, u^{n-1}, the explicit remainder.
  const double fields = 18.0 + (masked ? 1.0 : 0.0) + (constant_viscosity ? 0.0 : 14.0);
  // FFT buffers and line-solve pivots (pressure + three Helmholtz), Krylov vectors, face flags
  // and solid flags.
  const double fft = (line_solves ? 8.0 : 4.0) * cells;
  return 8.0 * (fields * storage + fft + 6.0 * cells) + 4.0 * storage;
}

/// g, after require_memory on flow_memory_bytes (an Error naming the grid and the bytes).
inline const MacGrid& flow_memory_checked(const MacGrid& g, const BoxBoundary& bc, const SolidMask& mask,
                                          bool constant_viscosity) {
  bool line_solves = false;
  for (const PoissonAxis a : poisson_axes(bc)) line_solves = line_solves || a != PoissonAxis::periodic;
  std::ostringstream what;
  what << "a " << g.cells(0) << " x " << g.cells(1) << " x " << g.cells(2) << " grid";
  require_memory("IncompressibleFlow", what.str(),
                 flow_memory_bytes(g, mask.any(), constant_viscosity, line_solves));
  return g;
}

}  // namespace proppant::cfd::detail
