#pragma once
/// \file
/// `Slot`: the slot of the dissertation's chapter 3 (sections 3.2.2, 3.3, 3.6.1): walls at
/// y = 0 and y = W (no slip, or porous with fluid loss a (3.9)), periodic in z with height
/// H = 6d (3.4), length L = 9d along the flow x. Two arrangements along x:
///   - `SlotInlet::periodic` (default): fully periodic x held at the modified mean velocity
///     <u_f>(1 - c) by the flow-rate controller (cfd/drive_control.hpp). No inlet, no outlet and
///     no particle recirculation step, hence none of Appendix B's artefact.
///   - `SlotInlet::inflow_outflow`: the dissertation's own: inlet profile (3.1) at x = 0, outlet
///     p = 0 (3.2) at x = L, and a DEM domain `dem_inset_diameters` (2d) inside the CFD domain
///     along x with periodic pairing (particles recirculated). Needed for fluid loss: a fully
///     periodic slot cannot lose fluid through its walls.
/// The mean velocity comes from the slot Reynolds number (3.5): with U = <u_f>(1 - c),
///     Re_s = (2W)^n U^(2-n) rho_f / (8^(n-1) ((3n+1)/(4n))^n K)
/// solved for U. W is exact; the cells are cubes of h = W / round(cells_per_diameter W / d), and
/// L and H are rounded to whole cells (within h/2 of 9d and 6d).
/// The particles: seeded at random without overlap in the DEM box shrunk by one radius (6.2.3);
/// one counter in the y-z plane at the middle of the DEM box (3.8). Units: SI.

#include <algorithm>
#include <array>
#include <cmath>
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
#include "proppant/correlations/slot_flow.hpp"
#include "proppant/dem/domain.hpp"
#include "proppant/dem/insertion_region.hpp"
#include "proppant/dem/plane_counter.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/dem/simulation.hpp"
#include "proppant/geometry/detail/study_cells.hpp"

namespace proppant::geometry {

/// The slot's arrangement along the flow direction x.
enum class SlotInlet : std::uint8_t {
  periodic,       ///< fully periodic x with flow-rate control (default)
  inflow_outflow  ///< inlet profile (3.1), outlet p = 0 (3.2), DEM inset and recirculated (3.2.2)
};

/// Parameters of the slot; defaults are the dissertation's multi-particle case of Figure 3.8
/// (Re_s 1000, c 0.15, d/W 0.1, d 0.4 mm, water).
struct SlotParams {
  double particle_diameter = 4.0e-4;  ///< d [m], > 0 (3.3: 0.4 mm)
  double diameter_over_width = 0.1;   ///< d/W [-], in (0, 1)
  double length_diameters = 9.0;      ///< L/d [-], [1, 1e4] (3.2.2: 9)
  double height_diameters = 6.0;      ///< H/d [-], [1, 1e4] (3.2.2: 6)
  int cells_per_diameter = 8;         ///< d/h [-], [2, 64] (issue 12 target: 8)
  double concentration = 0.15;        ///< c [-], [0, 0.63) (random close packing)
  double fluid_density = 1000.0;      ///< rho_f [kg/m^3], > 0
  double consistency = 1.0e-3;        ///< K [Pa s^n] (the viscosity mu for n = 1), > 0
  double flow_index = 1.0;            ///< n [-], (0, 2) (1: Newtonian; 3.3: 0.2)
  double slot_reynolds = 1000.0;      ///< Re_s (3.5) [-], [0, 1e6]
  SlotInlet inlet = SlotInlet::periodic;
  double leak_velocity = 0.0;        ///< a (3.9) [m/s], >= 0, leaving through both walls; inflow_outflow only
  double dem_inset_diameters = 2.0;  ///< inflow_outflow: DEM box inset along x [d], [0, (L/d - 1)/2]
  Vec3 origin = Vec3::Zero();        ///< low corner [m]
};

class Slot {
 public:
  using Params = SlotParams;
  static constexpr std::string_view name() { return "Slot"; }

