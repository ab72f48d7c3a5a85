#pragma once
/// \file
/// Solid fraction of spheres on the MAC grid: for each sphere, the control volumes it covers
/// and how much of each, at the four locations of the staggered grid (the u, v and w faces,
/// whose control volumes are the cells shifted by h/2 along their axis, and the cell centres).
///
/// Model: the fraction of a control volume inside the sphere, 1 - alpha in the dissertation's
/// (2.16) (alpha the fluid fraction), from the sphere-box overlap volume, not from a 0/1 test of
/// the centre (issue 11; Hager et al. 2011 and CFDEM's IBVoidFraction approximate the same
/// quantity by vertex segments). The overlap is exact: for a control volume the surface
/// crosses, the 8-term inclusion-exclusion of the closed-form volumes of the sphere inside the
/// octants at its corners (coupling/detail/overlap.hpp), each corner's octant volume computed
/// once per sphere and location and shared by the up to 8 control volumes that meet there, from
/// per-axis-pair tables (the octant volume is a sum of functions of two coordinates each).
/// Measured in tests/coupling/solid_fraction.test.cpp: the covered sums equal the sphere volume
/// within 1e-13 relative, each fraction the quadrature of its control volume within 1e-13 of a
/// cell. OverlapMethod::octree keeps the earlier adaptive octree (tangent-plane leaves; whole
/// sphere within 7.1e-5 relative at 1 level, worst over 20 centres 1.5e-4 at 2 cells per radius).
/// Periodic axes wrap (the sphere diameter must stay below the period); along a wall axis the
/// normal velocity's boundary faces (indices 0 and n) are never covered: they belong to the walls.
/// Units: m, fractions in [0, 1].

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "proppant/cfd/mac_grid.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/types.hpp"
#include "proppant/coupling/detail/overlap.hpp"

namespace proppant::coupling {

/// The location index of cell centres (0, 1, 2 are the velocity components' faces).
inline constexpr int cell_location = 3;

/// One covered control volume.
struct CoverEntry {
  Index q = 0;              ///< linear index in the staggered field layout (cfd/mac_grid.hpp)
  double fraction = 0.0;    ///< volume fraction of the control volume inside the sphere [-], (0, 1]
  Vec3 arm = Vec3::Zero();  ///< control-volume centre minus sphere centre, minimum image [m]
};

/// The control volumes one sphere covers, per location (u, v, w faces; cell centres).
struct SphereCover {
  std::array<std::vector<CoverEntry>, 4> at;

  void clear() {
    for (auto& a : at) a.clear();
  }
  /// Sum of fraction over the entries of one location (covered volume / cell volume) [-].
  double covered_cells(int location) const {
    double s = 0.0;
    for (const auto& e : at[static_cast<std::size_t>(location)]) s += e.fraction;
    return s;
  }
};

/// How the overlap of a sphere and a cut control volume is computed.
enum class OverlapMethod {
  exact,   ///< closed form (detail::sphere_octant_volume), exact up to rounding (default)
  octree,  ///< the adaptive tangent-plane octree of earlier versions (7e-5 whole-sphere error)
};

/// Parameters of the overlap computation.
struct SolidFractionParams {
  int subdivision_levels = 1;  ///< octree splits of a cut control volume, [0, 8] (octree only)
  OverlapMethod method = OverlapMethod::exact;
};

/// Computes sphere covers on one grid.
class SolidFraction {
 public:
  using Params = SolidFractionParams;

  /// \param periodic which grid axes wrap (the flow's periodic axes)
  SolidFraction(const cfd::MacGrid& grid, std::array<bool, 3> periodic, Params params = {})
      : grid_(grid), periodic_(periodic), params_(params) {
    require_in_range("SolidFraction", "subdivision_levels", params_.subdivision_levels, 0, 8);
    if (params_.method != OverlapMethod::exact && params_.method != OverlapMethod::octree)
      throw_invalid("SolidFraction", "method", static_cast<int>(params_.method), "{0 exact, 1 octree}");
    for (int a = 0; a < 3; ++a) h_[a] = grid.spacing(a);
    sx_ = grid.cells(0) + 3;
    sxy_ = sx_ * (grid.cells(1) + 3);
  }

  const Params& params() const { return params_; }
  const cfd::MacGrid& grid() const { return grid_; }

  /// Linear index of (i, j, k) in the staggered layout (the same as grid.make_field().linear()).
  Index linear(Index i, Index j, Index k) const { return (i + 1) + sx_ * (j + 1) + sxy_ * (k + 1); }

