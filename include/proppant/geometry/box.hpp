#pragma once
/// \file
/// `Box`: the simplest geometry, a rectangular box whose axes are each periodic or bounded by
/// two no-slip walls. The flow gets Periodic or NoSlipWall face pairs; the DEM gets the same
/// periodic axes and a PlaneWall on each wall face (normal into the box), so fluid and
/// particles see one box. No static solids, insertion regions or counters (add particles
/// directly). Examples: ten Cate's settling box (walls on every axis), a periodic array cell
/// (periodic on every axis), a periodic slot (walls on one axis). Units: m.

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/dem/domain.hpp"
#include "proppant/dem/insertion_region.hpp"
#include "proppant/dem/plane_counter.hpp"
#include "proppant/dem/simulation.hpp"
#include "proppant/dem/wall.hpp"

namespace proppant::geometry {

/// What one axis of the box does at its two ends.
enum class BoxAxis : std::uint8_t { periodic, walls };

struct BoxParams {
  Vec3 lengths = Vec3(1e-2, 1e-2, 1e-2);      ///< edge lengths [m], > 0
  std::array<Index, 3> cells = {32, 32, 32};  ///< cells per axis, >= 1
  std::array<BoxAxis, 3> axes = {BoxAxis::periodic, BoxAxis::periodic, BoxAxis::walls};  ///< per axis
  Vec3 origin = Vec3::Zero();                                                            ///< low corner [m]
};

class Box {
 public:
  using Params = BoxParams;
  static constexpr std::string_view name() { return "Box"; }

  explicit Box(Params params = {}) : params_(params), grid_(params.cells, params.lengths, params.origin) {
    // MacGrid validates cells and lengths; the spacing must be equal on all axes, as the
    // coupling's sphere covers and markers assume cubic cells.
    const double h = grid_.spacing(0);
    for (int a = 1; a < 3; ++a)
      if (std::abs(grid_.spacing(a) / h - 1.0) > 1e-9)
        throw_invalid("Box", a == 1 ? "spacing_y / spacing_x" : "spacing_z / spacing_x", grid_.spacing(a) / h,
                      "[1, 1] (cells must be cubes: lengths / cells equal on every axis)");
    for (int a = 0; a < 3; ++a) {
      if (params_.axes[static_cast<std::size_t>(a)] == BoxAxis::periodic) continue;
      boundary_.set_axis(a, cfd::NoSlipWall{});
    }
  }

  const Params& params() const { return params_; }
  const cfd::MacGrid& grid() const { return grid_; }
  const cfd::BoxBoundary& boundary() const { return boundary_; }
  cfd::SolidMask solid_mask() const { return {}; }
  bool periodic(int axis) const { return params_.axes[static_cast<std::size_t>(axis)] == BoxAxis::periodic; }

  dem::Domain dem_domain() const {
    std::array<dem::Boundary, 3> b{};
    for (int a = 0; a < 3; ++a)
      b[static_cast<std::size_t>(a)] = periodic(a) ? dem::Boundary::periodic : dem::Boundary::open;
    return dem::Domain(params_.origin, params_.origin + params_.lengths, b);
  }
  std::vector<dem::Wall> walls() const {
    std::vector<dem::Wall> w;
    for (int a = 0; a < 3; ++a) {
      if (periodic(a)) continue;
      const Vec3 n = Vec3::Unit(a);
      w.emplace_back(dem::PlaneWall(params_.origin, n));
      w.emplace_back(dem::PlaneWall(params_.origin + params_.lengths, -n));
    }
    return w;
  }
  std::vector<dem::InsertionParams> insertion_regions() const { return {}; }
  std::vector<dem::PlaneCounter> counters() const { return {}; }

 private:
  Params params_;
  cfd::MacGrid grid_;
  cfd::BoxBoundary boundary_;
};

}  // namespace proppant::geometry
