#pragma once
/// \file
/// Near-tip asymptotes of a moving hydraulic fracture: the width w(s) at distance s behind a front
/// moving at velocity V, its inversion (the distance s from a known width, the core of ILSA), and
/// the cell integrals of w used as tip-cell widths.
///
/// Notation (PyFrac/properties.py): E' = E/(1-nu^2), K' = (32/pi)^(1/2) K_Ic, mu' = 12 mu, C' = 2 C_L,
/// power law tau = k gamma^n: M' = 2^(n+1) (2n+1)^n / n^n k.
///  * K (toughness):   w = (K'/E') s^(1/2)                       (= (5.5) with K_I = K_Ic)
///  * M (viscosity):   w = B_m (M' V^n / E')^(1/(2+n)) s^(2/(2+n)),
///                     B_m = (2 (2+n)^2 / n tan(pi n / (2+n)))^(1/(2+n)); n = 1: B_m = (18 sqrt 3)^(1/3)
///                     (Desroches et al. 1994; Adachi & Detournay 2002 for n != 1)
///  * U1 (universal M-K-Mtilde, Newtonian; Dontsov & Peirce, JFM 781:R1 2015, its ILSA use CMAME
///    2017): with Kh = K' s^(1/2)/(E' w), Ch = 2 C' s^(1/2)/(V^(1/2) w), sh = mu' V s^2/(E' w^3) and
///      f(K, C, c) = [1 - K^3 - 3C(1-K^2)/2 + 3C^2(1-K) - 3C^3 ln((C+1)/(C+K))] / (3c)   (0 for K >= 1),
///    delta = c0 (1 + b Ch) f(Kh, b Ch, c0) and sh = f(Kh, Ch C2(delta)/C1(delta), C1(delta)), where
///    c0 = beta_m^3/3, b = 3 beta_mt^4/(4 beta_m^3), beta_m = 2^(1/3) 3^(5/6), beta_mt =
///    4/(15^(1/4)(sqrt2-1)^(1/4)), C1 = 4(1-2d) tan(pi d)/(d(1-d)), C2 = 16(1-3d) tan(3 pi d/2)/(3d(2-3d)).
///    Its tip-volume profile is w(d)(s/d)^((1+delta)/2) (the same paper's delta-correction).
///  * PL (power-law M-K, no leak-off term; Dontsov & Kresse 2017 interpolation as described in the
///    design note): w~ = E' w/(K' s^(1/2)) = (1 + (B_m^(2+n) x^(2-n))^(1/(1+theta)))^((1+theta)/(2+n)),
///    x = (s/l)^(1/2), l = (K'^(n+2)/(M' V^n E'^(n+1)))^(2/(2-n)), theta = 0.0452n^2 - 0.178n + 0.1753;
///    it tends to K for x -> 0 and to M for x -> infinity. Volumes use the secant exponent of w
///    between d/2 and d.
/// The large-C limit of f is evaluated by its series (1-K^4)/(4cC) - (1-K^5)/(5cC^2) (the closed
/// form cancels catastrophically); C1 -> 4 pi as delta -> 0 and C2 -> 32/pi as delta -> 1/3.
/// Units: SI (m, m/s, Pa, Pa s^n, m/s^(1/2)).

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "proppant/core/types.hpp"
#include "proppant/fracture/detail/brent.hpp"
#include "proppant/fracture/front.hpp"

