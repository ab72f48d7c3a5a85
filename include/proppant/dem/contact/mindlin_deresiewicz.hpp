#pragma once
/// \file
/// Hertz normal force with the Mindlin-Deresiewicz tangential law: the second tangential
/// policy next to HertzMindlin's linear history spring (issue 10, DEM item 5).
///
/// Normal force and damping as HertzMindlin (k_n = 4/3 E* a, a = sqrt(R* delta),
/// gamma = -2 sqrt(5/6) beta sqrt(S m*)). Tangential force: incremental, with the stiffness of
/// Mindlin & Deresiewicz (1953) in the loading / unloading / reloading form of Thornton (1991,
/// J. Phys. D 24:1942; also Thornton, Cummins & Cleary 2011, Powder Technol. 210:189):
///   dF_t = -8 G* a theta du + mu dN (1 - theta) d,    du = v_t dt (slip increment),
///   theta = 1                                          if 8 G* a |du| < mu dN (no new slip),
///   loading (virgin curve): theta^3 = 1 - (|T| + mu dN) / (mu N),
///   unloading / reloading:  theta^3 = 1 - (|T - T_r| + 2 mu dN) / (2 mu N)   (Masing),
/// with T the tangential force along its own direction, T_r the force at the last reversal of
/// the slip (moved by mu dN away from T each step: Thornton's T* += mu dN, T** -= mu dN),
/// d = -du/|du|, N = |F_n| and dN = S_n (-v_n dt) the elastic normal-force increment of the
/// step (S_n = 2 E* a); the term mu dN (1 - theta) keeps T at mu N while N changes in a sliding
/// contact. At constant N a monotonic slip u gives the closed-form MD curve
/// T = mu N (1 - (1 - u/u*)^(3/2)), u* = 3 mu N / (16 G* a), and a reversal at (u_r, T_r) the
/// Masing curve T = T_r - 2 mu N (1 - (1 - (u_r - u)/(2 u*))^(3/2))
/// (tests/dem/mindlin_deresiewicz.test.cpp).
/// Simplifications (docs/dem.md): one reversal point is remembered (the last; a branch
/// rejoins the virgin curve where it meets it on the opposite side, as Masing's rule gives for
/// a symmetric cycle; earlier reversal points are not kept); in 3D, T and T_r are measured
/// along the current direction of F_t (exact for collinear slip, as in the Chung & Ooi
/// impacts); gross slip (the spring reaching the cap) erases the reversal memory. The
/// tangential damper -gamma_t v_t (S_t = 8 G* a) is added as in HertzMindlin, but |F_t| <=
/// mu |F_n| always (the MD spring nears the cap only asymptotically, so a damper added below
/// it would exceed the cap): CoulombLimit::liggghts caps the spring alone when it exceeds the
/// cap (no damper then), else spring plus damper; lammps_criterion caps spring plus damper.
///
/// History layout (the engine's per-contact Vec3): the tangential spring force F_t in the
/// contact plane plus T_r along the normal, h = F_t + T_r n, where T_r is measured along F_t's
/// direction (0 = on the virgin curve). The engine reverses the history of a pair whose order
/// flips; n flips with it, so T_r = h.n is unchanged, and clears it when the contact ends.
/// The law has no force_lanes, so the engine calls it one contact at a time; HertzMindlin's
/// SSE2 path is not touched. Units: SI.

#include <algorithm>
#include <cmath>
#include <string_view>

#include "proppant/core/types.hpp"
#include "proppant/dem/contact/contact_law.hpp"
#include "proppant/dem/material.hpp"

namespace proppant::dem {

struct HertzMindlinDeresiewicz {
  using Params = HertzParams;

  HertzMindlinDeresiewicz() = default;
  explicit HertzMindlinDeresiewicz(Params p) : params_(p) {}

  static constexpr std::string_view name() { return "HertzMindlinDeresiewicz"; }
  const Params& params() const { return params_; }

  /// |T_r| below this fraction of max(|F_t|, mu N) counts as "on the virgin curve": the
  /// re-projection of F_t onto a rotating contact plane leaks O(|F_t| |dn|) into h.n.
  static constexpr double memory_floor = 1e-4;

