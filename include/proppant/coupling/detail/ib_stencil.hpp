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

/// The tensor-product stencil of one point for one component: per axis the indices, weights
/// and writability of the faces it reaches (the 1D factors of the kernel).
template <class Kernel>
struct Stencil {
  static constexpr int width = static_cast<int>(2.0 * Kernel::half_width) + 1;
  std::array<std::array<Index, width>, 3> idx{};
  std::array<std::array<double, width>, 3> w{};
  std::array<std::array<bool, width>, 3> writable{};
  std::array<int, 3> count{};
};

/// The stencil of point x for component c (kernel weights evaluated once, for reuse).
template <class Kernel>
Stencil<Kernel> make_stencil(const cfd::MacGrid& g, const std::array<bool, 3>& periodic, int c,
                             const Vec3& x) {
  constexpr int width = Stencil<Kernel>::width;
  Stencil<Kernel> st;
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    const double h = g.spacing(a);
    const double s = (a == c) ? 0.0 : 0.5;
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
      } else if (a == c) {
        if (j < 0 || j > n) continue;
        write = j >= 1 && j <= n - 1;
      } else {
        if (j < 0 || j > n - 1) continue;
      }
      st.idx[ua][static_cast<std::size_t>(m)] = jj;
      st.w[ua][static_cast<std::size_t>(m)] = wt;
      st.writable[ua][static_cast<std::size_t>(m)] = write;
      ++m;
    }
    st.count[ua] = m;
  }
  return st;
}

/// Visit a stencil: f(linear index, weight, writable), x fastest.
template <class Kernel, class F>
void visit_stencil(const cfd::MacGrid& g, const Stencil<Kernel>& st, F&& f) {
  const Index sx = g.cells(0) + 3, sxy = sx * (g.cells(1) + 3);
  for (int k = 0; k < st.count[2]; ++k)
    for (int j = 0; j < st.count[1]; ++j)
      for (int i = 0; i < st.count[0]; ++i) {
        const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j),
                   uk = static_cast<std::size_t>(k);
        const Index q = (st.idx[0][ui] + 1) + sx * (st.idx[1][uj] + 1) + sxy * (st.idx[2][uk] + 1);
        f(q, st.w[0][ui] * st.w[1][uj] * st.w[2][uk],
          st.writable[0][ui] && st.writable[1][uj] && st.writable[2][uk]);
      }
}

/// Visit the stencil of point x for component c: f(linear index, weight, writable).
template <class Kernel, class F>
void for_stencil(const cfd::MacGrid& g, const std::array<bool, 3>& periodic, int c, const Vec3& x, F&& f) {
  visit_stencil<Kernel>(g, make_stencil<Kernel>(g, periodic, c, x), f);
}

}  // namespace proppant::coupling::detail
