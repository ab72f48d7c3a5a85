#pragma once
/// \file
/// Interpolation and spreading with a regularised delta on the MAC grid, behind
/// coupling/direct_forcing.hpp (include that header instead).
///
/// For velocity component c the unknowns sit at x = o + (i + s) h with s = 0 along axis c and
/// s = 1/2 along the others (cfd/mac_grid.hpp). A point X sees the faces j with
/// |(X - o)/h - s - j| < half_width on each axis, weight phi(.) per axis. Periodic axes wrap the
/// index; along a wall axis faces outside the box are skipped, and for the wall-normal
/// component the wall faces themselves (0 and n) are read (they hold the wall value) but never
/// written.

#include <array>
#include <cmath>

#include "proppant/cfd/mac_grid.hpp"
#include "proppant/core/types.hpp"

namespace proppant::coupling::detail {

/// One axis of a stencil: the faces a point reaches along that axis, as offsets into the
/// staggered layout ((index + 1) times the axis stride), weights and writability.
template <class Kernel>
struct StencilAxis {
  static constexpr int width = static_cast<int>(2.0 * Kernel::half_width) + 1;
  std::array<Index, width> off{};
  std::array<double, width> w{};
  std::array<bool, width> writable{};
  int count = 0;
};

/// The tensor-product stencil of one point for one component (the 1D factors of the kernel).
template <class Kernel>
struct Stencil {
  static constexpr int width = StencilAxis<Kernel>::width;
  std::array<StencilAxis<Kernel>, 3> axis{};
};

/// Axis a of the stencil of point x for a component whose unknowns sit at faces along a
/// (`normal`, offset 0) or at cell centres along a (offset 1/2).
template <class Kernel>
StencilAxis<Kernel> make_stencil_axis(const cfd::MacGrid& g, const std::array<bool, 3>& periodic, int a,
                                      bool normal, const Vec3& x) {
  constexpr int width = StencilAxis<Kernel>::width;
  const auto ua = static_cast<std::size_t>(a);
  const Index stride = a == 0 ? 1 : (a == 1 ? g.cells(0) + 3 : (g.cells(0) + 3) * (g.cells(1) + 3));
  StencilAxis<Kernel> st;
  const double h = g.spacing(a);
  const double s = normal ? 0.0 : 0.5;
  const double xi = (x[a] - g.origin()[a]) / h - s;
  const Index n = g.cells(a);
  const auto lo = static_cast<Index>(std::ceil(xi - Kernel::half_width));
  int m = 0;
  for (Index j = lo; j <= lo + width - 1; ++j) {
    const double wt = Kernel::phi(xi - static_cast<double>(j));
    if (wt <= 0.0) continue;
    Index jj = j;
    bool write = true;
    if (periodic[ua]) {
      jj = ((j % n) + n) % n;
    } else if (normal) {
      if (j < 0 || j > n) continue;
      write = j >= 1 && j <= n - 1;
    } else {
      if (j < 0 || j > n - 1) continue;
    }
    st.off[static_cast<std::size_t>(m)] = (jj + 1) * stride;
    st.w[static_cast<std::size_t>(m)] = wt;
    st.writable[static_cast<std::size_t>(m)] = write;
    ++m;
  }
  st.count = m;
  return st;
}

/// The stencil of point x for component c (kernel weights evaluated once, for reuse).
template <class Kernel>
Stencil<Kernel> make_stencil(const cfd::MacGrid& g, const std::array<bool, 3>& periodic, int c,
                             const Vec3& x) {
  Stencil<Kernel> st;
  for (int a = 0; a < 3; ++a)
    st.axis[static_cast<std::size_t>(a)] = make_stencil_axis<Kernel>(g, periodic, a, a == c, x);
  return st;
}

/// The stencils of point x for the three components at once: per axis the face-normal and the
/// cell-centred factor are evaluated once and shared (6 factors instead of 9; the same values).
template <class Kernel>
void make_stencils(const cfd::MacGrid& g, const std::array<bool, 3>& periodic, const Vec3& x,
                   Stencil<Kernel>* out) {
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    const StencilAxis<Kernel> normal = make_stencil_axis<Kernel>(g, periodic, a, true, x);
    const StencilAxis<Kernel> centred = make_stencil_axis<Kernel>(g, periodic, a, false, x);
    for (int c = 0; c < 3; ++c) out[c].axis[ua] = (a == c) ? normal : centred;
  }
}

