#pragma once
/// \file
/// Internal: Brent's derivative-free root finder (Brent 1973, ch. 4: inverse quadratic
/// interpolation, secant and bisection, always keeping a sign-changing bracket), used by the tip
/// asymptote inversions and tip-volume integrals. Include "proppant/fracture/tip_asymptote.hpp".

#include <cmath>
#include <limits>
#include <utility>

namespace proppant::fracture::detail {

/// Outcome of brent(): ok is false when f(a) and f(b) do not differ in sign or f is not finite.
struct BrentResult {
  double root = std::numeric_limits<double>::quiet_NaN();
  bool ok = false;
  int evaluations = 0;
};

/// Root of f on [a, b] (f(a) f(b) <= 0) to |dx| <= rel_tol |x| + abs_tol.
template <class F>
BrentResult brent(const F& f, double a, double b, double rel_tol = 1e-12, double abs_tol = 0.0,
                  int max_evaluations = 200) {
  BrentResult out;
  double fa = f(a), fb = f(b);
  out.evaluations = 2;
  if (!std::isfinite(fa) || !std::isfinite(fb)) return out;
  if (fa == 0.0) return {a, true, out.evaluations};
  if (fb == 0.0) return {b, true, out.evaluations};
  if ((fa > 0.0) == (fb > 0.0)) return out;
  double c = a, fc = fa, d = b - a, e = d;
  while (out.evaluations < max_evaluations) {
    if ((fb > 0.0) == (fc > 0.0)) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol =
        2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * (rel_tol * std::abs(b) + abs_tol);
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0) return {b, true, out.evaluations};
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) {  // secant
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) {
        q = -q;
      } else {
        p = -p;
      }
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
    ++out.evaluations;
    if (!std::isfinite(fb)) return out;
  }
  out.root = b;
  return out;
}

}  // namespace proppant::fracture::detail
