#pragma once
/// \file
/// The "operations" of the flow engine: second-order conservative central differences on the
/// staggered grid (Harlow & Welch 1965), each a pure function of a component c and a linear
/// face (or cell) index q, reading neighbours through the layout's stencil offsets (zero along
/// trivial axes). Ghosts must be filled (ghosts.hpp) before a stencil reads them.
///
///   divergence         (div u) at cell q
///   masked_laplacian   L x at cell q with no flux through faces fixed by walls or solids
///   advection          div(u u_c) at c-face q, midpoint-interpolated fluxes
///   diffusion          div(eta grad u_c) at c-face q: eta constant, or eta at cell centres
///                      (normal fluxes) and on edges (tangential fluxes)
///   transposed_stress  div(eta grad u^T)_c at c-face q (zero for constant eta and div u = 0)
///
/// A face inside a solid (FaceFlag::solid_in) holds the solid's velocity w (0 for a fixed solid)
/// and enters tangential fluxes as the mirror 2 w - x (the wall half-way between the faces,
/// moving with w). Edge fields: family 3 - a - c holds the edges spanned by
/// axes a and c (see viscosity_field.hpp). Units: those of the fields over m or m^2.

#include <array>

#include "proppant/cfd/face_layout.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd::stencil {

/// div u at cell q [1/s].
inline double divergence(const FaceLayout& L, const VelocityField& u, Index q) {
  double d = 0.0;
  for (int a = 0; a < 3; ++a) d += (u[a][q + L.offset(a)] - u[a][q]) / L.h(a);
  return d;
}

/// Masked Laplacian of a cell field at cell q (no flux through faces fixed by walls or solids).
inline double masked_laplacian(const FaceLayout& L, const Field3<double>& x, Index q) {
  double s = 0.0;
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.offset(a);
    const double ih2 = 1.0 / (L.h(a) * L.h(a));
    const auto fhi = L.flag(a, q + sa), flo = L.flag(a, q);
    if (fhi == FaceFlag::active || fhi == FaceFlag::outflow) s += (x[q + sa] - x[q]) * ih2;
    if (flo == FaceFlag::active || flo == FaceFlag::outflow) s -= (x[q] - x[q - sa]) * ih2;
  }
  return s;
}

/// Conservative central advection div(u u_c) at c-face q.
inline double advection(const FaceLayout& L, const VelocityField& u, int c, Index q) {
  const Field3<double>& uc = u[c];
  const Index sc = L.offset(c);
  double sum = 0.0;
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.offset(a);
    if (a == c) {
      const double hi = 0.5 * (uc[q] + uc[q + sc]);
      const double lo = 0.5 * (uc[q - sc] + uc[q]);
      sum += (hi * hi - lo * lo) / L.h(c);
    } else {
      const Field3<double>& ua = u[a];
      const double ua_hi = 0.5 * (ua[q + sa] + ua[q + sa - sc]);
      const double ua_lo = 0.5 * (ua[q] + ua[q - sc]);
      const double uc_hi = 0.5 * (uc[q] + uc[q + sa]);
      const double uc_lo = 0.5 * (uc[q - sa] + uc[q]);
      sum += (ua_hi * uc_hi - ua_lo * uc_lo) / L.h(a);
    }
  }
  return sum;
}

/// Row kernel of `advection` for an unmasked layout: out[q] = -div(u u_c) on the c faces
/// q0 .. q0 + n - 1 of one x row, with the arithmetic of `advection` (same bits), axis by axis
/// so that each pass is a plain vectorisable loop.
inline void advection_row(const FaceLayout& L, const VelocityField& u, int c, Index q0, Index n,
                          Field3<double>& out) {
  const double* __restrict uc = u[c].data() + q0;
  double* __restrict o = out.data() + q0;
  const Index sc = L.offset(c);
  for (Index i = 0; i < n; ++i) o[i] = 0.0;
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.offset(a);
    const double h = L.h(a);
    if (a == c) {
      for (Index i = 0; i < n; ++i) {
        const double hi = 0.5 * (uc[i] + uc[i + sc]);
        const double lo = 0.5 * (uc[i - sc] + uc[i]);
        o[i] += (hi * hi - lo * lo) / h;
      }
    } else {
      const double* __restrict ua = u[a].data() + q0;
      for (Index i = 0; i < n; ++i) {
        const double ua_hi = 0.5 * (ua[i + sa] + ua[i + sa - sc]);
        const double ua_lo = 0.5 * (ua[i] + ua[i - sc]);
        const double uc_hi = 0.5 * (uc[i] + uc[i + sa]);
        const double uc_lo = 0.5 * (uc[i - sa] + uc[i]);
        o[i] += (ua_hi * uc_hi - ua_lo * uc_lo) / h;
      }
    }
  }
  for (Index i = 0; i < n; ++i) o[i] = -o[i];
}

/// Row kernel of the constant-viscosity `diffusion` without the factor eta, unmasked layout:
/// out[q] = sum_a (x[q + s_a] - 2 x[q] + x[q - s_a]) / h_a^2 on q0 .. q0 + n - 1 (the sum of
/// `diffusion`, same bits: diffusion = eta * out[q]).
inline void laplacian_row(const FaceLayout& L, const Field3<double>& x, Index q0, Index n, double* out) {
  const double* __restrict xr = x.data() + q0;
  double* __restrict o = out;
  for (Index i = 0; i < n; ++i) o[i] = 0.0;
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.offset(a);
    const double ih2 = L.ih2(a);
    for (Index i = 0; i < n; ++i) o[i] += (xr[i + sa] - 2.0 * xr[i] + xr[i - sa]) * ih2;
  }
}

