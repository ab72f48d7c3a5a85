#pragma once
/// \file
/// `UniformFlow`: the fully periodic box of the dissertation's uniform-flow runs (3.4): L = 9d
/// along the flow x, W = H = 6d, every face periodic for fluid and particles (3.13), (3.14),
/// driven at the modified mean velocity U = <u_f>(1 - c) by the flow-rate controller, with U
/// from the particle Reynolds number (3.15) Re_p = d U rho_f / mu. The dissertation fed a
/// uniform inlet (3.11) and recirculated the particles; a fully periodic box needs neither, and
/// its single-phase flow is exactly uniform. Cubic cells h = d / cells_per_diameter; lengths
/// rounded to whole cells. Units: SI.

#include <string_view>
#include <utility>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/periodic_drive.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/dem/domain.hpp"
#include "proppant/dem/insertion_region.hpp"
#include "proppant/dem/plane_counter.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/dem/simulation.hpp"
#include "proppant/geometry/detail/study_cells.hpp"

namespace proppant::geometry {

/// Parameters of the uniform-flow box; defaults: the dissertation's domain (3.4.1), c 0.15, water.
struct UniformFlowParams {
  double particle_diameter = 4.0e-4;  ///< d [m], > 0
  double length_diameters = 9.0;      ///< L/d [-], [1, 1e4] (3.4.1: 9)
  double width_diameters = 6.0;       ///< W/d [-], [1, 1e4] (3.4.1: 6)
  double height_diameters = 6.0;      ///< H/d [-], [1, 1e4] (3.4.1: 6)
  int cells_per_diameter = 8;         ///< d/h [-], [2, 64]
  double concentration = 0.15;        ///< c [-], [0, 0.63)
  double fluid_density = 1000.0;      ///< rho_f [kg/m^3], > 0
  double viscosity = 1.0e-3;          ///< mu [Pa s], > 0
  double particle_reynolds = 10.0;    ///< Re_p (3.15) [-], [0, 1e6] (values of Fig. 3.6 not printed)
  Vec3 origin = Vec3::Zero();         ///< low corner [m]
};

class UniformFlow {
 public:
  using Params = UniformFlowParams;
  static constexpr std::string_view name() { return "UniformFlow"; }

  explicit UniformFlow(Params p = {}) : params_(checked(p)), grid_(make_grid(params_)) {
    modified_velocity_ =
        params_.particle_reynolds * params_.viscosity / (params_.particle_diameter * params_.fluid_density);
  }

  const Params& params() const { return params_; }
  const cfd::MacGrid& grid() const { return grid_; }
  const cfd::BoxBoundary& boundary() const { return boundary_; }  // all periodic
  cfd::SolidMask solid_mask() const { return {}; }
  cfd::PeriodicDrive drive() const { return cfd::FlowRateControl{0, modified_velocity_}; }
  dem::Domain dem_domain() const {
    return dem::Domain(params_.origin, params_.origin + lengths(),
                       {dem::Boundary::periodic, dem::Boundary::periodic, dem::Boundary::periodic});
  }
  std::vector<dem::Wall> walls() const { return {}; }
  std::vector<dem::InsertionParams> insertion_regions() const { return {}; }
  /// The y-z plane at x = L/2, positive along +x (3.8).
  std::vector<dem::PlaneCounter> counters() const {
    const Vec3 lo = params_.origin, hi = params_.origin + lengths();
    const double xm = 0.5 * (lo.x() + hi.x());
    return {dem::PlaneCounter({Vec3(xm, lo.y(), lo.z()), Vec3(xm, hi.y(), lo.z()), Vec3(xm, hi.y(), hi.z()),
                               Vec3(xm, lo.y(), hi.z())})};
  }
  /// Seeding of the whole box to c, one radius inside its faces (so no overlap across them).
  dem::SeedingParams seeding() const {
    dem::SeedingParams s;
    s.lo = params_.origin;
    s.hi = params_.origin + lengths();
    s.radius = 0.5 * params_.particle_diameter;
    s.volume_fraction = params_.concentration;
    return s;
  }
  Vec3 gravity() const { return Vec3::Zero(); }

  /// L, W, H [m] (whole cells).
  Vec3 lengths() const {
    return Vec3(static_cast<double>(grid_.cells()[0]), static_cast<double>(grid_.cells()[1]),
                static_cast<double>(grid_.cells()[2])) *
           grid_.spacing(0);
  }
  double modified_velocity() const { return modified_velocity_; }  ///< U = <u_f>(1 - c) [m/s]
  double mean_fluid_velocity() const { return modified_velocity_ / (1.0 - params_.concentration); }

 private:
  static Params checked(const Params& p) {
    constexpr const char* who = "UniformFlow";
    detail::check_particle_and_cells(who, p.particle_diameter, p.cells_per_diameter, p.concentration);
    detail::check_diameters(who, "length_diameters", p.length_diameters);
    detail::check_diameters(who, "width_diameters", p.width_diameters);
    detail::check_diameters(who, "height_diameters", p.height_diameters);
    require_positive(who, "fluid_density", p.fluid_density);
    require_positive(who, "viscosity", p.viscosity);
    require_in_range(who, "particle_reynolds", p.particle_reynolds, 0.0, 1e6);
    for (int a = 0; a < 3; ++a) require_finite(who, "origin", p.origin[a]);
    return p;
  }
  static cfd::MacGrid make_grid(const Params& p) {
    const double h = p.particle_diameter / p.cells_per_diameter;
    const Index nx = detail::cells_along(p.length_diameters * p.particle_diameter, h);
    const Index ny = detail::cells_along(p.width_diameters * p.particle_diameter, h);
    const Index nz = detail::cells_along(p.height_diameters * p.particle_diameter, h);
    return cfd::MacGrid(
        {nx, ny, nz},
        Vec3(static_cast<double>(nx) * h, static_cast<double>(ny) * h, static_cast<double>(nz) * h),
        p.origin);
  }

  Params params_;
  cfd::MacGrid grid_;
  cfd::BoxBoundary boundary_;
  double modified_velocity_ = 0.0;
};

}  // namespace proppant::geometry
