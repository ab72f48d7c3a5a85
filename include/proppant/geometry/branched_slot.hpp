#pragma once
/// \file
/// `BranchedSlot`: the branched slot of the dissertation's chapter 6 (section 6.2.1, Figure 6.1,
/// Table 6.1): a main slot of width W1 (x along it, walls normal to y at y = 0 and y = W1,
/// periodic in z over the height H = 2 d, eq. 6.6) with a branch of width W2 leaving its upper
/// wall at angle theta to the main slot's flow direction: leaning downstream for theta < 90 deg,
/// upstream for theta > 90 deg (Figure 6.8's 120 deg).
///
/// Layout (all lengths in particle diameters d unless stated):
///     x_b = upstream_length           upstream corner of the branch opening on y = W1
///     opening along x = W2 / sin(theta)
///     branch axis t = (cos theta, sin theta), across it n = (sin theta, -cos theta)
///     box: x in [0, L_x], y in [0, W1 + branch_length sin(theta)], z in [0, H]
/// Fluid (the solid mask's signed distance, > 0 in the fluid): max(W1 - y, min(s, W2 - s)),
/// s = (x - (x_b, W1)) . n: the main slot united with the branch strip; the cells outside both
/// are static solids (staircase walls on cell faces). Faces:
///   - x_low (inlet): the fully developed profile at the mean velocity <u_f,x>; laminar (3.1)
///     for Newtonian and power-law fluids, or turbulent (6.2)/(6.3) (Newtonian only);
///   - x_high (outlet 1): the same profile for (1 - beta) <u_f,x> (laminar: (6.1); turbulent:
///     recomputed at the lower flow rate, 6.2.1), scaled so that its discrete face flux is
///     exactly (1 - beta) times the inlet's (midpoint sums over the same cells); a
///     cfd::VelocityOutlet: u_x prescribed, u_y and u_z of zero gradient, so that particle wakes
///     leave instead of being reflected;
///   - y_high (outlet 2, the branch end): constant pressure p = 0 (6.4), so that by continuity
///     exactly beta of the inflow leaves through the branch;
///   - y_low: no slip (6.5); z: periodic (6.6).
/// The mean velocity follows from Re_s (6.9) at the modified velocity <u_f,x>(1 - c):
///     Re_s = (2 W1)^n [<u_f,x>(1 - c)]^(2-n) rho_f / (8^(n-1) ((3n+1)/(4n))^n K)
/// (Newtonian: Re_s = 2 W1 <u_f,x>(1 - c) rho_f / mu).
///
/// DEM side: the domain is the box (periodic in z, open in x and y); walls as polygon surfaces:
/// the lower slot wall (a plane), the upper slot wall with the branch opening (one
/// PolygonSurface of two rectangles), the two branch walls (rectangles along t); one insertion
/// region x in [x_b - insert_far, x_b - insert_near], across the slot, at the mass rate (6.7)
///     m_dot = <u_f,x>(1 - c) c W1 H rho_p,
/// with x velocity <u_f,x>(1 - c); three counters (6.2.1): 1 in the main slot before the
/// branch (counts), 2 in the main slot after it (counts and deletes), 3 across the branch
/// (counts and deletes), each positive along the flow.
/// Units: SI (m, kg, s, Pa s^n).

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/inflow_profiles.hpp"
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

/// The inlet and outlet-1 profile family.
enum class SlotFlowRegime { laminar, turbulent };

/// Parameters of the branched slot; defaults are Table 6.1's (beta: its largest value).
struct BranchedSlotParams {
  double particle_diameter = 4e-4;                  ///< d [m], > 0
  double d_over_w1 = 0.1;                           ///< d / W1 [-], in (0, 1)
  double d_over_w2 = 0.2;                           ///< d / W2 [-], in (0, 1]
  double theta_deg = 60.0;                          ///< branch angle theta [deg], in [15, 135]
  double concentration = 0.15;                      ///< c [-], in [0, 0.63)
  double slot_reynolds = 1000.0;                    ///< Re_s (6.9) [-], > 0
  double branch_fraction = 0.2;                     ///< beta [-], in (0, 1)
  double fluid_density = 1000.0;                    ///< rho_f [kg/m^3], > 0
  double consistency = 1e-3;                        ///< mu (Newtonian) or K [Pa s^n], > 0
  double flow_index = 1.0;                          ///< n [-], in (0, 2) (1: Newtonian)
  double particle_density = 2650.0;                 ///< rho_p [kg/m^3], > 0
  SlotFlowRegime regime = SlotFlowRegime::laminar;  ///< inlet / outlet-1 profiles (turbulent: n = 1)
  int cells_per_diameter = 4;                       ///< fluid cells per d, in [1, 64]; W1 / h must be whole
  double height_over_d = 2.0;                       ///< H / d [-] (6.2.1: 2), H / h must be whole
  double upstream_length_over_d = 6.0;    ///< inlet to the branch's upstream corner [d], >= insert_far
  double downstream_length_over_d = 5.0;  ///< branch's downstream corner to outlet 1 [d], >= 2
  double branch_length_over_d = 5.0;      ///< branch wall length from the slot wall [d], > 0
  double insert_far_over_d = 5.0;         ///< insertion region's upstream end before x_b [d]
  double insert_near_over_d = 2.5;        ///< its downstream end before x_b [d] (6.2.3: 2.5 d)
};