/// The three components' stencils of one marker whose support needs neither a periodic wrap
/// nor a wall (every 1D factor has the kernel's full point count at consecutive writable
/// faces, the usual case): per axis the face-normal and the cell-centred weights and the
/// offset of their first face (168 bytes against 3 x 216 for RomaPeskinBerger3). interpolate3
/// and spread3 visit the points of each component in visit_stencil's order with its weights (the
/// same sums, bit for bit), with compile-time loop bounds.
template <class Kernel>
struct RegularStencils {
  static constexpr int points = static_cast<int>(2.0 * Kernel::half_width);  // nonzero weights per axis
  std::array<std::array<double, points>, 6> w{};  // [2 a] face-normal, [2 a + 1] cell-centred along axis a
  Index base[3] = {0, 0, 0};                      // per component, the offset of its first point
};

/// Axis a of a regular marker (RegularStencils): the weights w and the offset of the first of
/// the P consecutive faces point x reaches along a, the same values as make_stencil_axis's;
/// false when the factor is not regular (a wrap, a face outside the box or a wall face in reach,
/// fewer nonzero weights).
template <class Kernel>
bool regular_axis(const cfd::MacGrid& g, int a, bool normal, const Vec3& x, Index stride,
                  std::array<double, RegularStencils<Kernel>::points>& w, Index& off) {
  constexpr int P = RegularStencils<Kernel>::points;
  constexpr int width = StencilAxis<Kernel>::width;
  const double xi = (x[a] - g.origin()[a]) / g.spacing(a) - (normal ? 0.0 : 0.5);
  const auto lo = static_cast<Index>(std::ceil(xi - Kernel::half_width));
  double wt[width];
  for (int m = 0; m < width; ++m) wt[m] = Kernel::phi(xi - static_cast<double>(lo + m));
  int first = 0;
  while (first < width && !(wt[first] > 0.0)) ++first;
  if (first + P > width) return false;
  for (int m = 0; m < width; ++m)
    if ((m >= first && m < first + P) != (wt[m] > 0.0)) return false;
  const Index j0 = lo + first, n = g.cells(a);
  // Writable faces only: 1..n-1 for the normal component (0 and n are walls, or wrap), cells 0..n-1.
  if (j0 < (normal ? 1 : 0) || j0 + P - 1 > n - 1) return false;
  for (int m = 0; m < P; ++m) w[static_cast<std::size_t>(m)] = wt[first + m];
  off = (j0 + 1) * stride;
  return true;
}

/// The RegularStencils of point x; false (out partly written) when one of its factors is not
/// regular (then make_stencils gives the general stencils).
template <class Kernel>
bool make_regular(const cfd::MacGrid& g, const Vec3& x, Index sx, Index sxy, RegularStencils<Kernel>& out) {
  const Index stride[3] = {1, sx, sxy};
  Index off[6] = {0, 0, 0, 0, 0, 0};
  for (int a = 0; a < 3; ++a)
    for (int kind = 0; kind < 2; ++kind)
      if (!regular_axis<Kernel>(g, a, kind == 0, x, stride[a], out.w[static_cast<std::size_t>(2 * a + kind)],
                                off[2 * a + kind]))
        return false;
  for (int c = 0; c < 3; ++c) {
    Index b = 0;
    for (int a = 0; a < 3; ++a) b += off[2 * a + (a == c ? 0 : 1)];
    out.base[c] = b;
  }
  return true;
}

/// Interpolation of component c through a marker's RegularStencils (interpolate's sum).
template <class Kernel>
double interpolate3(const RegularStencils<Kernel>& st, int c, Index sx, Index sxy, const double* u) {
  constexpr int P = RegularStencils<Kernel>::points;
  const auto& wx = st.w[c == 0 ? 0 : 1];
  const auto& wy = st.w[c == 1 ? 2 : 3];
  const auto& wz = st.w[c == 2 ? 4 : 5];
  double wxy[P][P];
  for (int j = 0; j < P; ++j)
    for (int i = 0; i < P; ++i) wxy[j][i] = wx[static_cast<std::size_t>(i)] * wy[static_cast<std::size_t>(j)];
  const double* p = u + st.base[c];
  double sum = 0.0;
  for (int k = 0; k < P; ++k) {
    const double z = wz[static_cast<std::size_t>(k)];
    for (int j = 0; j < P; ++j) {
      const double* row = p + j * sx + k * sxy;
      for (int i = 0; i < P; ++i) sum += wxy[j][i] * z * row[i];
    }
  }
  return sum;
}

