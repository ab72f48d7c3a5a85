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

/// Visit the stencil of point x for component c: f(linear index, weight, writable).
template <class Kernel, class F>
void for_stencil(const cfd::MacGrid& g, const std::array<bool, 3>& periodic, int c, const Vec3& x, F&& f) {
  constexpr int width = static_cast<int>(2.0 * Kernel::half_width) + 1;
  std::array<std::array<Index, width>, 3> idx{};
  std::array<std::array<double, width>, 3> w{};
  std::array<std::array<bool, width>, 3> writable{};
  std::array<int, 3> count{};
  for (int a = 0; a < 3; ++a) {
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
      if (periodic[static_cast<std::size_t>(a)]) {
        jj = ((j % n) + n) % n;
      } else if (a == c) {
        if (j < 0 || j > n) continue;
        write = j >= 1 && j <= n - 1;
      } else {
        if (j < 0 || j > n - 1) continue;
      }
      idx[static_cast<std::size_t>(a)][static_cast<std::size_t>(m)] = jj;
      w[static_cast<std::size_t>(a)][static_cast<std::size_t>(m)] = wt;
      writable[static_cast<std::size_t>(a)][static_cast<std::size_t>(m)] = write;
      ++m;
    }
    count[static_cast<std::size_t>(a)] = m;
  }
  const Index sx = g.cells(0) + 3, sxy = sx * (g.cells(1) + 3);
  for (int k = 0; k < count[2]; ++k)
    for (int j = 0; j < count[1]; ++j)
      for (int i = 0; i < count[0]; ++i) {
        const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j),
                   uk = static_cast<std::size_t>(k);
        const Index q = (idx[0][ui] + 1) + sx * (idx[1][uj] + 1) + sxy * (idx[2][uk] + 1);
        f(q, w[0][ui] * w[1][uj] * w[2][uk], writable[0][ui] && writable[1][uj] && writable[2][uk]);
      }
}

}  // namespace proppant::coupling::detail