class BranchedSlot {
 public:
  using Params = BranchedSlotParams;
  static constexpr std::string_view name() { return "BranchedSlot"; }

  explicit BranchedSlot(Params p = {}) : params_(validated(p)), grid_(make_grid(params_)) {
    const double h = grid_.spacing(0);
    wall_cells_ = static_cast<Index>(std::lround(width1() / h));
    build_boundary();
  }

  const Params& params() const { return params_; }
  const cfd::MacGrid& grid() const { return grid_; }
  const cfd::BoxBoundary& boundary() const { return boundary_; }

  // ---- derived quantities ---------------------------------------------------------------------
  double diameter() const { return params_.particle_diameter; }
  double width1() const { return diameter() / params_.d_over_w1; }               ///< W1 [m]
  double width2() const { return diameter() / params_.d_over_w2; }               ///< W2 [m]
  double height() const { return params_.height_over_d * diameter(); }           ///< H [m]
  double theta() const { return params_.theta_deg * std::numbers::pi / 180.0; }  ///< [rad]
  /// x of the branch opening's upstream and downstream corners on y = W1 [m].
  double opening_start() const { return params_.upstream_length_over_d * diameter(); }
  double opening_end() const { return opening_start() + width2() / std::sin(theta()); }
  /// <u_f,x>(1 - c) from Re_s (6.9) [m/s].
  double modified_mean_velocity() const {
    const Params& p = params_;
    const double n = p.flow_index;
    const double factor = std::pow(8.0, n - 1.0) * std::pow((3.0 * n + 1.0) / (4.0 * n), n);
    return std::pow(
        p.slot_reynolds * factor * p.consistency / (std::pow(2.0 * width1(), n) * p.fluid_density),
        1.0 / (2.0 - n));
  }
  /// <u_f,x>, the inlet's mean velocity [m/s].
  double mean_velocity() const { return modified_mean_velocity() / (1.0 - params_.concentration); }
  /// The insertion mass rate (6.7) [kg/s].
  double insertion_mass_rate() const {
    return dem::insertion_mass_rate(modified_mean_velocity(), params_.concentration, width1() * height(),
                                    params_.particle_density);
  }
  /// Signed distance of x from the fluid region's walls in the x-y plane (> 0 in the fluid) [m].
  double fluid_distance(const Vec3& x) const {
    const double s = (x[0] - opening_start()) * std::sin(theta()) - (x[1] - width1()) * std::cos(theta());
    return std::max(width1() - x[1], std::min(s, width2() - s));
  }

  cfd::SolidMask solid_mask() const {
    return cfd::SolidMask(grid_, [this](const Vec3& x) { return fluid_distance(x); });
  }

  dem::Domain dem_domain() const {
    return dem::Domain(grid_.origin(), grid_.origin() + lengths(),
                       {dem::Boundary::open, dem::Boundary::open, dem::Boundary::periodic});
  }

  std::vector<dem::Wall> walls() const {
    const double w1 = width1(), hz = height(), lx = lengths()[0], top = lengths()[1];
    const double x0 = opening_start(), x1 = opening_end();
    const Vec3 t(std::cos(theta()), std::sin(theta()), 0.0);
    const double along = (top - w1) / std::sin(theta());  // branch wall length up to the box top
    auto rect = [hz](const Vec3& a, const Vec3& b) {
      return dem::PolygonWall::rectangle(a, b, b + Vec3(0, 0, hz), a + Vec3(0, 0, hz));
    };
    std::vector<dem::Wall> w;
    w.emplace_back(dem::PlaneWall(Vec3::Zero(), Vec3::UnitY()));
    w.emplace_back(
        dem::PolygonSurface({rect(Vec3(0, w1, 0), Vec3(x0, w1, 0)), rect(Vec3(x1, w1, 0), Vec3(lx, w1, 0))}));
    w.emplace_back(rect(Vec3(x0, w1, 0), Vec3(x0, w1, 0) + along * t));
    w.emplace_back(rect(Vec3(x1, w1, 0), Vec3(x1, w1, 0) + along * t));
    return w;
  }

