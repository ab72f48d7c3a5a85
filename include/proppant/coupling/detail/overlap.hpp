#pragma once
/// \file
/// Sphere-box overlap volumes behind coupling/solid_fraction.hpp (include that header instead).
///
/// The exact closed form (what SolidFraction uses by default):
///   - the volume of the unit sphere inside the octant {x > X, y > Y, z > Z},
///     sphere_octant_volume, from the area of the disc of radius rho = sqrt(1 - z^2) in the
///     quadrant {x > X, y > Y} (X, Y >= 0, X^2 + Y^2 <= rho^2),
///       A(z) = rho^2 / 2 (pi / 2 - asin(X / rho) - asin(Y / rho)) - (X s_X + Y s_Y) / 2 + X Y,
///       s_X = sqrt(rho^2 - X^2),
///     integrated in closed form over z in [Z, z1], z1 = sqrt(1 - X^2 - Y^2) (derivation in
///     docs/coupling.md, "Exact covers"): V = G(X, Y) - H(X, Z) - H(Y, Z) - K(Z) - X Y Z with
///       K(z) = pi / 4 (z - z^3 / 3),  H(a, z) = -I(a, z) / 2 - a J(a, z) / 2,
///       I(a, z) = (z - z^3 / 3) atan2(a, s) - a / 3 ((c^2 b - z s) / 2 - 2 b) - 2 / 3 atan2(a z, s),
///       J(a, z) = (z s + c^2 b) / 2,  c^2 = 1 - a^2, s = sqrt(c^2 - z^2), b = atan2(z, s),
///       G(X, Y) = K(z1) + H(X, z1) + H(Y, z1) + X Y z1 (there s = Y resp. X);
///     Z below -z1 gives the whole column 2 G(X, Y) (the antiderivative is odd in z), negative X
///     or Y by reflection: V(X, Y, Z) = 2 V(0, Y, Z) - V(-X, Y, Z);
///   - a box [lo, hi] by 8-term inclusion-exclusion of the octant volumes at its corners,
///     sphere_box_volume_exact.
/// The earlier approximation, kept as SolidFraction's OverlapMethod::octree (a reference for
/// the exact form's tests and for reproducing results of earlier versions):
///   - the volume of an axis-aligned box on the inner side of a plane, in closed form
///     (inclusion-exclusion over the box corners: for n with all components > 0,
///     V = sum_corners (-1)^|v| max(0, d - n.x_v)^3 / (6 n1 n2 n3); a component whose share of
///     n.(box diagonal) is below 1e-9 drops out and the formula loses one dimension);
///   - the exact inside/outside tests of a box against a sphere (nearest and farthest point);
///   - an adaptive octree: a box that is neither wholly inside nor outside is split in 8 until
///     `levels` splits were made and its edges are at most r / 4; a leaf takes the exact volume under the
///     sphere's tangent plane at the surface point nearest the leaf centre, moved inwards by the mean sag of
///     the sphere below that plane over the leaf, s^2 / 12 r (s the leaf edge). Without the shift the volume
///     is biased high at second order in s / r (measured: 1e-3 at r/h = 2, 3 levels); with it the
///     whole-sphere error falls to 1e-5 at 2 levels (tests/coupling/solid_fraction.test.cpp).
/// Units: m, m^3 (the octant pieces: units of the radius).

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "proppant/core/types.hpp"

