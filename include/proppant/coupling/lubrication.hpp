#pragma once
/// \file
/// Sub-grid lubrication: the normal squeeze-film force that a resolved scheme loses once the
/// gap between two surfaces falls below about two cells (issue 11; waLBerla's
/// LubricationCorrection, Lethe's particle-particle/particle-wall lubrication).
///
/// Exact small-gap forces (leading terms): sphere-sphere F_1 = 6 pi mu k^2 / h ((v_2 - v_1) . e) e,
/// k = a1 a2 / (a1 + a2), F_2 = -F_1, e the unit vector from 1 to 2, h the surface gap; for equal
/// spheres (3/2) pi mu a^2 / h (Jeffrey 1982, Mathematika 29:58-83; waLBerla's
/// 6 pi mu a1 kappa^2/(1+kappa)^2 / eps, Lethe's 3/2 pi mu (d1 d2/(d1+d2))^2 / h); sphere-wall
/// k = a, e from the wall to the sphere: the a/h -> 0 limit of Brenner's (1961, Chem. Eng. Sci.
/// 16:242-251) exact series (Cox & Brenner 1967).
///
/// Correction = the exact force less the part the grid already resolves (docs/coupling.md,
/// "Lubrication below the grid"), with f(x) = 1/x - 1/(x + delta):
///   F = 6 pi mu k^2 (f(h) - f(h_c)) (relative normal velocity) for 0 < h < h_c, else 0,
/// h_c = max(cutoff_cells h_grid, cutoff_radii a*) the cut-off, delta = resolved_offset_cells
/// h_grid. The model of the resolved part: the exact force at the gap widened by delta (a
/// scheme that sees the surfaces blurred by a fraction of a cell), so f(h) is what the grid
/// misses; delta = 0 stands for delta -> inf, f(x) = 1/x, the classic "subtract at the
/// cut-off" form of waLBerla and Lethe (a resolved force frozen at its cut-off value below it).
/// Both forms are continuous (zero) at h_c. Calibrated per scheme against Brenner's
/// sphere-wall approach (calibrated_lubrication<Scheme>()): FictitiousDomain (interface
/// stencil) delta = 0.55 cells, h_c = 2.5 cells; DirectForcing the classic form with h_c = 0.4 a
/// (its resolved force stops rising at lambda ~ 4 at every resolution, so its cut-off scales
/// with the radius, not the cell). The bare LubricationParams{} is the classic 2-cell form.
/// Calibrated on a held sphere after 0.3 W^2/nu of a slot (the resolved force at sub-cell gaps
/// still rises after that, docs/coupling.md); pairs use the same form with a*, not calibrated.
/// Applied for 0 < h < h_c only (at h <= 0 the contact law takes over); below h_min the gap
/// is clamped to h_min (not zeroed), h_min = min_gap_fraction * a* with a* = 2 a1 a2/(a1+a2)
/// (one value per pair, so F_2 = -F_1 exactly) or a for a wall. On by default. Use
/// `enabled = false` for parity with the dissertation, which used no lubrication (seed 2.6).
/// Only the normal term; shear parallel to a wall gets nothing from it. mu is the Newtonian
/// viscosity (for a shear-thinning fluid the caller chooses which viscosity to pass; no source
/// settles it).
/// Held over a coupling interval: a resolved solver evaluates the force once per fluid step and
/// holds it over the step's DEM sub-steps. As a plain damper F = -c v held over dt that is
/// explicit Euler, unstable once c dt / m > 2: with c ~ 6 pi mu a^2 / h at the clamped gap it
/// reaches c dt / m ~ 90 for a 2 mm glass sphere resting on a floor in 0.05 Pa s oil at a 1 ms
/// fluid step, and the step-to-step sign flips of the held force pressed spheres 0.13 r into
/// each other (docs/coupling.md, "touching particles"). held_pair_force / held_wall_force hand
/// over instead the force whose impulse over dt is that of the damper integrated exactly,
/// m v (1 - exp(-c dt / m)) (m the reduced mass of the pair, or the sphere's; c dt / m -> 0
/// gives back c v): it can at most stop the relative normal approach within the interval and
/// never reverses it. Units: SI.

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::coupling {

/// Parameters of the lubrication correction (the bare default: the classic form, h_c = 2
/// cells; a resolved solver starts from calibrated_lubrication<Scheme>() instead).
struct LubricationParams {
  bool enabled = true;                 ///< add the correction (false: parity with the dissertation)
  double cutoff_cells = 2.0;           ///< h_c / h_grid, >= 0 [cells]
  double min_gap_fraction = 1e-3;      ///< h_min / a*, in (0, 1) [-]
  double cutoff_radii = 0.0;           ///< h_c / a* (or a), >= 0 [-]; h_c the larger of the two
  double resolved_offset_cells = 0.0;  ///< delta / h_grid, >= 0 [cells]; 0: the classic form
};

struct FictitiousDomainParams;  // coupling/fictitious_domain.hpp
struct DirectForcingParams;     // coupling/direct_forcing.hpp

/// The correction calibrated for a coupling scheme against Brenner's sphere-wall approach at
/// gaps 0.05-1 a, 4-16 cells per diameter (docs/coupling.md, "Lubrication below the grid"):
/// FictitiousDomain (calibrated with the interface stencil) resolved offset 0.55 cells, cut-off
/// 2.5 cells; DirectForcing the classic form with the cut-off 0.4 a; any other scheme the bare
/// default (classic, 2 cells).
template <class Scheme>
constexpr LubricationParams calibrated_lubrication() {
  LubricationParams p;
  if constexpr (std::is_same_v<typename Scheme::Params, FictitiousDomainParams>) {
    p.cutoff_cells = 2.5;
    p.resolved_offset_cells = 0.55;
  } else if constexpr (std::is_same_v<typename Scheme::Params, DirectForcingParams>) {
    p.cutoff_cells = 0.0;
    p.cutoff_radii = 0.4;
  }
  return p;
}

/// The normal lubrication correction of one grid.
class Lubrication {
 public:
  using Params = LubricationParams;

  /// \param grid_spacing the fluid cell size h [m] that sets the cut-off h_c = cutoff_cells h
  Lubrication(Params params, double grid_spacing) : params_(params) {
    require_non_negative("Lubrication", "cutoff_cells", params_.cutoff_cells);
    require_non_negative("Lubrication", "cutoff_radii", params_.cutoff_radii);
    if (!(params_.cutoff_cells > 0.0) && !(params_.cutoff_radii > 0.0))
      throw_invalid("Lubrication", "cutoff_cells", params_.cutoff_cells, "(0, inf) when cutoff_radii = 0");
    require_non_negative("Lubrication", "resolved_offset_cells", params_.resolved_offset_cells);
    require_positive("Lubrication", "grid_spacing", grid_spacing);
    require_in_range("Lubrication", "min_gap_fraction", params_.min_gap_fraction, 0.0, 1.0, Bound::open,
                     Bound::open);
    cutoff_ = params_.cutoff_cells * grid_spacing;
    offset_ = params_.resolved_offset_cells * grid_spacing;
  }

  const Params& params() const { return params_; }
  bool enabled() const { return params_.enabled; }
  /// The cut-off gap h_c [m] for spheres of radius (or a*) up to `radius` [m]: the largest gap
  /// at which the correction acts (the reach of the pair search).
  double cutoff_gap(double radius = 0.0) const { return std::max(cutoff_, params_.cutoff_radii * radius); }

  /// Coefficient c of F = c (relative normal velocity) for a sphere pair at surface gap `gap`
  /// [m]: 6 pi mu a1^2 a2^2/(a1+a2)^2 (f(h) - f(h_c)), 0 outside (0, h_c) [kg/s].
  double pair_coefficient(double viscosity, double a1, double a2, double gap) const {
    const double k = a1 * a2 / (a1 + a2);
    return coefficient(viscosity, k, 2.0 * k, gap);
  }
  /// Coefficient for a sphere of radius a at gap `gap` [m] from a wall: 6 pi mu a^2 (f(h) - f(h_c)).
  double wall_coefficient(double viscosity, double a, double gap) const {
    return coefficient(viscosity, a, a, gap);
  }

  /// Force on sphere 1 [N] (sphere 2 takes the negative). `separation` = x_2 - x_1
  /// (minimum image) [m], velocities [m/s].
  Vec3 pair_force(double viscosity, double a1, double a2, const Vec3& separation, const Vec3& v1,
                  const Vec3& v2) const {
    const double dist = separation.norm();
    if (!(dist > 0.0)) return Vec3::Zero();
    const double c = pair_coefficient(viscosity, a1, a2, dist - a1 - a2);
    if (c == 0.0) return Vec3::Zero();
    const Vec3 e = separation / dist;
    return c * (v2 - v1).dot(e) * e;
  }
  /// Force on a sphere [N] at gap `gap` [m] from a wall with unit normal `normal` pointing from
  /// the wall to the sphere, sphere velocity v and wall velocity v_wall [m/s].
  Vec3 wall_force(double viscosity, double a, double gap, const Vec3& normal, const Vec3& v,
                  const Vec3& v_wall = Vec3::Zero()) const {
    const double c = wall_coefficient(viscosity, a, gap);
    if (c == 0.0) return Vec3::Zero();
    return c * (v_wall - v).dot(normal) * normal;
  }

  /// The coefficient c of a damper that acts on a body of inverse mass `inverse_mass` [1/kg]
  /// (the pair's 1/m1 + 1/m2; 0 for a fixed body) over `interval` [s], replaced by the one
  /// whose impulse equals the exact damper's: (1 - exp(-c dt / m)) m / dt <= min(c, m / dt).
  static double held_coefficient(double c, double inverse_mass, double interval) {
    const double x = c * inverse_mass * interval;
    if (!(x > 1e-12)) return c;  // a fixed body, no interval, or no damper: the plain force
    return -std::expm1(-x) / (inverse_mass * interval);
  }
  /// pair_force held over `interval` [s] (see the file comment); inverse masses [1/kg].
  Vec3 held_pair_force(double viscosity, double a1, double a2, const Vec3& separation, const Vec3& v1,
                       const Vec3& v2, double inverse_mass_1, double inverse_mass_2, double interval) const {
    const double dist = separation.norm();
    if (!(dist > 0.0)) return Vec3::Zero();
    const double c = pair_coefficient(viscosity, a1, a2, dist - a1 - a2);
    if (c == 0.0) return Vec3::Zero();
    const Vec3 e = separation / dist;
    return held_coefficient(c, inverse_mass_1 + inverse_mass_2, interval) * (v2 - v1).dot(e) * e;
  }
  /// wall_force held over `interval` [s]; inverse mass of the sphere [1/kg].
  Vec3 held_wall_force(double viscosity, double a, double gap, const Vec3& normal, const Vec3& v,
                       double inverse_mass, double interval, const Vec3& v_wall = Vec3::Zero()) const {
    const double c = wall_coefficient(viscosity, a, gap);
    if (c == 0.0) return Vec3::Zero();
    return held_coefficient(c, inverse_mass, interval) * (v_wall - v).dot(normal) * normal;
  }

 private:
  // 6 pi mu k^2 (f(h) - f(h_c)), f(x) = 1/x - 1/(x + delta) (1/x for delta = 0); a_ref = a*
  // (pair) or a (wall) sets the clamp and the cut-off in radii.
  double coefficient(double viscosity, double k, double a_ref, double gap) const {
    const double hc = cutoff_gap(a_ref);
    if (!params_.enabled || !(gap > 0.0) || gap >= hc) return 0.0;
    const double h = std::max(gap, params_.min_gap_fraction * a_ref);
    const auto f = [&](double x) { return offset_ > 0.0 ? 1.0 / x - 1.0 / (x + offset_) : 1.0 / x; };
    return std::max(0.0, 6.0 * pi * viscosity * k * k * (f(h) - f(hc)));  // 0 if h_min >= h_c
  }

  Params params_;
  double cutoff_ = 0.0;
  double offset_ = 0.0;
};

}  // namespace proppant::coupling
