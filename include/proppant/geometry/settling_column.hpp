#pragma once
/// \file
/// `SettlingColumn`: the settling slot of the dissertation's chapter 4 (4.2.1): walls at y = 0
/// and y = W (no slip (4.7), one DEM plane each), cyclic x of length L = 5d (4.6), height
/// H = 60d along z with gravity along -z, particles seeded in an initial region 20d tall at
/// the top, 4.5d long along x. The region ends one diameter below the top face: a particle
/// touching the open top face made the coupled run unstable (Courant 1.6 at the top face within
/// 33 steps, example 08 single at mu 0.1), as the coupling's force spreads across that face.
///   - ends: `open` (the dissertation's: p = 0 with zero-gradient velocity at top and bottom
///     (4.8), so fluid dragged down leaves at the bottom; a counter at z = 0 deletes particles
///     that reach it) or `closed` (no-slip walls at top and bottom, fluid and DEM: the closed
///     container of Richardson and Zaki (4.5), where mass conservation drives a back-flow (4.10)).
///   - inner walls: the dissertation placed DEM walls 1/4 d inside the cyclic faces (x = d/4 and
///     x = L - d/4: exactly the 4.5d initial region) to avoid an artefact of its coupling at the
///     cyclic faces; `inner_walls = false` makes the DEM periodic along x instead, which needs
///     no such walls when the coupling treats the periodic faces like the interior.
/// Cells are cubes h = W / round(cells_per_diameter W / d) (W exact); L, H rounded to whole
/// cells. Units: SI.

#include <algorithm>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/periodic_drive.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/core/units.hpp"
#include "proppant/dem/domain.hpp"
#include "proppant/dem/insertion_region.hpp"
#include "proppant/dem/plane_counter.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/dem/simulation.hpp"
#include "proppant/geometry/detail/study_cells.hpp"

namespace proppant::geometry {

/// What the column does at its top and bottom.
enum class ColumnEnds : std::uint8_t {
  open,   ///< p = 0 at both ends (4.8), the dissertation's
  closed  ///< no-slip walls at both ends (closed container, hindered settling)
};

/// Parameters of the settling column; defaults: the case of Figure 4.3 (d/W 0.8, c 0.15,
/// d 0.4 mm, water).
struct SettlingColumnParams {
  double particle_diameter = 4.0e-4;         ///< d [m], > 0 (4.3.1: 0.4 mm)
  double diameter_over_width = 0.8;          ///< d/W [-], in (0, 1) (4.2.1: 0.5 ... 0.95)
  double length_diameters = 5.0;             ///< L/d [-], [1, 1e4] (4.6: 5)
  double height_diameters = 60.0;            ///< H/d [-], [1, 1e4] (4.2.1: 60)
  double region_height_diameters = 20.0;     ///< initial region height [d], [1, H/d] (4.2.1: 20)
  int cells_per_diameter = 8;                ///< d/h [-], [2, 64]
  double concentration = 0.15;               ///< c in the initial region [-], [0, 0.63)
  double fluid_density = 1000.0;             ///< rho_f [kg/m^3], > 0
  double viscosity = 1.0e-3;                 ///< mu [Pa s], > 0 (4.3.1: 1e-3; 4.2.2: 0.1)
  ColumnEnds ends = ColumnEnds::open;        ///< open (4.8) or closed
  bool inner_walls = true;                   ///< DEM walls inside the cyclic faces (4.2.1)
  double inner_wall_inset_diameters = 0.25;  ///< their inset [d], [0, (L/d - 1)/2] (4.2.1: 1/4)
  Vec3 origin = Vec3::Zero();                ///< low corner [m]
};

class SettlingColumn {
 public:
  using Params = SettlingColumnParams;
  static constexpr std::string_view name() { return "SettlingColumn"; }

  explicit SettlingColumn(Params p = {}) : params_(checked(p)), grid_(make_grid(params_)) {
    width_ = params_.particle_diameter / params_.diameter_over_width;
    lengths_ = Vec3(static_cast<double>(grid_.cells()[0]), static_cast<double>(grid_.cells()[1]),
                    static_cast<double>(grid_.cells()[2])) *
               grid_.spacing(0);
    lengths_.y() = width_;
    const double d = params_.particle_diameter;
    require_in_range("SettlingColumn", "region_height_diameters", params_.region_height_diameters, 1.0,
                     lengths_.z() / d - 1.0);
    if (params_.inner_walls)
      require_in_range("SettlingColumn", "inner_wall_inset_diameters", params_.inner_wall_inset_diameters,
                       0.0, 0.5 * (lengths_.x() / d - 1.0));
    boundary_.set_axis(1, cfd::NoSlipWall{});
    if (params_.ends == ColumnEnds::open)
      boundary_.set_axis(2, cfd::ConstantPressure{0.0});
    else
      boundary_.set_axis(2, cfd::NoSlipWall{});
  }

  const Params& params() const { return params_; }
  const cfd::MacGrid& grid() const { return grid_; }
  const cfd::BoxBoundary& boundary() const { return boundary_; }
  cfd::SolidMask solid_mask() const { return {}; }
  /// No drive: the fluid moves only with the particles.
  cfd::PeriodicDrive drive() const { return cfd::NoDrive{}; }