  /// Fill `out` with the control volumes the sphere (centre [m], radius [m]) covers; without
  /// `cell_centres` only the three velocity locations (what the coupling schemes use: a
  /// quarter less work), the cell-centre list left empty.
  /// Throws InvalidParameter when the radius is not positive or a periodic period is not
  /// larger than the diameter (the sphere would cover its own image).
  void cover(const Vec3& centre, double radius, SphereCover& out, bool cell_centres = true) const {
    require_positive("SolidFraction", "radius", radius);
    for (int a = 0; a < 3; ++a) {
      require_finite("SolidFraction", "centre", centre[a]);
      if (periodic_[static_cast<std::size_t>(a)] && !(2.0 * radius < grid_.length(a)))
        throw_invalid("SolidFraction", "diameter / periodic length", 2.0 * radius / grid_.length(a),
                      "(0, 1)");
    }
    out.clear();
    for (int loc = 0; loc < (cell_centres ? 4 : 3); ++loc)
      cover_location(centre, radius, loc, out.at[static_cast<std::size_t>(loc)]);
  }

  /// Add the covered fractions of `cover` to the per-location fields (staggered layout),
  /// clipping at 1 where spheres overlap.
  void accumulate(const SphereCover& cover, std::array<Field3<double>*, 4> fields) const {
    for (int loc = 0; loc < 4; ++loc) {
      Field3<double>* f = fields[static_cast<std::size_t>(loc)];
      if (!f) continue;
      for (const auto& e : cover.at[static_cast<std::size_t>(loc)]) {
        double& v = (*f)[e.q];
        v = std::min(1.0, v + e.fraction);
      }
    }
  }

 private:
  // Octant volume (unit sphere, detail::sphere_octant_volume) at the corner (ix, iy, iz) of the
  // location's corner lattice (indices from the range's first corner), from the lazily filled
  // pair tables: V = G(|X|, |Y|) - H(|X|, Z) - H(|Y|, Z) - K(Z) - |X| |Y| Z with the
  // reflections V(X, Y, Z) = 2 V(0, Y, Z) - V(-X, Y, Z) for X < 0 (and for Y).
  double base(Index jx, Index jy, Index iz) const {
    const auto nx1 = static_cast<std::size_t>(nc_[0] + 1);
    double& g = g_[static_cast<std::size_t>(jx + 1) + nx1 * static_cast<std::size_t>(jy + 1)];
    double& z1 = z1_[static_cast<std::size_t>(jx + 1) + nx1 * static_cast<std::size_t>(jy + 1)];
    const double a = jx < 0 ? 0.0 : std::abs(d_[0][static_cast<std::size_t>(jx)]);
    const double b = jy < 0 ? 0.0 : std::abs(d_[1][static_cast<std::size_t>(jy)]);
    const double z = d_[2][static_cast<std::size_t>(iz)];
    if (z >= 0.0 && a * a + b * b + z * z >= 1.0) return 0.0;  // the corner lies outside, above
    if (std::isnan(g)) detail::octant_g(a, b, g, z1);
    if (z >= z1) return 0.0;
    if (z <= -z1) return 2.0 * g;
    const auto side = [z](double e) { return std::sqrt(std::max(0.0, 1.0 - e * e - z * z)); };
    double hx = 0.0, hy = 0.0;
    if (jx >= 0) {
      double& h =
          hx_[static_cast<std::size_t>(jx) + static_cast<std::size_t>(nc_[0]) * static_cast<std::size_t>(iz)];
      if (std::isnan(h)) h = detail::octant_h(a, z, side(a));
      hx = h;
    }
    if (jy >= 0) {
      double& h =
          hy_[static_cast<std::size_t>(jy) + static_cast<std::size_t>(nc_[1]) * static_cast<std::size_t>(iz)];
      if (std::isnan(h)) h = detail::octant_h(b, z, side(b));
      hy = h;
    }
    return detail::octant_from_pieces(a, b, z, g, z1, hx, hy, k_[static_cast<std::size_t>(iz)]);
  }

