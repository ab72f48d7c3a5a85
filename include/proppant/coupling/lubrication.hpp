#pragma once
/// \file
/// Sub-grid lubrication: the normal squeeze-film force that a resolved scheme loses once the
/// gap between two surfaces falls below about two cells (issue 11; waLBerla's
/// LubricationCorrection, Lethe's particle-particle/particle-wall lubrication).
///
/// Model (leading term of the exact solutions, "subtract at the cut-off" form, which trusts the
/// resolved flow down to the cut-off gap h_c and is continuous, zero, there):
///   sphere-sphere  F_1 = 6 pi mu a1^2 a2^2 / (a1 + a2)^2 (1/h - 1/h_c) ((v_2 - v_1) . e) e,
///                  F_2 = -F_1, e the unit vector from 1 to 2, h the surface gap;
///                  for equal spheres (3/2) pi mu a^2 / h (Jeffrey 1982, Mathematika 29:58-83;
///                  the same force as waLBerla's 6 pi mu a1 kappa^2/(1+kappa)^2 (1/eps - 1/eps_c)
///                  and Lethe's 3/2 pi mu (d1 d2/(d1+d2))^2 (1/h - 1/h_max));
///   sphere-wall    F = 6 pi mu a^2 (1/h - 1/h_c) ((v_w - v) . e) e, e from the wall to the
///                  sphere: the a/h -> 0 limit of Brenner's (1961, Chem. Eng. Sci. 16:242-251)
///                  exact series (Cox & Brenner 1967).
/// Applied for 0 < h < h_c only (at h <= 0 the contact law takes over); below h_min the gap
/// is clamped to h_min (not zeroed), h_min = min_gap_fraction * a* with a* = 2 a1 a2/(a1+a2)
/// (one value per pair, so F_2 = -F_1 exactly) or a for a wall.
/// Cut-off: h_c = cutoff_cells * h_grid, default 2 cells (Lethe's `lubrication range max`,
/// Biegert et al. 2017), on by default. Use `enabled = false` for parity with the
/// dissertation, which used no lubrication (seed 2.6). Only the normal term; shear parallel to
/// a wall gets nothing from it. mu is the Newtonian viscosity (for a shear-thinning fluid the
/// caller chooses which viscosity to pass; no source settles it). Units: SI.

#include <algorithm>
#include <cmath>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::coupling {

/// Parameters of the lubrication correction.
struct LubricationParams {
  bool enabled = true;             ///< add the correction (false: parity with the dissertation)
  double cutoff_cells = 2.0;       ///< h_c / h_grid, > 0 [cells]
  double min_gap_fraction = 1e-3;  ///< h_min / a*, in (0, cutoff) [-]
};

/// The normal lubrication correction of one grid.
class Lubrication {
 public:
  using Params = LubricationParams;

  /// \param grid_spacing the fluid cell size h [m] that sets the cut-off h_c = cutoff_cells h
  Lubrication(Params params, double grid_spacing) : params_(params) {
    require_positive("Lubrication", "cutoff_cells", params_.cutoff_cells);
    require_positive("Lubrication", "grid_spacing", grid_spacing);
    require_in_range("Lubrication", "min_gap_fraction", params_.min_gap_fraction, 0.0, 1.0, Bound::open,
                     Bound::open);
    cutoff_ = params_.cutoff_cells * grid_spacing;
  }

  const Params& params() const { return params_; }
  bool enabled() const { return params_.enabled; }
  /// The cut-off gap h_c [m].
  double cutoff_gap() const { return cutoff_; }

  /// Coefficient c of F = c (relative normal velocity) for a sphere pair at surface gap `gap`
  /// [m]: 6 pi mu a1^2 a2^2/(a1+a2)^2 (1/h - 1/h_c), 0 outside (0, h_c) [kg/s].
  double pair_coefficient(double viscosity, double a1, double a2, double gap) const {
    if (!params_.enabled || !(gap > 0.0) || gap >= cutoff_) return 0.0;
    const double astar = 2.0 * a1 * a2 / (a1 + a2);
    const double h = std::max(gap, params_.min_gap_fraction * astar);
    const double k = a1 * a2 / (a1 + a2);
    return 6.0 * pi * viscosity * k * k * (1.0 / h - 1.0 / cutoff_);
  }
  /// Coefficient for a sphere of radius a at gap `gap` [m] from a wall: 6 pi mu a^2 (1/h - 1/h_c).
  double wall_coefficient(double viscosity, double a, double gap) const {
    if (!params_.enabled || !(gap > 0.0) || gap >= cutoff_) return 0.0;
    const double h = std::max(gap, params_.min_gap_fraction * a);
    return 6.0 * pi * viscosity * a * a * (1.0 / h - 1.0 / cutoff_);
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

 private:
  Params params_;
  double cutoff_ = 0.0;
};

}  // namespace proppant::coupling
