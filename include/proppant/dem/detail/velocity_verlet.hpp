#pragma once
/// \file
/// Internal: the velocity-Verlet integrator of the DEM engine (LAMMPS/LIGGGHTS `fix
/// nve/sphere`: initial_integrate = half kick and drift, final_integrate = half kick), for
/// translation and rotation of spheres. Include proppant/dem/simulation.hpp instead.
///
///   v^{n+1/2} = v^n + dt/2 (F^n + F_ext)/m,   x^{n+1} = x^n + dt v^{n+1/2},
///   v^{n+1}   = v^{n+1/2} + dt/2 (F^{n+1} + F_ext)/m,
/// the same for omega with the torque and 1/I. F is the contact and body force of the last
/// evaluation; the external (coupling) force F_ext is read at each kick, so a value set before
/// a step acts on both of its half kicks (LAMMPS `post_force` adds it when forces are
/// recomputed, which would delay its first half kick by half a step). Fixed bodies (inverse
/// mass 0) do not move. The
/// tangential histories are not touched here: they advance once per step inside the force
/// evaluation (arXiv 2410.14798 reports artefacts when history updates and half steps mix).

#include <cmath>
#include <cstddef>

#include "proppant/core/types.hpp"
#include "proppant/dem/particle_set.hpp"

namespace proppant::dem::detail {

/// initial_integrate: first half kick and drift of every free particle; moved(i, x_old) is
/// called after particle i's drift (the counters test the segment x_old -> x_i).
template <class Moved>
void kick_and_drift(ParticleSet& P, double dt, Moved&& moved) {
  const double h = 0.5 * dt;
  const std::size_t n = P.position.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double im = P.inverse_mass[i];
    if (im == 0.0) continue;
    P.velocity[i] += (h * im) * (P.force[i] + P.external_force[i]);
    P.angular_velocity[i] += (h * P.inverse_inertia[i]) * (P.torque[i] + P.external_torque[i]);
    const Vec3 x0 = P.position[i];
    P.position[i] += dt * P.velocity[i];
    moved(i, x0);
  }
}

/// final_integrate: second half kick with the new forces. Returns false when some velocity or
/// position is not finite.
inline bool final_kick(ParticleSet& P, double dt) {
  const double h = 0.5 * dt;
  const std::size_t m = P.position.size();
  double finite = 0;  // stays finite unless some velocity or position is NaN/inf
  for (std::size_t i = 0; i < m; ++i) {
    const double im = P.inverse_mass[i];
    if (im == 0.0) continue;
    P.velocity[i] += (h * im) * (P.force[i] + P.external_force[i]);
    P.angular_velocity[i] += (h * P.inverse_inertia[i]) * (P.torque[i] + P.external_torque[i]);
    finite += 0.0 * (P.velocity[i].sum() + P.position[i].sum());
  }
  return std::isfinite(finite);
}

}  // namespace proppant::dem::detail