  double corner(Index ix, Index iy, Index iz) const {
    double& v = corner_[static_cast<std::size_t>(ix + nc_[0] * (iy + nc_[1] * iz))];
    if (std::isnan(v)) {
      const bool nx = d_[0][static_cast<std::size_t>(ix)] < 0.0,
                 ny = d_[1][static_cast<std::size_t>(iy)] < 0.0;
      if (!nx && !ny)
        v = base(ix, iy, iz);
      else if (nx && !ny)
        v = 2.0 * base(-1, iy, iz) - base(ix, iy, iz);
      else if (!nx && ny)
        v = 2.0 * base(ix, -1, iz) - base(ix, iy, iz);
      else
        v = 4.0 * base(-1, -1, iz) - 2.0 * base(ix, -1, iz) - 2.0 * base(-1, iy, iz) + base(ix, iy, iz);
    }
    return v;
  }

  // Corner lattice of one location over the sphere's range: per axis the corner coordinates
  // relative to the centre in radii, the pair tables and corner values lazily (NaN until needed).
  void prepare_corners(const Vec3& c, double r, const std::array<Index, 3>& lo,
                       const std::array<Index, 3>& hi, const Vec3& shift) const {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int a = 0; a < 3; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      nc_[ua] = hi[ua] - lo[ua] + 2;
      auto& d = d_[ua];
      d.resize(static_cast<std::size_t>(nc_[ua]));
      for (Index m = 0; m < nc_[ua]; ++m)
        d[static_cast<std::size_t>(m)] =
            (grid_.origin()[a] + (static_cast<double>(lo[ua] + m) + shift[a]) * h_[a] - c[a]) / r;
    }
    const auto nx = static_cast<std::size_t>(nc_[0]), ny = static_cast<std::size_t>(nc_[1]),
               nz = static_cast<std::size_t>(nc_[2]);
    g_.assign((nx + 1) * (ny + 1), nan);
    z1_.assign((nx + 1) * (ny + 1), 0.0);
    hx_.assign(nx * nz, nan);
    hy_.assign(ny * nz, nan);
    corner_.assign(nx * ny * nz, nan);
    k_.resize(nz);
    for (std::size_t m = 0; m < nz; ++m) k_[m] = detail::octant_k(d_[2][m]);
  }