namespace proppant::fracture {

/// Which near-tip solution relates width, distance and velocity.
enum class TipAsymptote {
  toughness,  ///< K: w = (K'/E') s^(1/2)
  viscosity,  ///< M: w = B_m (M' V^n/E')^(1/(2+n)) s^(2/(2+n))
  universal,  ///< U1: Dontsov & Peirce M-K-Mtilde (Newtonian)
  power_law,  ///< PL: power-law M-K interpolation (no leak-off)
};

/// The material and fluid constants of the tip solution (scaled as in the file comment).
struct TipRegime {
  double Ep = 0;  ///< E' [Pa]
  double Kp = 0;  ///< K' [Pa m^(1/2)]
  double Mp = 0;  ///< mu' = 12 mu (n = 1) or M' [Pa s^n]
  double Cp = 0;  ///< C' = 2 C_L [m/s^(1/2)]
  double n = 1;   ///< flow index [-]
};

namespace detail {
inline constexpr double beta_m = 3.1473451902649443;  // 2^(1/3) 3^(5/6)
inline constexpr double beta_mt = 2.53355944082657;   // 4 / (15^(1/4) (sqrt2 - 1)^(1/4))
inline constexpr double c0 = beta_m * beta_m * beta_m / 3.0;
inline constexpr double b_mt = 3.0 * beta_mt * beta_mt * beta_mt * beta_mt / (4.0 * beta_m * beta_m * beta_m);

inline double bm(double n) {
  return std::pow(2.0 * (2.0 + n) * (2.0 + n) / n * std::tan(pi * n / (2.0 + n)), 1.0 / (2.0 + n));
}

inline double f_universal(double K, double C, double c) {
  if (K >= 1.0) return 0.0;
  if (C > 100.0) return ((1.0 - std::pow(K, 4)) / (4.0 * C) - (1.0 - std::pow(K, 5)) / (5.0 * C * C)) / c;
  if (C == 0.0) return (1.0 - K * K * K) / (3.0 * c);
  return (1.0 - K * K * K - 1.5 * C * (1.0 - K * K) + 3.0 * C * C * (1.0 - K) -
          3.0 * C * C * C * std::log((C + 1.0) / (C + K))) /
         (3.0 * c);
}
inline double C1(double d) {
  if (d <= 1e-9) return 4.0 * pi;
  return 4.0 * (1.0 - 2.0 * d) * std::tan(pi * d) / (d * (1.0 - d));
}
inline double C2(double d) {
  if (std::abs(d - 1.0 / 3.0) < 1e-7) return 32.0 / pi;
  if (d <= 1e-9) return 8.0 * pi;  // 16 (3 pi / 2) / (3 * 2)
  return 16.0 * (1.0 - 3.0 * d) * std::tan(1.5 * pi * d) / (3.0 * d * (2.0 - 3.0 * d));
}
/// delta of the U1 correction for a given (Kh, Ch).
inline double delta_u1(double Kh, double Ch) {
  return std::clamp(c0 * (1.0 + b_mt * Ch) * f_universal(Kh, b_mt * Ch, c0), 0.0, 1.0 / 3.0);
}
/// U1 residual sh - f(...) as a function of (w, s, V).
inline double residual_u1(const TipRegime& r, double w, double s, double V) {
  const double Kh = r.Kp * std::sqrt(s) / (r.Ep * w);
  const double Ch = V > 0 ? 2.0 * r.Cp * std::sqrt(s) / (std::sqrt(V) * w) : 0.0;
  const double sh = r.Mp * V * s * s / (r.Ep * w * w * w);
  const double d = delta_u1(Kh, Ch);
  return sh - f_universal(Kh, Ch * C2(d) / C1(d), C1(d));
}
}  // namespace detail

/// Asymptotic width at distance s >= 0 behind a front moving at V >= 0 (NaN if no root).
inline double tip_width(TipAsymptote a, const TipRegime& r, double s, double V) {
  if (s <= 0.0) return 0.0;
  const double wk = r.Kp / r.Ep * std::sqrt(s);
  switch (a) {
    case TipAsymptote::toughness: return wk;
    case TipAsymptote::viscosity:
      return detail::bm(r.n) * std::pow(r.Mp * std::pow(V, r.n) / r.Ep, 1.0 / (2.0 + r.n)) *
             std::pow(s, 2.0 / (2.0 + r.n));
    case TipAsymptote::power_law: {
      const double Bm = detail::bm(r.n);
      if (r.Kp <= 0.0 || V <= 0.0)
        return V <= 0.0 ? wk
                        : Bm * std::pow(r.Mp * std::pow(V, r.n) / r.Ep, 1.0 / (2.0 + r.n)) *
                              std::pow(s, 2.0 / (2.0 + r.n));
      const double theta = 0.0452 * r.n * r.n - 0.178 * r.n + 0.1753;
      const double ell = std::pow(
          std::pow(r.Kp, r.n + 2) / (r.Mp * std::pow(V, r.n) * std::pow(r.Ep, r.n + 1)), 2.0 / (2.0 - r.n));
      const double x = std::sqrt(s / ell);
      const double wt =
          std::pow(1.0 + std::pow(std::pow(Bm, 2 + r.n) * std::pow(x, 2 - r.n), 1.0 / (1 + theta)),
                   (1 + theta) / (2 + r.n));
      return wk * wt;
    }
    case TipAsymptote::universal: {
      if (r.Mp <= 0.0 || V <= 0.0) return wk;
      const double wm = detail::beta_m * std::cbrt(V * r.Mp / r.Ep) * std::pow(s, 2.0 / 3.0);
      const double wmt =
          detail::beta_mt * std::pow(2.0 * r.Cp * std::sqrt(V) * r.Mp / r.Ep, 0.25) * std::pow(s, 0.625);
      // At w = w_k the residual is sh > 0 (Kh = 1); below 1e-6 (w_m + w_mt) toughness plays no role.
      double lo = std::max(wk, 1e-6 * (wm + wmt)), hi = 2.0 * (wk + wm + wmt);
      auto g = [&](double w) { return detail::residual_u1(r, w, s, V); };
      for (int k = 0; k < 60 && g(hi) > 0.0; ++k) hi *= 2.0;
      const detail::BrentResult res = detail::brent(g, lo, hi, 1e-12);
      return res.ok ? res.root : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// The profile integrals (front.hpp) of the asymptotic width for a cell whose front moves at V.
/// `stagnant_Kp` > 0 replaces the asymptote by the toughness profile with that K' (a front that does
/// not move, with the stress intensity of its ribbon cell).
inline ProfileIntegrals tip_volume_integrals(TipAsymptote a, const TipRegime& r, double V,
                                             double stagnant_Kp = 0) {
  if (stagnant_Kp > 0.0 || a == TipAsymptote::toughness || V <= 0.0) {
    const double k = (stagnant_Kp > 0.0 ? stagnant_Kp : r.Kp) / r.Ep;
    return {[k](double d, double m) { return m * k * (4.0 / 15.0) * std::pow(d, 2.5); },
            [k](double d) { return k * (2.0 / 3.0) * std::pow(d, 1.5); }};
  }
  if (a == TipAsymptote::viscosity) {
    const double q = 2.0 / (2.0 + r.n);
    const double W = detail::bm(r.n) * std::pow(r.Mp * std::pow(V, r.n) / r.Ep, 1.0 / (2.0 + r.n));
    return {[W, q](double d, double m) { return m * W * std::pow(d, q + 2) / ((q + 1) * (q + 2)); },
            [W, q](double d) { return W * std::pow(d, q + 1) / (q + 1); }};
  }
  // Power-law profile w(d) (s/d)^lambda fitted at distance d: T = m w d^2 / ((lambda+1)(lambda+2)).
  auto exponent = [a, r, V](double d, double w) {
    if (a == TipAsymptote::universal) {
      const double Kh = r.Kp * std::sqrt(d) / (r.Ep * w);
      const double Ch = 2.0 * r.Cp * std::sqrt(d) / (std::sqrt(V) * w);
      return 0.5 * (1.0 + detail::delta_u1(Kh, Ch));
    }
    const double wh = tip_width(a, r, 0.5 * d, V);
    return std::log(w / wh) / std::log(2.0);
  };
  return {[a, r, V, exponent](double d, double m) {
            const double w = tip_width(a, r, d, V), lam = exponent(d, w);
            return m * w * d * d / ((lam + 1) * (lam + 2));
          },
          [a, r, V, exponent](double d) {
            const double w = tip_width(a, r, d, V), lam = exponent(d, w);
            return w * d / (lam + 1);
          }};
}

/// Result of inverting the asymptote at a ribbon cell.
struct TipInversion {
  double distance = 0;    ///< s at the end of the step [m] (>= the old distance)
  bool stagnant = false;  ///< K_I below K_Ic: the front does not move here
  bool ok = true;         ///< false if no root was found
};

/// Distance s from the front of a ribbon cell with width w, given its distance s_old at the start
/// of a step of length dt (V = (s - s_old)/dt). The front never recedes: s >= s_old.
inline TipInversion invert_tip_asymptote(TipAsymptote a, const TipRegime& r, double w, double s_old,
                                         double dt, double s_max) {
  TipInversion out;
  out.distance = s_old;
  if (!(w > 0.0)) {
    out.stagnant = true;
    return out;
  }
  if (r.Kp > 0.0 && r.Kp * std::sqrt(s_old) / (r.Ep * w) > 1.0) {  // K_I < K_Ic
    out.stagnant = true;
    return out;
  }
  if (a == TipAsymptote::toughness || (r.Mp <= 0.0 && a != TipAsymptote::viscosity)) {
    out.distance = std::max(s_old, std::pow(r.Ep * w / r.Kp, 2));
    return out;
  }
  std::function<double(double)> g;
  if (a == TipAsymptote::universal) {
    g = [&](double s) { return detail::residual_u1(r, w, s, (s - s_old) / dt); };
  } else {
    g = [&](double s) { return tip_width(a, r, s, (s - s_old) / dt) - w; };
  }
  double lo = s_old * (1.0 + 1e-12) + 1e-300, hi = std::max(s_max, 2.0 * s_old);
  double glo = g(lo);
  if (!(glo < 0.0)) {  // already at the root (no growth)
    out.distance = s_old;
    return out;
  }
  for (int k = 0; k < 60 && !(g(hi) > 0.0); ++k) hi *= 2.0;
  const detail::BrentResult res = detail::brent(g, lo, hi, 1e-12);
  if (!res.ok) {
    out.ok = false;
    return out;
  }
  out.distance = std::max(s_old, res.root);
  return out;
}

}  // namespace proppant::fracture
