#pragma once
/// \file
/// Internal: the tangential spring-history update with Coulomb truncation shared by the contact
/// laws, written once over a lane type (proppant/dem/detail/lanes.hpp). Include
/// proppant/dem/contact/hertz_mindlin.hpp or linear_spring_dashpot.hpp instead.
///
/// The history xi (tangential spring displacement) is incremented by v_t dt and projected onto
/// the current contact plane (LIGGGHTS 3.x `tangential_model_history.h`, LAMMPS
/// gran/*/history); the spring force is -k_t xi, the damper -gamma_t v_t; then the Coulomb
/// limit mu |F_n| applies as the CoulombLimit says:
///   liggghts: if k_t |xi| > mu |F_n|: F_t = mu |F_n| (-xi/|xi|), xi = -F_t/k_t (no damper);
///             else F_t = -k_t xi - gamma_t v_t;
///   lammps_criterion: F = -k_t xi - gamma_t v_t; if |F| > mu |F_n|: F <- F mu|F_n|/|F| and
///             xi = -F/k_t (the next step starts from the capped force as spring alone).

#include <cmath>

#include "proppant/core/types.hpp"
#include "proppant/dem/contact/contact_law.hpp"
#include "proppant/dem/detail/lanes.hpp"

namespace proppant::dem::detail {

/// Advance the history (h0, h1, h2) and write the tangential force on body i to (f0, f1, f2),
/// for each lane: contact normal (nx, ny, nz), tangential slip velocity (tx, ty, tz), stiffness
/// kt, damping gt, normal force and friction coefficient.
template <class L>
inline void tangential_force_with_history(CoulombLimit limit_kind, L nx, L ny, L nz, L tx, L ty, L tz, L kt,
                                          L gt, L normal_force, double friction, L& h0, L& h1, L& h2,
                                          double dt, L& f0, L& f1, L& f2) {
  h0 = h0 + tx * dt;
  h1 = h1 + ty * dt;
  h2 = h2 + tz * dt;
  const L hn = h0 * nx + h1 * ny + h2 * nz;
  h0 = h0 - hn * nx;
  h1 = h1 - hn * ny;
  h2 = h2 - hn * nz;
  const L mkt = -kt;
  const L s0 = mkt * h0, s1 = mkt * h1, s2 = mkt * h2;  // spring
  f0 = s0 - gt * tx;
  f1 = s1 - gt * ty;
  f2 = s2 - gt * tz;
  const L limit = friction * lane_abs(normal_force);
  // The capped vector: the spring alone (LIGGGHTS) or spring plus damper (LAMMPS' criterion).
  const bool spring_only = limit_kind == CoulombLimit::liggghts;
  const L t0 = spring_only ? s0 : f0, t1 = spring_only ? s1 : f1, t2 = spring_only ? s2 : f2;
  const L trial2 = t0 * t0 + t1 * t1 + t2 * t2;
  const auto slide = trial2 > limit * limit;
  if (lane_any(slide)) {
    const L ratio = limit / lane_sqrt(trial2);
    const L c0 = t0 * ratio, c1 = t1 * ratio, c2 = t2 * ratio;
    h0 = lane_select(slide, (-c0) / kt, h0);
    h1 = lane_select(slide, (-c1) / kt, h1);
    h2 = lane_select(slide, (-c2) / kt, h2);
    f0 = lane_select(slide, c0, f0);
    f1 = lane_select(slide, c1, f1);
    f2 = lane_select(slide, c2, f2);
  }
}

/// Advance `history` and return the tangential force on body i.
inline Vec3 tangential_force_with_history(CoulombLimit limit_kind, const Vec3& n, const Vec3& vt, double kt,
                                          double gt, double normal_force, double friction, Vec3& history,
                                          double dt) {
  Vec3 ft;
  tangential_force_with_history<double>(limit_kind, n.x(), n.y(), n.z(), vt.x(), vt.y(), vt.z(), kt, gt,
                                        normal_force, friction, history[0], history[1], history[2], dt, ft[0],
                                        ft[1], ft[2]);
  return ft;
}

}  // namespace proppant::dem::detail