namespace proppant::coupling::detail {

/// K(z) = pi / 4 (z - z^3 / 3) of the octant volume (unit sphere).
inline double octant_k(double z) { return 0.25 * pi * (z - z * z * z / 3.0); }

/// H(a, z) of the octant volume (unit sphere), a >= 0, s = sqrt(1 - a^2 - z^2) >= 0 given;
/// t = atan2(a, s) when the caller has it.
inline double octant_h(double a, double z, double s, double t) {
  if (a == 0.0) return 0.0;
  const double c2 = 1.0 - a * a;
  const double b = std::atan2(z, s);
  const double i = (z - z * z * z / 3.0) * t - a / 3.0 * (0.5 * (c2 * b - z * s) - 2.0 * b) -
                   2.0 / 3.0 * std::atan2(a * z, s);
  const double j = 0.5 * (z * s + c2 * b);
  return -0.5 * i - 0.5 * a * j;
}
inline double octant_h(double a, double z, double s) { return octant_h(a, z, s, std::atan2(a, s)); }

/// G(X, Y) of the octant volume (unit sphere) and z1 = sqrt(1 - X^2 - Y^2), X, Y >= 0; both 0
/// where X^2 + Y^2 >= 1 (no sphere above the quadrant).
inline void octant_g(double x, double y, double& g, double& z1) {
  const double q = 1.0 - x * x - y * y;
  if (!(q > 0.0)) {
    g = 0.0;
    z1 = 0.0;
    return;
  }
  z1 = std::sqrt(q);
  // atan2(y, x) = pi / 2 - atan2(x, y) for x, y >= 0.
  const double t = std::atan2(x, y);
  g = octant_k(z1) + octant_h(x, z1, y, t) + octant_h(y, z1, x, 0.5 * pi - t) + x * y * z1;
}

/// Volume of the unit sphere inside {x > X, y > Y, z > Z} for X, Y >= 0 from its pieces.
inline double octant_from_pieces(double x, double y, double z, double g, double z1, double hx, double hy,
                                 double k) {
  if (z >= z1) return 0.0;
  if (z <= -z1) return 2.0 * g;
  return g - hx - hy - k - x * y * z;
}

/// Volume of the unit sphere centred at the origin inside {x > X, y > Y, z > Z}, any signs
/// [units of r^3].
inline double sphere_octant_volume(double x, double y, double z) {
  if (x < 0.0) return 2.0 * sphere_octant_volume(0.0, y, z) - sphere_octant_volume(-x, y, z);
  if (y < 0.0) return 2.0 * sphere_octant_volume(x, 0.0, z) - sphere_octant_volume(x, -y, z);
  double g = 0.0, z1 = 0.0;
  octant_g(x, y, g, z1);
  if (z >= z1) return 0.0;
  if (z <= -z1) return 2.0 * g;
  const auto side = [z](double a) { return std::sqrt(std::max(0.0, 1.0 - a * a - z * z)); };
  return octant_from_pieces(x, y, z, g, z1, octant_h(x, z, side(x)), octant_h(y, z, side(y)), octant_k(z));
}

/// Exact volume of the box [lo, hi] inside the sphere (c, r), by inclusion-exclusion of the
/// octant volumes at its 8 corners [m^3].
inline double sphere_box_volume_exact(const Vec3& c, double r, const Vec3& lo, const Vec3& hi) {
  double v = 0.0;
  for (int o = 0; o < 8; ++o) {
    const double x = ((o & 1) ? hi[0] : lo[0]) - c[0], y = ((o & 2) ? hi[1] : lo[1]) - c[1],
                 z = ((o & 4) ? hi[2] : lo[2]) - c[2];
    const double f = sphere_octant_volume(x / r, y / r, z / r);
    v += (std::popcount(static_cast<unsigned>(o)) % 2) ? -f : f;
  }
  return std::max(0.0, v) * r * r * r;
}

/// Volume of {x in [lo, hi] : n . x <= d} (n need not be unit; any sign) [m^3].
inline double box_below_plane(const Vec3& lo, const Vec3& hi, Vec3 n, double d) {
  // Move the box to the origin and flip axes so that every component of n is >= 0.
  Vec3 e = hi - lo;
  d -= n.dot(lo);
  for (int a = 0; a < 3; ++a) {
    if (n[a] < 0.0) {
      // x_a -> e_a - x_a
      d -= n[a] * e[a];
      n[a] = -n[a];
    }
  }
  const double span = n[0] * e[0] + n[1] * e[1] + n[2] * e[2];
  const double box = e[0] * e[1] * e[2];
  if (d <= 0.0) return 0.0;
  if (d >= span) return box;
  const double t0 = n[0] * e[0], t1 = n[1] * e[1], t2 = n[2] * e[2], keep = 1e-9 * span;
  if (t0 > keep && t1 > keep && t2 > keep) {
    // The common case, no axis dropped: the 8 corners of the general loop below unrolled, in
    // its order and with its operations (bitwise the same result).
    double sum = 0.0;
    const auto corner = [&sum](double s, bool odd) {
      if (s > 0.0) {
        const double p = s * s * s;
        sum += odd ? -p : p;
      }
    };
    const double d0 = d - t0, d1 = d - t1, d01 = d0 - t1;
    corner(d, false);
    corner(d0, true);
    corner(d1, true);
    corner(d01, false);
    corner(d - t2, true);
    corner(d0 - t2, false);
    corner(d1 - t2, false);
    corner(d01 - t2, true);
    return sum / ((n[0] * (n[1] * 2.0)) * (n[2] * 3.0));
  }
  // Drop the axes along which the plane is (numerically) parallel: they only scale the result.
  std::array<double, 3> nn{}, ee{};
  int dim = 0;
  double scale = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (n[a] * e[a] <= 1e-9 * span) {
      scale *= e[a];
    } else {
      nn[static_cast<std::size_t>(dim)] = n[a];
      ee[static_cast<std::size_t>(dim)] = e[a];
      ++dim;
    }
  }
  double sum = 0.0;
  const int corners = 1 << dim;
  for (int v = 0; v < corners; ++v) {
    double s = d;
    int parity = 0;
    for (int a = 0; a < dim; ++a)
      if (v & (1 << a)) {
        s -= nn[static_cast<std::size_t>(a)] * ee[static_cast<std::size_t>(a)];
        ++parity;
      }
    if (s <= 0.0) continue;
    double p = s;
    for (int a = 1; a < dim; ++a) p *= s;
    sum += (parity % 2 ? -p : p);
  }
  double denom = 1.0;
  for (int a = 0; a < dim; ++a) denom *= nn[static_cast<std::size_t>(a)] * static_cast<double>(a + 1);
  return scale * sum / denom;
}

