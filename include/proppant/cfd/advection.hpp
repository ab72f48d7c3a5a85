#pragma once
/// \file
/// Advection schemes of the flow engine: the compile-time policy that evaluates the explicit
/// advection term E_c = -div(u u_c) on the active faces of component c (conservative flux form
/// on the MAC grid; AB2 in time, see incompressible_flow.hpp).
///
///   CentralAdvection   midpoint-interpolated fluxes (stencils.hpp): second order, energy
///                      conserving, the default; oscillates above cell Reynolds numbers ~2-10.
///   TvdAdvection<L>    the transported u_c at each flux location is the upwind value plus a
///                      limited slope, u_f = u_U + psi(r) (u_D - u_U) / 2, r = (u_U - u_UU) /
///                      (u_D - u_U) (Sweby 1984; van Leer 1974): second order where the field is
///                      smooth, first-order upwind at extrema, so no new extrema from the
///                      advection step (no overshoot above a lid velocity); the advecting
///                      velocity is the central one, the flux the same for both neighbours
///                      (conservative). L: VanLeerLimiter (psi = (r + |r|) / (1 + |r|)) or
///                      MonotonizedCentralLimiter (psi = max(0, min(2r, (1 + r) / 2, 2))).
///                      Flux locations on a non-periodic box face and those whose far-upwind
///                      value would lie beyond the ghost layer use the central value (the
///                      boundary value there); periodic axes wrap.
///
/// Policy interface: `static std::string_view name()`, and
/// `void rate(const FaceLayout&, const VelocityField& u, int c, Field3<double>& out, int threads) const`
/// writing -div(u u_c) [m/s^2] on the active c faces (on `threads` threads, parallel_loops.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <string_view>

#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/parallel_loops.hpp"
#include "proppant/cfd/stencils.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd {

/// The advection policy concept.
template <class A>
concept AdvectionScheme = requires(const A& a, const FaceLayout& L, const VelocityField& u,
                                   Field3<double>& out) {
  { A::name() } -> std::convertible_to<std::string_view>;
  a.rate(L, u, 0, out, 1);
};

/// Conservative central advection (the default).
struct CentralAdvection {
  static constexpr std::string_view name() { return "Central"; }
  void rate(const FaceLayout& L, const VelocityField& u, int c, Field3<double>& out, int threads) const {
    if (!L.masked())
      return parallel_rows(L, c, threads,
                           [&](Index q0, Index n) { stencil::advection_row(L, u, c, q0, n, out); });
    parallel_active(L, c, threads, [&](Index q) { out[q] = -stencil::advection(L, u, c, q); });
  }
};

/// van Leer's limiter in slope form: psi(r) (u_D - u_U) from the two differences.
struct VanLeerLimiter {
  static constexpr std::string_view name() { return "VanLeer"; }
  static double slope(double du, double dd) {
    const double p = du * dd;
    return p > 0.0 ? 2.0 * p / (du + dd) : 0.0;
  }
};

/// The monotonized-central limiter (van Leer 1977) in slope form.
struct MonotonizedCentralLimiter {
  static constexpr std::string_view name() { return "MC"; }
  static double slope(double du, double dd) {
    if (du * dd <= 0.0) return 0.0;
    const double s = du > 0.0 ? 1.0 : -1.0;
    return s * std::min({2.0 * std::abs(du), 0.5 * std::abs(du + dd), 2.0 * std::abs(dd)});
  }
};

/// Limited (TVD) upwind-biased advection with limiter L.
template <class Limiter = VanLeerLimiter>
struct TvdAdvection {
  static constexpr std::string_view name() { return Limiter::name(); }

  void rate(const FaceLayout& L, const VelocityField& u, int c, Field3<double>& out, int threads) const {
    const Field3<double>& uc = u[c];
    const Index sc = L.offset(c);
    parallel_faces(L, c, false, threads, [&](Index i, Index j, Index k, Index q) {
      if (L.flag(c, q) != FaceFlag::active) return;
      const std::array<Index, 3> idx{i, j, k};
      double sum = 0.0;
      for (int ia = 0; ia < L.nlive(); ++ia) {
        const int a = L.live(ia);
        const Index sa = L.offset(a);
        double v_hi, v_lo;
        if (a == c) {
          v_hi = 0.5 * (uc[q] + uc[q + sc]);
          v_lo = 0.5 * (uc[q - sc] + uc[q]);
        } else {
          const Field3<double>& ua = u[a];
          v_hi = 0.5 * (ua[q + sa] + ua[q + sa - sc]);
          v_lo = 0.5 * (ua[q] + ua[q - sc]);
        }
        const double f_hi = v_hi * face_value(L, uc, a, a == c, idx[a], q, v_hi);
        const double f_lo = v_lo * face_value(L, uc, a, a == c, idx[a] - 1, q - sa, v_lo);
        sum += (f_hi - f_lo) / L.h(a);
      }
      out[q] = -sum;
    });
  }

 private:
  // u_c at the flux location between P (index ip along a, linear qp) and E = P + 1 along a,
  // advected at velocity v. `faces`: u_c is stored on faces along a (a == c), else at cells.
  static double face_value(const FaceLayout& L, const Field3<double>& f, int a, bool faces, Index ip,
                           Index qp, double v) {
    const Index s = L.stride(a);
    const Index n = L.n(a);
    if (L.periodic(a)) {
      const Index row = qp - ip * s;
      auto at = [&](Index m) { return f[row + (((m % n) + n) % n) * s]; };
      const double P = at(ip), E = at(ip + 1);
      return v >= 0.0 ? P + 0.5 * Limiter::slope(P - at(ip - 1), E - P)
                      : E + 0.5 * Limiter::slope(E - at(ip + 2), P - E);
    }
    const Index last = faces ? n : n - 1;  // the physical index range [0, last]; ghosts -1, last + 1
    const double P = f[qp], E = f[qp + s];
    if (ip < 0 || ip + 1 > last) return 0.5 * (P + E);  // on the box face: the boundary value
    if (v >= 0.0) {
      if (ip - 1 < -1) return 0.5 * (P + E);
      return P + 0.5 * Limiter::slope(P - f[qp - s], E - P);
    }
    if (ip + 2 > last + 1) return 0.5 * (P + E);
    return E + 0.5 * Limiter::slope(E - f[qp + 2 * s], P - E);
  }
};

}  // namespace proppant::cfd