  /// The DEM box = the CFD box; x periodic without inner walls, z open or walled.
  dem::Domain dem_domain() const {
    return dem::Domain(params_.origin, params_.origin + lengths_,
                       {params_.inner_walls ? dem::Boundary::open : dem::Boundary::periodic,
                        dem::Boundary::open, dem::Boundary::open});
  }
  /// One plane per wall, normals into the column: the slot walls; the inner walls; the ends
  /// of a closed column.
  std::vector<dem::Wall> walls() const {
    const Vec3& o = params_.origin;
    std::vector<dem::Wall> w{detail::plane(o, Vec3::UnitY()),
                             detail::plane(o + Vec3(0.0, width_, 0.0), -Vec3::UnitY())};
    if (params_.inner_walls) {
      const double s = inset();
      w.push_back(detail::plane(o + Vec3(s, 0.0, 0.0), Vec3::UnitX()));
      w.push_back(detail::plane(o + Vec3(lengths_.x() - s, 0.0, 0.0), -Vec3::UnitX()));
    }
    if (params_.ends == ColumnEnds::closed) {
      w.push_back(detail::plane(o, Vec3::UnitZ()));
      w.push_back(detail::plane(o + Vec3(0.0, 0.0, lengths_.z()), -Vec3::UnitZ()));
    }
    return w;
  }
  std::vector<dem::InsertionParams> insertion_regions() const { return {}; }
  /// Open column: a counter at the bottom that deletes the particles reaching it (its positive
  /// direction is -z, downwards). Closed column: a counting plane at mid-height.
  std::vector<dem::PlaneCounter> counters() const {
    const Vec3& o = params_.origin;
    const bool open = params_.ends == ColumnEnds::open;
    const double z = o.z() + (open ? 0.0 : 0.5 * lengths_.z());
    const double x0 = o.x(), x1 = o.x() + lengths_.x(), y0 = o.y(), y1 = o.y() + width_;
    // Corners (x0,y0) (x0,y1) (x1,y1) (x1,y0): normal (0,1,0) x (1,0,0) = -z.
    return {dem::PlaneCounter({Vec3(x0, y0, z), Vec3(x0, y1, z), Vec3(x1, y1, z), Vec3(x1, y0, z)},
                              open ? dem::CounterAction::count_and_delete : dem::CounterAction::count)};
  }
  /// Random non-overlapping seeding of the initial region (between the inner walls, the
  /// region_height_diameters ending one diameter below the top face), one radius inside its walled
  /// faces; without inner walls x is periodic and the region spans the whole period.
  dem::SeedingParams seeding() const {
    const Vec3& o = params_.origin;
    const double d = params_.particle_diameter, s = params_.inner_walls ? inset() : 0.0;
    dem::SeedingParams sp;
    sp.lo = o + Vec3(s, 0.0, lengths_.z() - (params_.region_height_diameters + 1.0) * d);
    sp.hi = o + Vec3(lengths_.x() - s, width_, lengths_.z() - d);
    sp.radius = 0.5 * d;
    sp.volume_fraction = params_.concentration;
    sp.periodic = {!params_.inner_walls, false, false};  // periodic DEM x: no inset there
    return sp;
  }
  /// Gravity along -z.
  Vec3 gravity() const { return Vec3(0.0, 0.0, -gravity_acceleration); }

  double width() const { return width_; }           ///< W [m]
  const Vec3& lengths() const { return lengths_; }  ///< L, W, H [m] (whole cells)

 private:
  double inset() const { return params_.inner_wall_inset_diameters * params_.particle_diameter; }
  static Params checked(const Params& p) {
    constexpr const char* who = "SettlingColumn";
    detail::check_particle_and_cells(who, p.particle_diameter, p.cells_per_diameter, p.concentration);
    require_in_range(who, "diameter_over_width", p.diameter_over_width, 0.0, 1.0, Bound::open, Bound::open);
    detail::check_diameters(who, "length_diameters", p.length_diameters);
    detail::check_diameters(who, "height_diameters", p.height_diameters);
    require_in_range(who, "region_height_diameters", p.region_height_diameters, 1.0, 1e4);
    require_positive(who, "fluid_density", p.fluid_density);
    require_positive(who, "viscosity", p.viscosity);
    require_finite(who, "inner_wall_inset_diameters", p.inner_wall_inset_diameters);
    for (int a = 0; a < 3; ++a) require_finite(who, "origin", p.origin[a]);
    return p;
  }
  static cfd::MacGrid make_grid(const Params& p) {
    return detail::gap_grid(p.particle_diameter, p.diameter_over_width, p.cells_per_diameter,
                            p.length_diameters, p.height_diameters, p.origin);
  }

  Params params_;
  cfd::MacGrid grid_;
  cfd::BoxBoundary boundary_;
  double width_ = 0.0;
  Vec3 lengths_ = Vec3::Zero();
};

}  // namespace proppant::geometry