  explicit Slot(Params p = {}) : params_(checked(p)), grid_(make_grid(params_)) {
    const Params& q = params_;
    width_ = q.particle_diameter / q.diameter_over_width;
    lengths_ = Vec3(static_cast<double>(grid_.cells()[0]), static_cast<double>(grid_.cells()[1]),
                    static_cast<double>(grid_.cells()[2])) *
               grid_.spacing(0);
    lengths_.y() = width_;
    const double n = q.flow_index;
    // (3.5) solved for the modified mean velocity U = <u_f>(1 - c).
    const double metzner = std::pow(8.0, n - 1.0) * std::pow((3.0 * n + 1.0) / (4.0 * n), n);
    modified_velocity_ =
        std::pow(q.slot_reynolds * metzner * q.consistency / (std::pow(2.0 * width_, n) * q.fluid_density),
                 1.0 / (2.0 - n));
    if (q.inlet == SlotInlet::periodic) {
      if (q.leak_velocity != 0.0)
        throw_invalid("Slot", "leak_velocity", q.leak_velocity,
                      "[0, 0] with inlet = periodic (a fully periodic slot cannot lose fluid through its "
                      "walls: use SlotInlet::inflow_outflow)");
    } else {
      // All the fluid may leave through the walls, no more: 2 a L H < U W H.
      const double most = modified_velocity_ * width_ / (2.0 * lengths_.x());
      require_in_range("Slot", "leak_velocity", q.leak_velocity, 0.0, most, Bound::closed, Bound::open);
      require_in_range("Slot", "dem_inset_diameters", q.dem_inset_diameters, 0.0,
                       0.5 * (lengths_.x() / q.particle_diameter - 1.0));
    }
    boundary_.set_axis(1, cfd::NoSlipWall{});
    if (q.leak_velocity > 0.0) boundary_.set_axis(1, cfd::PorousWall{q.leak_velocity});
    if (q.inlet == SlotInlet::inflow_outflow) {
      const double y0 = q.origin.y(), w = width_, umax = max_velocity(), nn = n;
      boundary_.set(cfd::Face::x_low, cfd::Inflow{[y0, w, umax, nn](const Vec3& x, double) {
                      const double y = std::clamp(x.y() - y0, 0.0, w);
                      return Vec3(correlations::slot_velocity(y, w, umax, nn), 0.0, 0.0);
                    }});
      boundary_.set(cfd::Face::x_high, cfd::Outflow{});
    }
  }

  const Params& params() const { return params_; }
  const cfd::MacGrid& grid() const { return grid_; }
  const cfd::BoxBoundary& boundary() const { return boundary_; }
  cfd::SolidMask solid_mask() const { return {}; }

  /// The drive the solver installs: flow-rate control at U along x (periodic), none otherwise.
  cfd::PeriodicDrive drive() const {
    if (params_.inlet == SlotInlet::periodic) return cfd::FlowRateControl{0, modified_velocity_};
    return cfd::NoDrive{};
  }

  /// The DEM box: the CFD box (periodic x and z), or inset along x (inflow_outflow), periodic x
  /// and z in both (particles recirculated in the second).
  dem::Domain dem_domain() const {
    const auto [lo, hi] = dem_box();
    return dem::Domain(lo, hi, {dem::Boundary::periodic, dem::Boundary::open, dem::Boundary::periodic});
  }
  /// One plane per slot wall, normals into the slot.
  std::vector<dem::Wall> walls() const {
    const Vec3& o = params_.origin;
    return {detail::plane(o, Vec3::UnitY()), detail::plane(o + Vec3(0.0, width_, 0.0), -Vec3::UnitY())};
  }
  std::vector<dem::InsertionParams> insertion_regions() const { return {}; }
  /// The counter of (3.8): the y-z plane at the middle of the DEM box, positive along +x.
  std::vector<dem::PlaneCounter> counters() const {
    const auto [lo, hi] = dem_box();
    const double xm = 0.5 * (lo.x() + hi.x());
    return {dem::PlaneCounter({Vec3(xm, lo.y(), lo.z()), Vec3(xm, hi.y(), lo.z()), Vec3(xm, hi.y(), hi.z()),
                               Vec3(xm, lo.y(), hi.z())})};
  }
  /// Random non-overlapping seeding of the DEM box to c, one radius inside its faces (6.2.3).
  dem::SeedingParams seeding() const {
    const auto [lo, hi] = dem_box();
    dem::SeedingParams s;
    s.lo = lo;
    s.hi = hi;
    s.radius = 0.5 * params_.particle_diameter;
    s.volume_fraction = params_.concentration;
    return s;
  }
  /// Gravity of the chapter 3 runs: none (settling while transported is an option of the study).
  Vec3 gravity() const { return Vec3::Zero(); }