/// Squared distance from c to the nearest and the farthest point of the box [lo, hi] [m^2].
inline void box_distance_range(const Vec3& c, const Vec3& lo, const Vec3& hi, double& near2, double& far2) {
  near2 = 0.0;
  far2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double dl = c[a] - lo[a], dh = hi[a] - c[a];
    if (dl < 0.0) near2 += dl * dl;
    if (dh < 0.0) near2 += dh * dh;
    const double f = std::max(std::abs(dl), std::abs(dh));
    far2 += f * f;
  }
}

/// Volume of a leaf box [lo, hi] the sphere's surface crosses, by its tangent plane [m^3].
inline double cut_leaf_volume(const Vec3& c, double r, const Vec3& lo, const Vec3& hi) {
  const Vec3 e = hi - lo;
  // Tangent plane at the surface point nearest the leaf centre: n . x <= n . c + r.
  const Vec3 m = 0.5 * (lo + hi);
  Vec3 n = m - c;
  const double len = n.norm();
  if (len <= 0.0) return e[0] * e[1] * e[2];  // unreachable: a leaf holding the centre lies inside
  n /= len;
  // The sphere falls below its tangent plane by rho^2 / 2r at lateral distance rho; its mean
  // over a leaf face of edge s centred on the foot point is s^2 / 12 r: shift the plane by that.
  const double s2 = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) / 3.0;
  return box_below_plane(lo, hi, n, n.dot(c) + r - s2 / (12.0 * r));
}