  std::vector<dem::InsertionParams> insertion_regions() const {
    dem::InsertionParams r;
    const double d = diameter();
    r.lo = Vec3(opening_start() - params_.insert_far_over_d * d, 0.0, 0.0);
    r.hi = Vec3(opening_start() - params_.insert_near_over_d * d, width1(), height());
    r.mass_rate = insertion_mass_rate();
    r.velocity = Vec3(modified_mean_velocity(), 0.0, 0.0);
    r.radius = 0.5 * d;
    return {r};
  }

  /// Counters 1 (before the branch, 1 d upstream of the opening: counts), 2 (after it, 2 d
  /// downstream of the opening: deletes) and 3 (across the branch, perpendicular to its axis,
  /// 2 d beyond the opening's far corner: deletes); the positive direction is the flow's.
  std::vector<dem::PlaneCounter> counters() const {
    const double d = diameter(), w1 = width1(), hz = height();
    auto across_slot = [&](double x, dem::CounterAction a) {
      return dem::PlaneCounter({Vec3(x, 0, 0), Vec3(x, w1, 0), Vec3(x, w1, hz), Vec3(x, 0, hz)}, a);
    };
    const Vec3 t(std::cos(theta()), std::sin(theta()), 0.0), n(std::sin(theta()), -std::cos(theta()), 0.0);
    const Vec3 base = Vec3(opening_start(), w1, 0.0) + branch_counter_distance() * t;
    const Vec3 far = base + width2() * n;
    const Vec3 up(0, 0, hz);
    return {across_slot(opening_start() - d, dem::CounterAction::count),
            across_slot(opening_end() + 2.0 * d, dem::CounterAction::count_and_delete),
            dem::PlaneCounter({base, base + up, far + up, far}, dem::CounterAction::count_and_delete)};
  }
  /// Distance of counter 3 along the branch axis from the opening's upstream corner [m]: 2 d past
  /// the entrance corner furthest along the axis (the downstream one for theta < 90 deg, which
  /// lies W2 / tan(theta) along it; the upstream one for theta >= 90 deg).
  double branch_counter_distance() const {
    return std::max(0.0, width2() / std::tan(theta())) + 2.0 * diameter();
  }

  /// The inlet and outlet-1 velocities at a face point x [m] (zero outside the main slot); outlet
  /// 1 is a cfd::VelocityOutlet with this velocity (its tangential velocity has zero gradient).
  const cfd::Inflow& inlet() const { return inlet_; }
  const cfd::Inflow& outlet() const { return outlet_; }

 private:
  static Params validated(const Params& p) {
    constexpr const char* who = "BranchedSlot";
    require_positive(who, "particle_diameter", p.particle_diameter);
    require_in_range(who, "d_over_w1", p.d_over_w1, 0.0, 1.0, Bound::open, Bound::open);
    require_in_range(who, "d_over_w2", p.d_over_w2, 0.0, 1.0, Bound::open, Bound::closed);
    require_in_range(who, "theta_deg", p.theta_deg, 15.0, 135.0);
    require_in_range(who, "concentration", p.concentration, 0.0, 0.63, Bound::closed, Bound::open);
    require_positive(who, "slot_reynolds", p.slot_reynolds);
    require_in_range(who, "branch_fraction", p.branch_fraction, 0.0, 1.0, Bound::open, Bound::open);
    require_positive(who, "fluid_density", p.fluid_density);
    require_positive(who, "consistency", p.consistency);
    require_in_range(who, "flow_index", p.flow_index, 0.0, 2.0, Bound::open, Bound::open);
    require_positive(who, "particle_density", p.particle_density);
    if (p.regime == SlotFlowRegime::turbulent && p.flow_index != 1.0)
      throw_invalid(who, "flow_index (turbulent regime)", p.flow_index,
                    "[1, 1] (the defect law (6.2) is Newtonian)");
    if (p.cells_per_diameter < 1 || p.cells_per_diameter > 64)
      throw_invalid(who, "cells_per_diameter", p.cells_per_diameter, "[1, 64]");
    require_positive(who, "height_over_d", p.height_over_d);
    require_positive(who, "branch_length_over_d", p.branch_length_over_d);
    require_positive(who, "insert_near_over_d", p.insert_near_over_d);
    require_in_range(who, "insert_far_over_d", p.insert_far_over_d, p.insert_near_over_d + 1.0, 1e6);
    require_in_range(who, "upstream_length_over_d", p.upstream_length_over_d, p.insert_far_over_d, 1e6);
    require_in_range(who, "downstream_length_over_d", p.downstream_length_over_d, 2.0 + 0.5, 1e6);
    // A branch leaning upstream (theta > 90 deg) must end at least d downstream of the inlet.
    const double lean = p.branch_length_over_d * std::cos(p.theta_deg * std::numbers::pi / 180.0);
    if (p.upstream_length_over_d + lean < 1.0)
      throw_invalid(who, "theta_deg (the branch leaning upstream reaches the inlet)", p.theta_deg,
                    "angles with upstream_length_over_d + branch_length_over_d cos(theta) >= 1");
    const double n = p.cells_per_diameter;
    auto whole = [&](const char* what, double cells) {
      if (std::abs(cells - std::round(cells)) > 1e-6)
        throw_invalid(who, what, cells,
                      "whole numbers (choose cells_per_diameter so that the walls lie on cell faces)");
    };
    whole("W1 / h = cells_per_diameter / d_over_w1", n / p.d_over_w1);
    whole("H / h = cells_per_diameter * height_over_d", n * p.height_over_d);
    return p;
  }

