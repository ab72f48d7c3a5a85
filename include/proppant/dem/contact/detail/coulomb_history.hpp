#pragma once
/// \file
/// Internal: the tangential spring-history update with Coulomb truncation shared by the contact
/// laws, written once over a lane type (proppant/dem/detail/lanes.hpp). Include
/// proppant/dem/contact/hertz_mindlin.hpp or linear_spring_dashpot.hpp instead.
///
/// After LIGGGHTS 3.x `tangential_model_history.h`: the history (tangential spring displacement)
/// is incremented by v_t dt and projected onto the current contact plane; the trial force is
/// F_t = -k_t xi - gamma_t v_t. When |F_t| > mu |F_n| the force is scaled to the Coulomb limit,
/// the history reset to match (xi = -F_t/k_t, so the step's force is all spring: no tangential
/// damping in that step). Unlike LIGGGHTS 3.x, which compares only the spring part k_t |xi| with
/// the limit and then adds the damper, the total force is limited (as LAMMPS gran/*/history
/// does): otherwise the damper alone exceeds the Coulomb force at the start of a sliding
/// contact and Chung & Ooi test 6 (e = 0.5) gets ~9 % too much friction impulse.

#include <cmath>

#include "proppant/core/types.hpp"
#include "proppant/dem/detail/lanes.hpp"

namespace proppant::dem::detail {

/// Advance the history (h0, h1, h2) and write the tangential force on body i to (f0, f1, f2),
/// for each lane: contact normal (nx, ny, nz), tangential slip velocity (tx, ty, tz), stiffness
/// kt, damping gt, normal force and friction coefficient.
template <class L>
inline void tangential_force_with_history(L nx, L ny, L nz, L tx, L ty, L tz, L kt, L gt, L normal_force,
                                          double friction, L& h0, L& h1, L& h2, double dt, L& f0, L& f1,
                                          L& f2) {
  h0 = h0 + tx * dt;
  h1 = h1 + ty * dt;
  h2 = h2 + tz * dt;
  const L hn = h0 * nx + h1 * ny + h2 * nz;
  h0 = h0 - hn * nx;
  h1 = h1 - hn * ny;
  h2 = h2 - hn * nz;
  const L mkt = -kt;
  f0 = mkt * h0 - gt * tx;
  f1 = mkt * h1 - gt * ty;
  f2 = mkt * h2 - gt * tz;
  const L trial2 = f0 * f0 + f1 * f1 + f2 * f2;
  const L limit = friction * lane_abs(normal_force);
  const auto slide = trial2 > limit * limit;
  if (lane_any(slide)) {
    const L s = limit / lane_sqrt(trial2);
    const L s0 = f0 * s, s1 = f1 * s, s2 = f2 * s;
    h0 = lane_select(slide, (-s0) / kt, h0);
    h1 = lane_select(slide, (-s1) / kt, h1);
    h2 = lane_select(slide, (-s2) / kt, h2);
    f0 = lane_select(slide, s0, f0);
    f1 = lane_select(slide, s1, f1);
    f2 = lane_select(slide, s2, f2);
  }
}

/// Advance `history` and return the tangential force on body i.
inline Vec3 tangential_force_with_history(const Vec3& n, const Vec3& vt, double kt, double gt,
                                          double normal_force, double friction, Vec3& history, double dt) {
  Vec3 ft;
  tangential_force_with_history<double>(n.x(), n.y(), n.z(), vt.x(), vt.y(), vt.z(), kt, gt, normal_force,
                                        friction, history[0], history[1], history[2], dt, ft[0], ft[1],
                                        ft[2]);
  return ft;
}

}  // namespace proppant::dem::detail