  double width() const { return width_; }                          ///< W [m]
  const Vec3& lengths() const { return lengths_; }                 ///< L, W, H [m] (whole cells)
  double modified_velocity() const { return modified_velocity_; }  ///< U = <u_f>(1 - c) [m/s]
  /// <u_f> = U / (1 - c) [m/s], the dissertation's average fluid velocity.
  double mean_fluid_velocity() const { return modified_velocity_ / (1.0 - params_.concentration); }
  /// Centre-line velocity of the single-phase profile at mean U, (3.10) [m/s].
  double max_velocity() const {
    return correlations::slot_max_over_mean_velocity(params_.flow_index) * modified_velocity_;
  }
  /// The single-phase profile (3.1) at mean U, y from the wall at y = 0 [m/s].
  double profile(double y) const {
    return correlations::slot_velocity(std::clamp(y, 0.0, width_), width_, max_velocity(),
                                       params_.flow_index);
  }
  /// Low-shear cut-off gamma_min [1/s] for a power-law fluid (rheology::PowerLaw) in this slot:
  /// 1e-3 of the mean shear rate u_max / B (B = W / 2). The power-law shear rate falls as
  /// (y'/B)^(1/n) towards the centre (y' from it), so only |y'| < B (1e-3 n / (n + 1))^n is cut
  /// off (y'_c = 0.18 B at n 0.2), where the fluid is Newtonian and shears more: at a fixed
  /// pressure gradient the centre velocity rises by (1/2 - n/(n+1)) (1/n + 1) (y'_c/B)^(1/n+1)
  /// u_max, 6e-5 u_max at n 0.2. (u_max / B itself cut off 0.70 B and gave 1.125 u_max, the
  /// defect of Figure 3.5 before 2026-12-15.) Newtonian fluids need no cut-off.
  double power_law_min_shear_rate() const { return 1.0e-3 * max_velocity() / (0.5 * width_); }

 private:
  static Params checked(const Params& p) {
    constexpr const char* who = "Slot";
    detail::check_particle_and_cells(who, p.particle_diameter, p.cells_per_diameter, p.concentration);
    require_in_range(who, "diameter_over_width", p.diameter_over_width, 0.0, 1.0, Bound::open, Bound::open);
    detail::check_diameters(who, "length_diameters", p.length_diameters);
    detail::check_diameters(who, "height_diameters", p.height_diameters);
    require_positive(who, "fluid_density", p.fluid_density);
    require_positive(who, "consistency", p.consistency);
    require_in_range(who, "flow_index", p.flow_index, 0.0, 2.0, Bound::open, Bound::open);
    require_in_range(who, "slot_reynolds", p.slot_reynolds, 0.0, 1e6);
    require_finite(who, "leak_velocity", p.leak_velocity);
    require_non_negative(who, "leak_velocity", p.leak_velocity);
    require_finite(who, "dem_inset_diameters", p.dem_inset_diameters);
    for (int a = 0; a < 3; ++a) require_finite(who, "origin", p.origin[a]);
    return p;
  }
  static cfd::MacGrid make_grid(const Params& p) {
    return detail::gap_grid(p.particle_diameter, p.diameter_over_width, p.cells_per_diameter,
                            p.length_diameters, p.height_diameters, p.origin);
  }
  std::pair<Vec3, Vec3> dem_box() const {
    Vec3 lo = params_.origin, hi = params_.origin + lengths_;
    if (params_.inlet == SlotInlet::inflow_outflow) {
      lo.x() += params_.dem_inset_diameters * params_.particle_diameter;
      hi.x() -= params_.dem_inset_diameters * params_.particle_diameter;
    }
    return {lo, hi};
  }

  Params params_;
  cfd::MacGrid grid_;
  cfd::BoxBoundary boundary_;
  double width_ = 0.0;
  Vec3 lengths_ = Vec3::Zero();
  double modified_velocity_ = 0.0;
};

}  // namespace proppant::geometry
