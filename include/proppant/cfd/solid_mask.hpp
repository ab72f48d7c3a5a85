#pragma once
/// \file
/// Solid mask on the MAC grid from a signed-distance description of the geometry, and the two
/// ways the flow engine treats it (SolidTreatment).
///
/// Convention: the solid signed distance s(x) is negative inside solids and positive in the
/// fluid; a cell is solid when s(cell centre) < 0 (staircase representation, cell-accurate).
/// The flow engine imposes the solid's velocity (zero, or a SolidVelocity given with the mask) on
/// every face that touches a solid cell and uses a mirror ghost (wall half-way between the last
/// fluid and first solid face, moving with the solid) for tangential viscous fluxes, so walls
/// aligned with cell faces are located to second order. The mask can be replaced between steps
/// (IncompressibleFlow::set_solid_mask) without rebuilding the engine: a static geometry set
/// later, or a body that moves a cell at a time.
/// Helpers build the dissertation's branched slot (6.2.1): a main slot plus an angled branch.
/// Units: m.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "proppant/cfd/mac_grid.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/memory.hpp"

namespace proppant::cfd {

/// A signed-distance function [m] of position [m].
using SignedDistance = std::function<double(const Vec3&)>;

/// Velocity of the solid [m/s] at a position [m] (e.g. a rigid body: v + omega x (x - x_c)).
using SolidVelocity = std::function<Vec3(const Vec3&)>;

/// How the flow engine solves around a solid mask (FlowParams::solid_treatment).
///   - exact: masked operators throughout (momentum by conjugate gradients, pressure by
///     conjugate gradients preconditioned with the box FFT solve): no flux through any solid
///     face, solid velocity held exactly, div u = 0 in every fluid cell. Costs Krylov
///     iterations per step (16-18 FFT solves for one sphere).
///   - immersed: the same masked discretisation, solved with the FFT solvers of the box: the
///     momentum in increment form (immersed_momentum.hpp) and one box Poisson solve over every
///     cell (projection.hpp). div u = 0 in every cell to round-off; the solid faces carry a slip
///     O(dt^2 dp/dt) after the step that vanishes in a steady state (then identical to exact).
///     Costs about one unmasked step.
enum class SolidTreatment { exact, immersed };

/// Signed distance of the fluid slab |n . (x - centre)| <= width / 2 (negative inside the slab).
inline SignedDistance slab_distance(Vec3 centre, Vec3 normal, double width) {
  require_positive("slab_distance", "width", width);
  const double len = normal.norm();
  require_positive("slab_distance", "|normal|", len);
  normal /= len;
  return [=](const Vec3& x) { return std::abs(normal.dot(x - centre)) - 0.5 * width; };
}

/// Signed distance of the half space n . (x - point) >= 0 (negative inside).
inline SignedDistance half_space_distance(Vec3 point, Vec3 normal) {
  const double len = normal.norm();
  require_positive("half_space_distance", "|normal|", len);
  normal /= len;
  return [=](const Vec3& x) { return -normal.dot(x - point); };
}

/// Union of two regions given by signed distances (negative inside either).
inline SignedDistance unite(SignedDistance a, SignedDistance b) {
  return [a = std::move(a), b = std::move(b)](const Vec3& x) { return std::min(a(x), b(x)); };
}
/// Intersection of two regions (negative inside both).
inline SignedDistance intersect(SignedDistance a, SignedDistance b) {
  return [a = std::move(a), b = std::move(b)](const Vec3& x) { return std::max(a(x), b(x)); };
}
/// Complement of a region: turns a fluid region's distance into the solid's and back.
inline SignedDistance complement(SignedDistance a) {
  return [a = std::move(a)](const Vec3& x) { return -a(x); };
}

/// Cell-wise solid indicator.
class SolidMask {
 public:
  /// No solid anywhere.
  SolidMask() = default;

  /// Solid where solid_distance(cell centre) < 0. Throws InvalidParameter when no fluid remains.
  SolidMask(const MacGrid& grid, const SignedDistance& solid_distance)
      : solid_(memory_checked(grid).cells(0), grid.cells(1), grid.cells(2), 0, 0) {
    Index fluid = 0;
    Index solid = 0;
    for (Index k = 0; k < grid.cells(2); ++k)
      for (Index j = 0; j < grid.cells(1); ++j)
        for (Index i = 0; i < grid.cells(0); ++i) {
          const double s = solid_distance(grid.cell_centre(i, j, k));
          const bool is_solid = s < 0.0;
          solid_(i, j, k) = is_solid ? 1 : 0;
          (is_solid ? solid : fluid) += 1;
        }
    if (fluid == 0)
      throw_invalid("SolidMask", "fluid cell count", 0.0, "[1, inf) (the signed distance leaves no fluid)");
    any_ = solid > 0;
    fluid_cells_ = fluid;
  }

  /// True when at least one cell is solid.
  bool any() const { return any_; }
  /// Cells per axis of the grid the mask was made for ({0, 0, 0} for the empty mask).
  std::array<Index, 3> cells() const {
    if (fluid_cells_ < 0) return {0, 0, 0};
    return {solid_.nx(), solid_.ny(), solid_.nz()};
  }
  Index fluid_cells() const { return fluid_cells_; }
  /// Solid indicator of cell (i, j, k) (interior indices only).
  bool solid(Index i, Index j, Index k) const { return any_ && solid_(i, j, k) != 0; }

 private:
  static const MacGrid& memory_checked(const MacGrid& g) {
    require_memory(
        "SolidMask",
        "a " + std::to_string(g.cells(0)) + " x " + std::to_string(g.cells(1)) + " x " +
            std::to_string(g.cells(2)) + " grid",
        static_cast<double>(g.cells(0)) * static_cast<double>(g.cells(1)) * static_cast<double>(g.cells(2)));
    return g;
  }

  Field3<std::uint8_t> solid_;
  bool any_ = false;
  Index fluid_cells_ = -1;
};

}  // namespace proppant::cfd
