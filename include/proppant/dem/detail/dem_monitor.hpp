#pragma once
/// \file
/// Internal: the DEM instability monitor. The force passes note the deepest overlap beyond
/// the limit; after each step the monitor throws InstabilityError naming the worst pair (or a
/// particle whose state is not finite), the time and the step. Include
/// proppant/dem/simulation.hpp instead.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/dem/material.hpp"
#include "proppant/dem/particle_set.hpp"
#include "proppant/dem/time_step.hpp"

namespace proppant::dem::detail {

/// The largest step allowed by the Rayleigh and Hertz criteria (dissertation 2.5.2.1) for
/// spheres of the smallest radius of each material present (rmin[a] >= 1e300: none of a),
/// against every other present material and every wall: safety * min(T_R, T_H).
inline double stable_time_step(const std::vector<Material>& materials, const std::vector<PairMaterial>& pair,
                               const std::vector<double>& rmin,
                               const std::vector<std::optional<Index>>& wall_material,
                               double max_impact_speed, double safety_fraction) {
  double tmin = 1e300;
  const std::size_t nm = materials.size();
  for (std::size_t a = 0; a < nm; ++a) {
    if (rmin[a] >= 1e300) continue;
    const Material& m = materials[a];
    const double r = rmin[a];
    const double mass = m.density * 4.0 / 3.0 * pi * r * r * r;
    tmin = std::min(tmin, rayleigh_time(r, m.density, m.shear_modulus(), m.poisson_ratio));
    // Hertz time: equal spheres of this material and of every other present material, and walls.
    for (std::size_t b = 0; b < nm; ++b) {
      if (rmin[b] >= 1e300) continue;
      const double rb = rmin[b], mb = materials[b].density * 4.0 / 3.0 * pi * rb * rb * rb;
      tmin = std::min(tmin, hertz_time(mass * mb / (mass + mb), r * rb / (r + rb),
                                       pair[a * nm + b].effective_youngs_modulus, max_impact_speed));
    }
    for (const auto& wm : wall_material) {
      const PairMaterial p = pair_material(
          m, wm ? std::optional<Material>(materials[static_cast<std::size_t>(*wm)]) : std::nullopt);
      tmin = std::min(tmin, hertz_time(mass, r, p.effective_youngs_modulus, max_impact_speed));
    }
  }
  return safety_fraction * tmin;
}

class DemMonitor {
 public:
  /// Forget the overlaps of the previous force evaluation.
  void reset() { worst_overlap_ = 0; }

  /// An overlap / radius `ratio` beyond the limit between particle i and j (j >= n: wall j - n).
  void note_overlap(double ratio, std::size_t i, std::size_t j) {
    if (ratio > worst_overlap_) {
      worst_overlap_ = ratio;
      worst_i_ = i;
      worst_j_ = j;
    }
  }

  /// Throw InstabilityError if an overlap was noted or (all_finite false) some position or
  /// velocity is not finite.
  void check(const ParticleSet& P, double max_overlap_fraction, bool all_finite, double time,
             long long steps) const {
    if (worst_overlap_ > 0) {
      const std::size_t n = P.position.size();
      const std::string other = worst_j_ >= n ? "wall " + std::to_string(worst_j_ - n)
                                              : "particle " + std::to_string(worst_j_) + " (id " +
                                                    std::to_string(P.id[worst_j_]) + ")";
      throw InstabilityError(
          "Simulation: overlap / radius = " + proppant::detail::format_value(worst_overlap_) +
          " exceeds max_overlap_fraction = " + proppant::detail::format_value(max_overlap_fraction) +
          " between particle " + std::to_string(worst_i_) + " (id " + std::to_string(P.id[worst_i_]) +
          ") and " + other + " at t = " + proppant::detail::format_value(time) + " s, step " +
          std::to_string(steps) + "; reduce time_step or check the input");
    }
    if (all_finite) return;
    for (std::size_t i = 0; i < P.position.size(); ++i) {
      if (!std::isfinite(P.velocity[i].squaredNorm() + P.position[i].squaredNorm())) {
        throw InstabilityError("Simulation: velocity or position of particle " + std::to_string(i) + " (id " +
                               std::to_string(P.id[i]) + ") is not finite at t = " +
                               proppant::detail::format_value(time) + " s, step " + std::to_string(steps));
      }
    }
  }

 private:
  double worst_overlap_ = 0;
  std::size_t worst_i_ = 0, worst_j_ = 0;
};

}  // namespace proppant::dem::detail