/// Volume of a leaf box inside the sphere: exact when wholly inside or outside, else
/// cut_leaf_volume [m^3].
inline double leaf_volume(const Vec3& c, double r, const Vec3& lo, const Vec3& hi) {
  double near2 = 0.0, far2 = 0.0;
  box_distance_range(c, lo, hi, near2, far2);
  const double r2 = r * r;
  if (near2 >= r2) return 0.0;
  if (far2 <= r2) {
    const Vec3 e = hi - lo;
    return e[0] * e[1] * e[2];
  }
  return cut_leaf_volume(c, r, lo, hi);
}

inline double sphere_box_volume(const Vec3& c, double r, const Vec3& lo, const Vec3& hi, int levels);

/// sphere_box_volume of a box the surface is known to cross (neither wholly inside nor outside).
inline double sphere_box_volume_cut(const Vec3& c, double r, const Vec3& lo, const Vec3& hi, int levels) {
  const double r2 = r * r;
  const Vec3 e = hi - lo;
  // A leaf must also be small against the sphere, or its tangent plane means nothing. The
  // relative margin makes an edge of exactly r / 4 (r = 2 h at level 1) split one level more
  // whatever the rounding of the box corners (it used to depend on it, box by box).
  if (levels <= 0 && e.maxCoeff() <= 0.25 * r * (1.0 - 1e-9)) return cut_leaf_volume(c, r, lo, hi);
  const Vec3 mid = 0.5 * (lo + hi);
  // The 8 children's inside/outside tests from per-axis terms: the sums of
  // box_distance_range, in its order (adding an absent term, 0, is exact).
  double near[3][2], far[3][2], edge[3][2];
  for (int k = 0; k < 3; ++k)
    for (int u = 0; u < 2; ++u) {
      const double a = u ? mid[k] : lo[k], b = u ? hi[k] : mid[k];
      const double dl = c[k] - a, dh = b - c[k];
      near[k][u] = (dl < 0.0 ? dl * dl : 0.0) + (dh < 0.0 ? dh * dh : 0.0);
      const double f = std::max(std::abs(dl), std::abs(dh));
      far[k][u] = f * f;
      edge[k][u] = b - a;
    }
  const double leaf_edge = 0.25 * r * (1.0 - 1e-9);
  double v = 0.0;
  for (int o = 0; o < 8; ++o) {
    const int u0 = o & 1, u1 = (o >> 1) & 1, u2 = (o >> 2) & 1;
    const double n2 = near[0][u0] + near[1][u1] + near[2][u2];
    if (n2 >= r2) continue;  // v += 0
    const double e0 = edge[0][u0], e1 = edge[1][u1], e2 = edge[2][u2];
    const double f2 = far[0][u0] + far[1][u1] + far[2][u2];
    if (f2 <= r2) {
      v += e0 * e1 * e2;
      continue;
    }
    const Vec3 a(u0 ? mid[0] : lo[0], u1 ? mid[1] : lo[1], u2 ? mid[2] : lo[2]);
    const Vec3 b(u0 ? hi[0] : mid[0], u1 ? hi[1] : mid[1], u2 ? hi[2] : mid[2]);
    if (levels - 1 <= 0 && std::max({e0, e1, e2}) <= leaf_edge)
      v += cut_leaf_volume(c, r, a, b);
    else
      v += sphere_box_volume_cut(c, r, a, b, levels - 1);
  }
  return v;
}

/// Volume of the box [lo, hi] inside the sphere (c, r) by the adaptive octree [m^3].
inline double sphere_box_volume(const Vec3& c, double r, const Vec3& lo, const Vec3& hi, int levels) {
  double near2 = 0.0, far2 = 0.0;
  box_distance_range(c, lo, hi, near2, far2);
  const double r2 = r * r;
  if (near2 >= r2) return 0.0;
  if (far2 <= r2) {
    const Vec3 e = hi - lo;
    return e[0] * e[1] * e[2];
  }
  return sphere_box_volume_cut(c, r, lo, hi, levels);
}

}  // namespace proppant::coupling::detail