  Vec3 force(const PairMaterial& p, const ContactKinematics& k, Vec3& history, double dt) const {
    const Vec3& n = k.normal;
    const double a = std::sqrt(k.effective_radius * k.overlap);
    const double sn = 2.0 * p.effective_youngs_modulus * a;
    const double st = 8.0 * p.effective_shear_modulus * a;
    const double kn = (2.0 / 3.0) * sn;
    double gn = 0, gt = 0;
    if (p.restitution_beta != 0.0) {
      gn =
          (-1.8257418583505538 * p.restitution_beta) * std::sqrt(sn * k.effective_mass);  // -2 sqrt(5/6) beta
      gt = gn * p.sqrt_tangential_to_normal_stiffness;
    }
    double fn = kn * k.overlap - gn * k.normal_velocity;
    if (params_.normal_force == NormalForce::clamp_at_zero) fn = std::max(fn, 0.0);
    const double limit = p.friction * std::abs(fn);

    // unpack: spring force in the current plane, reversal point along its direction
    double tr = history.dot(n);
    Vec3 f = history - tr * n;
    double t = f.norm();
    if (std::abs(tr) <= memory_floor * std::max(t, limit)) tr = 0;

    const Vec3 du = k.tangential_velocity * dt;
    const double du_norm = du.norm();
    if (du_norm > 0 && limit > 0) {
      const Vec3 d = -du / du_norm;                                    // direction of the force increment
      const Vec3 e = t > 0 ? Vec3(f / t) : d;                          // T's own direction (T >= 0 along e)
      const bool outward = d.dot(e) >= 0;                              // |T| grows along e
      const double mdn = p.friction * sn * (-k.normal_velocity) * dt;  // mu dN, elastic dN of the step
      // branch state: virgin loading (tr == 0) or a branch from the reversal point tr
      if (tr == 0) {
        if (!outward) tr = t;  // reversal on the virgin curve
      } else {
        // moving away from T_r means moving along +e when T > T_r, along -e when T < T_r
        if ((t > tr) != outward) tr = t;            // a new reversal
        if (tr < 0 && outward && t >= -tr) tr = 0;  // met the virgin curve (Masing)
      }
      // Thornton: T* += mu dN, T** -= mu dN: the reversal point, which lies behind the motion,
      // moves away with the slip limit (and not past the current force when N falls)
      if (tr != 0) tr = outward ? std::min(t, tr - mdn) : std::max(t, tr + mdn);
      double theta = 1.0;
      if (st * du_norm >= mdn) {  // |dT| < mu dN: no new slip, theta = 1 (Thornton 1991)
        const double arg = tr == 0 ? (t + mdn) / limit : (std::abs(t - tr) + 2.0 * mdn) / (2.0 * limit);
        theta = std::cbrt(std::max(0.0, 1.0 - arg));
      }
      const Vec3 f_new = f - (st * theta) * du + (mdn * (1.0 - theta)) * d;
      if (t > 0 && f_new.dot(e) < 0) tr = -tr;  // T passed through zero: T_r along the new direction
      f = f_new;
    }
    // Coulomb limit: |F_t| <= mu |F_n| always (the MD spring approaches the cap only
    // asymptotically, so a damper added below it would exceed it): liggghts caps the spring
    // alone when it exceeds the cap (then no damper), else spring plus damper; lammps_criterion
    // caps spring plus damper.
    Vec3 out = f - gt * k.tangential_velocity;
    const bool spring_over = f.squaredNorm() > limit * limit;
    const Vec3& capped = params_.coulomb_limit == CoulombLimit::liggghts && spring_over ? f : out;
    const double c2 = capped.squaredNorm();
    if (c2 > limit * limit) {
      out = capped * (limit / std::sqrt(c2));
      if (spring_over) tr = 0;   // gross slip erases the reversal memory
      if (spring_over) f = out;  // else the spring is kept and only the damper was cut
    }
    history = f + tr * n;
    return fn * n + out;
  }

 private:
  Params params_{};
};

}  // namespace proppant::dem
