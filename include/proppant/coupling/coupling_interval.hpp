#pragma once
/// \file
/// The coupling interval: how many DEM sub-steps N one fluid step holds, and the two steps.
///
/// Rule (dissertation 2.5.2; design/coupling.md section 4):
///   1. the DEM step may not exceed its stable step dt_DEM (safety fraction times the smaller
///      of the Rayleigh and Hertz times, seed 2.5.2.1, dem/time_step.hpp);
///   2. the fluid step dt is the flow's own stable step, further limited by a particle Courant
///      number, max|v_p| dt / h <= cfl, so that covered cells and markers move less than cfl
///      cells per step;
///   3. automatic: N = ceil(dt / dt_DEM), then dt_DEM = dt / N and dt = N dt_DEM, so that the
///      clocks of both engines advance by the same sum and the held fluid impulse F dt is exact;
///   4. fixed (the dissertation's mode, N = 20-100): dt_DEM is the DEM's stable step, dt = N dt_DEM;
///      the plan reports when that dt exceeds the flow's stable step (courant_exceeded).
/// The hydrodynamic force and torque are held constant over the N sub-steps, as CFDEM's
/// `couplingInterval` does (LIGGGHTS `fix cfd/coupling/force` adds the same force each step).
/// N is capped at max_substeps; the fluid step then shrinks to max_substeps dt_DEM.
/// plan_with_dem_step() is the same rule for a DEM whose step cannot change between fluid
/// steps: N = floor(dt / dt_DEM) (at least 1), dt = N dt_DEM (the resolved solver uses plan()
/// with dem::Simulation::set_time_step).
/// Units: s, m, m/s.

#include <algorithm>
#include <cmath>

#include "proppant/core/error.hpp"

namespace proppant::coupling {

/// Parameters of the coupling interval.
struct CouplingIntervalParams {
  int fixed_substeps = 0;      ///< N >= 1 fixes the interval; 0 chooses it automatically
  double particle_cfl = 0.5;   ///< max |v_p| dt / h allowed, (0, 1]
  int max_substeps = 1000000;  ///< cap on N, >= 1
};

/// One fluid step's plan.
struct CouplingPlan {
  int substeps = 1;               ///< N, DEM steps in this fluid step
  double dem_step = 0.0;          ///< dt_DEM [s]
  double fluid_step = 0.0;        ///< dt = N dt_DEM [s]
  bool courant_exceeded = false;  ///< fixed N gave a dt above the fluid's or particles' limit
};

/// The coupling-interval rule.
class CouplingInterval {
 public:
  using Params = CouplingIntervalParams;

  explicit CouplingInterval(Params params = {}) : params_(params) {
    if (params_.fixed_substeps < 0)
      throw_invalid("CouplingInterval", "fixed_substeps", params_.fixed_substeps, "[0, inf) (0: automatic)");
    require_in_range("CouplingInterval", "particle_cfl", params_.particle_cfl, 0.0, 1.0, Bound::open);
    if (params_.max_substeps < 1)
      throw_invalid("CouplingInterval", "max_substeps", params_.max_substeps, "[1, inf)");
  }

  const Params& params() const { return params_; }

  /// \param fluid_stable_step the flow's stable step [s] (CFL and viscous limits)
  /// \param dem_stable_step the DEM's stable step [s]
  /// \param max_particle_speed max |v_p| [m/s]
  /// \param cell_size the smallest grid spacing h [m]
  CouplingPlan plan(double fluid_stable_step, double dem_stable_step, double max_particle_speed,
                    double cell_size) const {
    require_positive("CouplingInterval::plan", "fluid_stable_step", fluid_stable_step);
    require_positive("CouplingInterval::plan", "dem_stable_step", dem_stable_step);
    require_non_negative("CouplingInterval::plan", "max_particle_speed", max_particle_speed);
    require_positive("CouplingInterval::plan", "cell_size", cell_size);
    double dt = fluid_stable_step;
    if (max_particle_speed > 0.0) dt = std::min(dt, params_.particle_cfl * cell_size / max_particle_speed);
    CouplingPlan p;
    if (params_.fixed_substeps > 0) {
      p.substeps = std::min(params_.fixed_substeps, params_.max_substeps);
      p.dem_step = dem_stable_step;
      p.fluid_step = p.substeps * p.dem_step;
      p.courant_exceeded = p.fluid_step > dt * (1.0 + 1e-12);
      return p;
    }
    const double ratio = std::ceil(dt / dem_stable_step * (1.0 - 1e-12));
    p.substeps = static_cast<int>(std::clamp(ratio, 1.0, static_cast<double>(params_.max_substeps)));
    p.dem_step = std::min(dt / p.substeps, dem_stable_step);
    p.fluid_step = p.substeps * p.dem_step;
    return p;
  }

  /// The rule with a DEM step that stays fixed [s] (see the file comment).
  CouplingPlan plan_with_dem_step(double fluid_stable_step, double dem_step, double max_particle_speed,
                                  double cell_size) const {
    CouplingPlan p = plan(fluid_stable_step, dem_step, max_particle_speed, cell_size);
    if (params_.fixed_substeps > 0) return p;
    double dt = fluid_stable_step;
    if (max_particle_speed > 0.0) dt = std::min(dt, params_.particle_cfl * cell_size / max_particle_speed);
    const double ratio = std::floor(dt / dem_step * (1.0 + 1e-12));
    p.substeps = static_cast<int>(std::clamp(ratio, 1.0, static_cast<double>(params_.max_substeps)));
    p.dem_step = dem_step;
    p.fluid_step = p.substeps * dem_step;
    p.courant_exceeded = p.fluid_step > dt * (1.0 + 1e-12);
    return p;
  }

 private:
  Params params_;
};

}  // namespace proppant::coupling