  void cover_location(const Vec3& c, double r, int loc, std::vector<CoverEntry>& out) const {
    const Vec3& o = grid_.origin();
    std::array<Index, 3> lo{}, hi{};
    Vec3 shift = Vec3::Zero();  // control-volume centre offset from the cell centre, in cells
    if (loc < 3) shift[loc] = -0.5;
    for (int a = 0; a < 3; ++a) {
      // Control volume of index i spans [o + (i + shift) h, o + (i + 1 + shift) h].
      lo[static_cast<std::size_t>(a)] = static_cast<Index>(std::floor((c[a] - r - o[a]) / h_[a] - shift[a]));
      hi[static_cast<std::size_t>(a)] = static_cast<Index>(std::floor((c[a] + r - o[a]) / h_[a] - shift[a]));
    }
    // The wrapped index of each i, j, k of the range (-1 where no unknown sits), once.
    for (int a = 0; a < 3; ++a) {
      auto& w = wrapped_[static_cast<std::size_t>(a)];
      const auto ua = static_cast<std::size_t>(a);
      w.resize(static_cast<std::size_t>(std::max<Index>(0, hi[ua] - lo[ua] + 1)));
      for (Index i = lo[ua]; i <= hi[ua]; ++i) {
        Index ii = 0;
        w[static_cast<std::size_t>(i - lo[ua])] = wrap(a, loc, i, ii) ? ii : -1;
      }
    }
    const bool exact = params_.method == OverlapMethod::exact;
    // The corner lattice of a sphere far larger than a cell would not fit the scratch: such a
    // sphere's cut control volumes take the exact box formula one by one (no shared corners).
    std::size_t corners = 1;
    for (int a = 0; a < 3; ++a)
      corners *=
          static_cast<std::size_t>(hi[static_cast<std::size_t>(a)] - lo[static_cast<std::size_t>(a)] + 2);
    const bool shared = exact && corners <= (std::size_t{1} << 22);
    if (shared) prepare_corners(c, r, lo, hi, shift);
    // The control volumes form a tensor product: per axis their bounds and the terms of their
    // nearest and farthest squared distance from the centre (detail::box_distance_range's).
    for (int d = 0; d < 3; ++d) {
      const auto ud = static_cast<std::size_t>(d);
      auto& t = axis_[ud];
      t.resize(wrapped_[ud].size());
      for (Index i = lo[ud]; i <= hi[ud]; ++i) {
        AxisTerms& x = t[static_cast<std::size_t>(i - lo[ud])];
        x.lo = o[d] + (static_cast<double>(i) + shift[d]) * h_[d];
        x.hi = x.lo + h_[d];
        const double dl = c[d] - x.lo, dh = x.hi - c[d];
        x.near = (dl < 0.0 ? dl * dl : 0.0) + (dh < 0.0 ? dh * dh : 0.0);
        const double f = std::max(std::abs(dl), std::abs(dh));
        x.far = f * f;
      }
    }
    const double r2 = r * r, r3 = r2 * r, cell = h_[0] * h_[1] * h_[2];
    for (Index k = lo[2]; k <= hi[2]; ++k) {
      const Index kk = wrapped_[2][static_cast<std::size_t>(k - lo[2])];
      if (kk < 0) continue;
      const AxisTerms& z = axis_[2][static_cast<std::size_t>(k - lo[2])];
      for (Index j = lo[1]; j <= hi[1]; ++j) {
        const Index jj = wrapped_[1][static_cast<std::size_t>(j - lo[1])];
        if (jj < 0) continue;
        const AxisTerms& y = axis_[1][static_cast<std::size_t>(j - lo[1])];
        if (y.near + z.near >= r2) continue;
        for (Index i = lo[0]; i <= hi[0]; ++i) {
          const Index ii = wrapped_[0][static_cast<std::size_t>(i - lo[0])];
          if (ii < 0) continue;
          const AxisTerms& x = axis_[0][static_cast<std::size_t>(i - lo[0])];
          if (x.near + y.near + z.near >= r2) continue;
          double v = 0.0;
          if (x.far + y.far + z.far <= r2) {
            v = (x.hi - x.lo) * (y.hi - y.lo) * (z.hi - z.lo);
          } else if (shared) {
            // Inclusion-exclusion over the control volume's corners (lattice indices).
            const Index x0 = i - lo[0], y0 = j - lo[1], z0 = k - lo[2];
            const double s = corner(x0, y0, z0) - corner(x0 + 1, y0, z0) - corner(x0, y0 + 1, z0) +
                             corner(x0 + 1, y0 + 1, z0) - corner(x0, y0, z0 + 1) +
                             corner(x0 + 1, y0, z0 + 1) + corner(x0, y0 + 1, z0 + 1) -
                             corner(x0 + 1, y0 + 1, z0 + 1);
            v = s * r3;
          } else if (exact) {
            v = detail::sphere_box_volume_exact(c, r, Vec3(x.lo, y.lo, z.lo), Vec3(x.hi, y.hi, z.hi));
          } else {
            v = detail::sphere_box_volume_cut(c, r, Vec3(x.lo, y.lo, z.lo), Vec3(x.hi, y.hi, z.hi),
                                              params_.subdivision_levels);
          }
          if (v <= 0.0) continue;
          const double frac = std::min(1.0, v / cell);
          out.push_back({linear(ii, jj, kk), frac,
                         Vec3(0.5 * (x.lo + x.hi), 0.5 * (y.lo + y.hi), 0.5 * (z.lo + z.hi)) - c});
        }
      }
    }
  }

  /// Index i along axis a for location loc: wrapped on periodic axes; false where no unknown sits.
  bool wrap(int a, int loc, Index i, Index& out) const {
    const Index n = grid_.cells(a);
    if (periodic_[static_cast<std::size_t>(a)]) {
      out = ((i % n) + n) % n;
      return true;
    }
    out = i;
    if (loc == a) return i >= 1 && i <= n - 1;  // faces 0 and n are the walls
    return i >= 0 && i <= n - 1;
  }

  cfd::MacGrid grid_;
  std::array<bool, 3> periodic_;
  Params params_;
  std::array<double, 3> h_{};
  Index sx_ = 0, sxy_ = 0;
  // Scratch of the corner lattice (cover() is const but not thread-safe: one SolidFraction per thread).
  mutable std::array<Index, 3> nc_{};
  mutable std::array<std::vector<double>, 3> d_;  // corner coordinates - centre, per axis [radii]
  mutable std::vector<double> g_, z1_, hx_, hy_, k_, corner_;
  mutable std::array<std::vector<Index>, 3> wrapped_;
  struct AxisTerms {
    double lo = 0.0, hi = 0.0, near = 0.0, far = 0.0;
  };
  mutable std::array<std::vector<AxisTerms>, 3> axis_;  // per axis of the location's range
};

}  // namespace proppant::coupling