/// Neighbour value for tangential fluxes: a face inside a solid (holding the solid velocity w)
/// gives the mirror 2 w - x[q] of the centre value.
inline double neighbour(const FaceLayout& L, int c, const Field3<double>& x, Index qn, Index q) {
  return L.masked() && L.flag(c, qn) == FaceFlag::solid_in ? 2.0 * x[qn] - x[q] : x[qn];
}

/// Value of u_c at face q for a difference with face q_other (mirror if q is inside a solid).
inline double pair_value(const FaceLayout& L, const Field3<double>& uc, int c, Index q, Index q_other) {
  return L.masked() && L.flag(c, q) == FaceFlag::solid_in ? 2.0 * uc[q] - uc[q_other] : uc[q];
}

/// eta div(grad x) at c-face q for a constant viscosity eta.
inline double diffusion(const FaceLayout& L, double eta, int c, const Field3<double>& x, Index q) {
  double sum = 0.0;
  const double xq = x[q];
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.offset(a);
    double xp, xm;
    if (a == c) {
      xp = x[q + sa];
      xm = x[q - sa];
    } else {
      xp = neighbour(L, c, x, q + sa, q);
      xm = neighbour(L, c, x, q - sa, q);
    }
    sum += (xp - 2.0 * xq + xm) * L.ih2(a);
  }
  return eta * sum;
}

/// div(eta grad x) at c-face q, eta at cell centres (eta_cell) and on the edge families (eta_edge).
inline double diffusion(const FaceLayout& L, const Field3<double>& eta_cell,
                        const std::array<Field3<double>, 3>& eta_edge, int c, const Field3<double>& x,
                        Index q) {
  double sum = 0.0;
  const double xq = x[q];
  const Index sc = L.offset(c);
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.offset(a);
    const double h = L.h(a);
    double eh, el, xp, xm;
    if (a == c) {
      eh = eta_cell[q];
      el = eta_cell[q - sc];
      xp = x[q + sa];
      xm = x[q - sa];
    } else {
      const Field3<double>& ee = eta_edge[3 - a - c];
      eh = ee[q + sa];
      el = ee[q];
      xp = neighbour(L, c, x, q + sa, q);
      xm = neighbour(L, c, x, q - sa, q);
    }
    sum += (eh * (xp - xq) - el * (xq - xm)) / (h * h);
  }
  return sum;
}

/// Coefficient of x[q] in diffusion(L, eta, c, x, q) (ghost mirrors left out).
inline double diffusion_diagonal(const FaceLayout& L, double eta, int c, Index q) {
  double sum = 0.0;
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.offset(a);
    double k = -2.0;
    if (a != c && L.masked()) {
      if (L.flag(c, q + sa) == FaceFlag::solid_in) k -= 1.0;
      if (L.flag(c, q - sa) == FaceFlag::solid_in) k -= 1.0;
    }
    sum += k * L.ih2(a);
  }
  return eta * sum;
}

/// Coefficient of x[q] in diffusion(L, eta_cell, eta_edge, c, x, q) (ghost mirrors left out).
inline double diffusion_diagonal(const FaceLayout& L, const Field3<double>& eta_cell,
                                 const std::array<Field3<double>, 3>& eta_edge, int c, Index q) {
  double sum = 0.0;
  const Index sc = L.offset(c);
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.offset(a);
    double eh, el;
    if (a == c) {
      eh = eta_cell[q];
      el = eta_cell[q - sc];
    } else {
      const Field3<double>& ee = eta_edge[3 - a - c];
      eh = ee[q + sa];
      el = ee[q];
      if (L.masked() && L.flag(c, q + sa) == FaceFlag::solid_in) eh *= 2.0;
      if (L.masked() && L.flag(c, q - sa) == FaceFlag::solid_in) el *= 2.0;
    }
    sum -= (eh + el) * L.ih2(a);
  }
  return sum;
}

/// div(eta grad u^T)_c at c-face q (variable viscosity).
inline double transposed_stress(const FaceLayout& L, const Field3<double>& eta_cell,
                                const std::array<Field3<double>, 3>& eta_edge, const VelocityField& u, int c,
                                Index q) {
  const Index sc = L.offset(c);
  const double hc = L.h(c);
  double sum = 0.0;
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.offset(a);
    const Field3<double>& ua = u[a];
    if (a == c) {
      sum += (eta_cell[q] * (ua[q + sc] - ua[q]) - eta_cell[q - sc] * (ua[q] - ua[q - sc])) / (hc * hc);
    } else {
      const Field3<double>& ee = eta_edge[3 - a - c];
      const double g_hi = (ua[q + sa] - ua[q + sa - sc]) / hc;
      const double g_lo = (ua[q] - ua[q - sc]) / hc;
      sum += (ee[q + sa] * g_hi - ee[q] * g_lo) / L.h(a);
    }
  }
  return sum;
}

}  // namespace proppant::cfd::stencil