  // The box: x up to the downstream length or the branch's lean, whichever reaches further; y up
  // to the branch length along its axis; cubic cells of d / cells_per_diameter.
  static cfd::MacGrid make_grid(const Params& p) {
    const double d = p.particle_diameter, h = d / p.cells_per_diameter;
    const double th = p.theta_deg * std::numbers::pi / 180.0, w1 = d / p.d_over_w1, w2 = d / p.d_over_w2;
    const double lean = p.branch_length_over_d * d * std::cos(th);
    const double lx =
        p.upstream_length_over_d * d + w2 / std::sin(th) + std::max(p.downstream_length_over_d * d, lean + d);
    const double ly = w1 + p.branch_length_over_d * d * std::sin(th);
    const Index nx = static_cast<Index>(std::ceil(lx / h - 1e-9)),
                ny = static_cast<Index>(std::ceil(ly / h - 1e-9));
    const Index nz = static_cast<Index>(std::lround(p.height_over_d * p.cells_per_diameter));
    return cfd::MacGrid({nx, ny, nz}, Vec3(nx * h, ny * h, nz * h));
  }

  Vec3 lengths() const { return Vec3(grid_.length(0), grid_.length(1), grid_.length(2)); }

  void build_boundary() {
    const Params& p = params_;
    cfd::SlotInflow s;
    s.mean_velocity = mean_velocity();
    s.slot_width = width1();
    s.wall_position = 0.0;
    s.wall_axis = 1;
    s.flow_axis = 0;
    s.flow_index = p.flow_index;
    s.branch_fraction = 0.0;
    cfd::SlotInflow o = s;
    o.branch_fraction = p.branch_fraction;
    const double nu = p.consistency / p.fluid_density;
    const cfd::Inflow in = p.regime == SlotFlowRegime::laminar ? cfd::power_law_slot_inflow(s)
                                                               : cfd::turbulent_slot_inflow(s, nu);
    const cfd::Inflow out = p.regime == SlotFlowRegime::laminar ? cfd::power_law_slot_inflow(o)
                                                                : cfd::turbulent_slot_inflow(o, nu);
    // The discrete flux of a face: the midpoint sum over the cells of the slot (u is uniform in z).
    const double h = grid_.spacing(1);
    auto flux = [&](const cfd::Inflow& f, double x) {
      double q = 0.0;
      for (Index j = 0; j < wall_cells_; ++j) q += f.velocity(Vec3(x, (j + 0.5) * h, 0.5 * h), 0.0)[0];
      return q;
    };
    const double q_in = flux(in, 0.0), q_out = flux(out, grid_.length(0));
    if (!(q_in > 0.0) || !(q_out > 0.0))
      throw InvalidParameter("BranchedSlot: the inlet or outlet-1 profile has no flux on this grid (" +
                             std::to_string(wall_cells_) + " cells across W1)");
    const double scale = (1.0 - p.branch_fraction) * q_in / q_out;
    inlet_ = in;
    outlet_ = cfd::Inflow{[out, scale](const Vec3& x, double t) { return Vec3(scale * out.velocity(x, t)); }};
    boundary_.set(cfd::Face::x_low, inlet_);
    // Outlet 1 keeps its flux (the split is exact) and lets the tangential velocity leave: an
    // Inflow face there reflected the particle wakes (u_y = u_z = 0 on the face), whose
    // velocities in the last cell column then set the step (docs/performance.md).
    boundary_.set(cfd::Face::x_high, cfd::VelocityOutlet{outlet_.velocity});
    boundary_.set(cfd::Face::y_low, cfd::NoSlipWall{});
    boundary_.set(cfd::Face::y_high, cfd::ConstantPressure{0.0});
  }

  Params params_;
  cfd::MacGrid grid_;
  cfd::BoxBoundary boundary_;
  Index wall_cells_ = 0;
  cfd::Inflow inlet_, outlet_;
};

}  // namespace proppant::geometry
