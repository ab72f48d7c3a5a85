#pragma once
/// \file
/// Hertz-Mindlin contact with tangential history: the dissertation's eq. (2.10),
///   F_ij = (k_n delta n_ij - gamma_n v_n n_ij) + (-k_t xi_ij - gamma_t v_t),
/// with the coefficients that LIGGGHTS 3.x (`pair gran model hertz tangential history`) uses
/// (Kloss et al. 2012; Tsuji et al. 1992; Di Renzo & Di Maio 2004):
///   k_n = 4/3 E* sqrt(R* delta),   S_n = 2 E* sqrt(R* delta),
///   k_t = S_t = 8 G* sqrt(R* delta),
///   gamma_{n,t} = -2 sqrt(5/6) beta sqrt(S_{n,t} m*),  beta = ln e / sqrt(ln^2 e + pi^2),
/// tangential history xi accumulated from the slip velocity, projected onto the contact plane
/// and limited by Coulomb friction mu |F_n| as LIGGGHTS does (spring capped, history reset to
/// match, damper only while sticking; Params::coulomb_limit = CoulombLimit::lammps_criterion caps spring
/// plus damper instead); the engine clears it when the contact ends.
/// Note: eq. (2.10) as printed uses the overlap delta and one relative speed for both
/// components; the tangential spring acts on the tangential displacement xi and each damper on
/// its own velocity component (see docs/dem.md, discrepancies).
/// Validity: elastic spheres, delta << R*, e in (0, 1]; with damping the rebound restitution
/// equals e only approximately for Hertz (within ~1 % for the Chung & Ooi test 3 cases).
/// Reference: Chung & Ooi (2011) Granular Matter 13:643 for the verification suite.
/// Units: SI (m, m/s, kg, Pa, N).

#include <cmath>
#include <string_view>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "proppant/core/types.hpp"
#include "proppant/dem/contact/contact_law.hpp"
#include "proppant/dem/contact/detail/contact_lanes.hpp"
#include "proppant/dem/contact/detail/coulomb_history.hpp"
#include "proppant/dem/detail/lanes.hpp"
#include "proppant/dem/material.hpp"

namespace proppant::dem {

struct HertzMindlin {
  using Params = HertzParams;

  HertzMindlin() = default;
  explicit HertzMindlin(Params p) : params_(p) {}

  static constexpr std::string_view name() { return "HertzMindlin"; }
  const Params& params() const { return params_; }

  /// Normal stiffness k_n = 4/3 E* sqrt(R* delta) [N/m] (secant: F_n,elastic = k_n delta).
  static double normal_stiffness(const PairMaterial& p, double effective_radius, double overlap) {
    return 4.0 / 3.0 * p.effective_youngs_modulus * std::sqrt(effective_radius * overlap);
  }

  Vec3 force(const PairMaterial& p, const ContactKinematics& k, Vec3& history, double dt) const {
    Vec3 f;
    force_scalar(p, k.normal.x(), k.normal.y(), k.normal.z(), k.overlap, k.normal_velocity,
                 k.tangential_velocity.x(), k.tangential_velocity.y(), k.tangential_velocity.z(),
                 k.effective_radius, k.effective_mass, history.data(), dt, f.data());
    return f;
  }

  /// The law written once over a lane type L (double, or detail::Sse2 for two contacts): the
  /// kinematics c, R* and m* per lane; advances the history (h0, h1, h2) and writes the force
  /// on body i to (f0, f1, f2). The engine's pair loop calls it directly.
  template <class L>
  void force_lanes(const PairMaterial& p, const detail::ContactLanes<L>& c, L effective_radius,
                   L effective_mass, L& h0, L& h1, L& h2, double dt, L& f0, L& f1, L& f2) const {
    const L sqrt_rd = detail::lane_sqrt(effective_radius * c.overlap);
    const L sn = (2.0 * p.effective_youngs_modulus) * sqrt_rd;
    const L st = (8.0 * p.effective_shear_modulus) * sqrt_rd;
    const L kn = (2.0 / 3.0) * sn;
    constexpr double minus_2_sqrt_5_6 = -1.8257418583505538;  // -2 sqrt(5/6)
    L gn = detail::splat<L>(0.0), gt = detail::splat<L>(0.0);
    if (p.restitution_beta != 0.0) {
      gn = (minus_2_sqrt_5_6 * p.restitution_beta) * detail::lane_sqrt(sn * effective_mass);
      gt = gn * p.sqrt_tangential_to_normal_stiffness;  // sqrt(S_t m*) = sqrt(S_n m*) sqrt(S_t/S_n)
    }
    L fn = kn * c.overlap - gn * c.normal_velocity;
    if (params_.normal_force == NormalForce::clamp_at_zero) fn = detail::lane_select(fn < 0.0, 0.0, fn);
    L t0, t1, t2;
    detail::tangential_force_with_history(params_.coulomb_limit, c.nx, c.ny, c.nz, c.tx, c.ty, c.tz, st, gt,
                                          fn, p.friction, h0, h1, h2, dt, t0, t1, t2);
    f0 = fn * c.nx + t0;
    f1 = fn * c.ny + t1;
    f2 = fn * c.nz + t2;
  }

  /// force() on scalars: normal (nx, ny, nz), overlap, normal velocity, tangential slip
  /// (tx, ty, tz), R*, m*; advances the history h[0..2] and writes the force on body i to
  /// f[0..2]. force_lanes<double>.
  void force_scalar(const PairMaterial& p, double nx, double ny, double nz, double overlap,
                    double normal_velocity, double tx, double ty, double tz, double effective_radius,
                    double effective_mass, double* h, double dt, double* f) const {
    const detail::ContactLanes<double> c{nx, ny, nz, overlap, normal_velocity, tx, ty, tz};
    force_lanes<double>(p, c, effective_radius, effective_mass, h[0], h[1], h[2], dt, f[0], f[1], f[2]);
  }

#if defined(__SSE2__)
  /// force_scalar() on two contacts at once, one per SSE2 lane (force_lanes<detail::Sse2>):
  /// each lane's force and history are bitwise those of force_scalar(). h0..h2: history
  /// components, advanced in place; f0..f2: the force on body i.
  void force_x2(const PairMaterial& p, __m128d nx, __m128d ny, __m128d nz, __m128d overlap, __m128d vn,
                __m128d tx, __m128d ty, __m128d tz, __m128d reff, __m128d meff, __m128d& h0, __m128d& h1,
                __m128d& h2, double dt, __m128d& f0, __m128d& f1, __m128d& f2) const {
    using detail::Sse2;
    const detail::ContactLanes<Sse2> c{{nx}, {ny}, {nz}, {overlap}, {vn}, {tx}, {ty}, {tz}};
    Sse2 a{h0}, b{h1}, d{h2}, g0, g1, g2;
    force_lanes<Sse2>(p, c, Sse2{reff}, Sse2{meff}, a, b, d, dt, g0, g1, g2);
    h0 = a.v;
    h1 = b.v;
    h2 = d.v;
    f0 = g0.v;
    f1 = g1.v;
    f2 = g2.v;
  }
#endif

 private:
  Params params_{};
};

}  // namespace proppant::dem