/// u += d * weight over component c's points through a marker's RegularStencils (spread's).
/// The weights are copied first and each row is read before it is written, so that the
/// compiler needs no run-time aliasing checks (they cost more than the 27 updates).
template <class Kernel>
void spread3(const RegularStencils<Kernel>& st, int c, Index sx, Index sxy, double d, double* u) {
  constexpr int P = RegularStencils<Kernel>::points;
  const std::array<double, P> wx = st.w[c == 0 ? 0 : 1], wy = st.w[c == 1 ? 2 : 3], wz = st.w[c == 2 ? 4 : 5];
  double wxy[P][P];
  for (int j = 0; j < P; ++j)
    for (int i = 0; i < P; ++i) wxy[j][i] = wx[static_cast<std::size_t>(i)] * wy[static_cast<std::size_t>(j)];
  double* p = u + st.base[c];
  for (int k = 0; k < P; ++k) {
    const double z = wz[static_cast<std::size_t>(k)];
    for (int j = 0; j < P; ++j) {
      double* row = p + j * sx + k * sxy;
      double v[P];
      for (int i = 0; i < P; ++i) v[i] = row[i] + d * (wxy[j][i] * z);
      for (int i = 0; i < P; ++i) row[i] = v[i];
    }
  }
}

/// Visit a stencil: f(linear index, weight, writable), x fastest; the weight is
/// w_x w_y w_z, multiplied in that order.
template <class Kernel, class F>
void visit_stencil(const Stencil<Kernel>& st, F&& f) {
  const auto &ax = st.axis[0], &ay = st.axis[1], &az = st.axis[2];
  for (int k = 0; k < az.count; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    for (int j = 0; j < ay.count; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const Index base = ay.off[uj] + az.off[uk];
      const bool wjk = ay.writable[uj] && az.writable[uk];
      for (int i = 0; i < ax.count; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        f(ax.off[ui] + base, ax.w[ui] * ay.w[uj] * az.w[uk], ax.writable[ui] && wjk);
      }
    }
  }
}

/// sum over the stencil of weight * u (interpolation), in visit_stencil's order and with its
/// weights (w_x w_y tabulated once, then times w_z: the same products).
template <class Kernel>
double interpolate(const Stencil<Kernel>& st, const double* u) {
  constexpr int W = Stencil<Kernel>::width;
  const auto &ax = st.axis[0], &ay = st.axis[1], &az = st.axis[2];
  double wxy[W][W];
  for (int j = 0; j < ay.count; ++j)
    for (int i = 0; i < ax.count; ++i)
      wxy[j][i] = ax.w[static_cast<std::size_t>(i)] * ay.w[static_cast<std::size_t>(j)];
  double sum = 0.0;
  for (int k = 0; k < az.count; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    const double wz = az.w[uk];
    for (int j = 0; j < ay.count; ++j) {
      const double* row = u + ay.off[static_cast<std::size_t>(j)] + az.off[uk];
      for (int i = 0; i < ax.count; ++i) sum += wxy[j][i] * wz * row[ax.off[static_cast<std::size_t>(i)]];
    }
  }
  return sum;
}

/// u += d * weight at the writable points of the stencil (spreading), in visit_stencil's order
/// and with its weights.
template <class Kernel>
void spread(const Stencil<Kernel>& st, double d, double* u) {
  constexpr int W = Stencil<Kernel>::width;
  const auto &ax = st.axis[0], &ay = st.axis[1], &az = st.axis[2];
  double wxy[W][W];
  bool all = true;
  for (int j = 0; j < ay.count; ++j)
    for (int i = 0; i < ax.count; ++i) {
      wxy[j][i] = ax.w[static_cast<std::size_t>(i)] * ay.w[static_cast<std::size_t>(j)];
      all = all && ax.writable[static_cast<std::size_t>(i)] && ay.writable[static_cast<std::size_t>(j)];
    }
  for (int k = 0; k < az.count; ++k) all = all && az.writable[static_cast<std::size_t>(k)];
  if (!all) {
    visit_stencil(st, [&](Index q, double wt, bool write) {
      if (write) u[q] += d * wt;
    });
    return;
  }
  for (int k = 0; k < az.count; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    const double wz = az.w[uk];
    for (int j = 0; j < ay.count; ++j) {
      double* row = u + ay.off[static_cast<std::size_t>(j)] + az.off[uk];
      for (int i = 0; i < ax.count; ++i) row[ax.off[static_cast<std::size_t>(i)]] += d * (wxy[j][i] * wz);
    }
  }
}

/// Visit the stencil of point x for component c: f(linear index, weight, writable).
template <class Kernel, class F>
void for_stencil(const cfd::MacGrid& g, const std::array<bool, 3>& periodic, int c, const Vec3& x, F&& f) {
  visit_stencil<Kernel>(make_stencil<Kernel>(g, periodic, c, x), f);
}

}  // namespace proppant::coupling::detail
