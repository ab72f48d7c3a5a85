// Sphere-cell overlap on the MAC grid against exact volumes (plane cuts, octants, caps, whole
// spheres) and an independent quadrature, per staggered location, with periodic wrap and wall
// faces.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "proppant/coupling/solid_fraction.hpp"

using namespace proppant;
using namespace proppant::coupling;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Independent reference for the exact overlap: the volume of the box [lo, hi] inside the sphere
// (c, r) as the integral over x of the area of the disc of radius sqrt(r^2 - x^2) inside the
// (y, z) rectangle. That area is integrated exactly along y piece by piece (chord length
// clipped to [z0, z1], antiderivative of sqrt(rho^2 - y^2)); the x integral by Gauss-Legendre
// between the x where the integrand has a kink (the disc passing a rectangle edge or corner),
// with x = (a + b) / 2 - (b - a) / 2 cos(theta), which makes the square-root end behaviour
// smooth. A different route from the closed form (which integrates the quadrant area in z).
double disc_rectangle_area(double rho, double y0, double y1, double z0, double z1) {
  if (rho <= 0.0) return 0.0;
  const auto prim = [rho](double y) {
    const double w = std::sqrt(std::max(0.0, rho * rho - y * y));
    return 0.5 * (y * w + rho * rho * std::asin(std::clamp(y / rho, -1.0, 1.0)));
  };
  std::vector<double> br{y0, y1, rho, -rho};
  for (double z : {z0, z1})
    if (std::abs(z) < rho) {
      br.push_back(std::sqrt(rho * rho - z * z));
      br.push_back(-std::sqrt(rho * rho - z * z));
    }
  std::sort(br.begin(), br.end());
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < br.size(); ++i) {
    const double a = std::max(br[i], y0), b = std::min(br[i + 1], y1);
    if (b <= a) continue;
    const double m = 0.5 * (a + b);
    if (std::abs(m) >= rho) continue;
    const double w = std::sqrt(rho * rho - m * m);
    if (std::min(z1, w) <= std::max(z0, -w)) continue;
    const double chord = prim(b) - prim(a);  // integral of w over [a, b]
    area += (w < z1 ? chord : z1 * (b - a)) - (-w > z0 ? -chord : z0 * (b - a));
  }
  return area;
}

struct GaussLegendre {
  std::vector<double> x, w;
  explicit GaussLegendre(int n) : x(static_cast<std::size_t>(n)), w(static_cast<std::size_t>(n)) {
    for (int i = 0; i < n; ++i) {
      double t = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1.0);
        const double dt = p1 / dp;
        t -= dt;
        if (std::abs(dt) < 1e-16) break;
      }
      x[static_cast<std::size_t>(i)] = t;
      w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
  }
};

double quadrature_overlap(const Vec3& c, double r, Vec3 lo, Vec3 hi) {
  static const GaussLegendre gl(200);
  lo -= c;
  hi -= c;
  std::vector<double> br{lo[0], hi[0], -r, r, 0.0};
  for (double y : {lo[1], hi[1], 0.0})
    for (double z : {lo[2], hi[2], 0.0}) {
      const double q = r * r - y * y - z * z;
      if (q > 0.0) {
        br.push_back(std::sqrt(q));
        br.push_back(-std::sqrt(q));
      }
    }
  std::sort(br.begin(), br.end());
  double v = 0.0;
  for (std::size_t i = 0; i + 1 < br.size(); ++i) {
    const double a = std::max(br[i], lo[0]), b = std::min(br[i + 1], hi[0]);
    if (b <= a) continue;
    for (std::size_t k = 0; k < gl.x.size(); ++k) {
      const double th = 0.5 * pi * (gl.x[k] + 1.0);
      const double x = 0.5 * (a + b) - 0.5 * (b - a) * std::cos(th);
      v += 0.25 * pi * (b - a) * std::sin(th) * gl.w[k] *
           disc_rectangle_area(std::sqrt(std::max(0.0, r * r - x * x)), lo[1], hi[1], lo[2], hi[2]);
    }
  }
  return v;
}
}  // namespace

TEST_CASE("A box cut by a plane has the exact closed-form volume, also for planes parallel to axes",
          "[coupling][solid-fraction]") {
  const Vec3 lo(0, 0, 0), hi(1, 1, 1);
  // x + y + z <= 1.5 halves the cube by symmetry.
  CHECK_THAT(coupling::detail::box_below_plane(lo, hi, Vec3(1, 1, 1), 1.5), WithinAbs(0.5, 1e-15));
  // A corner tetrahedron x/1 + 2y + 3z <= 1: volume 1 / (6 * 1 * 2 * 3).
  CHECK_THAT(coupling::detail::box_below_plane(lo, Vec3(10, 10, 10), Vec3(1, 2, 3), 1.0),
             WithinRel(1.0 / 36.0, 1e-14));
  // Parallel to two axes (1D) and to one axis (2D), and with negative components.
  CHECK_THAT(coupling::detail::box_below_plane(lo, Vec3(1, 2, 3), Vec3(1, 0, 0), 0.3),
             WithinRel(0.3 * 6.0, 1e-14));
  CHECK_THAT(coupling::detail::box_below_plane(lo, hi, Vec3(1, 1, 0), 1.0), WithinAbs(0.5, 1e-15));
  CHECK_THAT(coupling::detail::box_below_plane(lo, hi, Vec3(-1, 0, 0), -0.25), WithinAbs(0.75, 1e-15));
  // Nearly parallel: continuous with the parallel case.
  CHECK_THAT(coupling::detail::box_below_plane(lo, hi, Vec3(1, 1e-12, 0), 0.4), WithinAbs(0.4, 1e-9));
  CHECK(coupling::detail::box_below_plane(lo, hi, Vec3(1, 1, 1), -0.1) == 0.0);
  CHECK(coupling::detail::box_below_plane(lo, hi, Vec3(1, 1, 1), 3.1) == 1.0);
}

TEST_CASE("Sphere-box overlap converges to exact octant and cap volumes as the octree deepens",
          "[coupling][solid-fraction]") {
  // Octant: sphere centred on a corner of the unit box, R = 0.8 < 1: one eighth of the sphere.
  const double r = 0.8, octant = pi * r * r * r / 6.0;
  // Leaves must reach r/4 = 0.2, so levels below 3 act as 3. Measured relative errors:
  // 2.1e-4, 1.3e-5, 4.4e-6, 1.1e-7 at levels 3, 4, 5, 6.
  double last = 1.0;
  for (int levels : {3, 4, 5, 6}) {
    const double v = coupling::detail::sphere_box_volume(Vec3::Zero(), r, Vec3::Zero(), Vec3::Ones(), levels);
    const double err = std::abs(v / octant - 1.0);
    INFO("levels " << levels << ": relative error " << err);
    CHECK(err < 0.5 * last);
    last = err;
  }
  CHECK(last < 1e-6);
  // Cap of height t of a sphere of radius R = 2 through the bottom of the unit box, centred
  // laterally: cap radius sqrt(2 R t - t^2) = 0.44 < 0.5, so the whole cap is in the box.
  const double R = 2.0, t = 0.05;
  const double cap = pi * t * t * (3.0 * R - t) / 3.0;
  // Measured: -1.3e-2, -7.1e-4, 4.9e-6 at levels 2, 3, 4 (the cap is 0.05 thick: the leaves
  // must resolve it).
  const double v =
      coupling::detail::sphere_box_volume(Vec3(0.5, 0.5, t - R), R, Vec3::Zero(), Vec3::Ones(), 4);
  CHECK_THAT(v, WithinRel(cap, 2e-5));
  // Wholly inside / outside are exact at any depth.
  CHECK(coupling::detail::sphere_box_volume(Vec3(0.5, 0.5, 0.5), 0.9, Vec3::Zero(), Vec3::Ones(), 0) == 1.0);
  CHECK(coupling::detail::sphere_box_volume(Vec3(3, 3, 3), 0.5, Vec3::Zero(), Vec3::Ones(), 0) == 0.0);
}

TEST_CASE("The closed-form octant volume gives the sphere, its halves, octants and caps exactly",
          "[coupling][solid-fraction]") {
  using coupling::detail::sphere_octant_volume;
  const double sphere = 4.0 / 3.0 * pi;
  CHECK_THAT(sphere_octant_volume(-1.0, -1.0, -1.0), WithinRel(sphere, 1e-15));
  CHECK_THAT(sphere_octant_volume(-2.0, -3.0, -1.5), WithinRel(sphere, 1e-15));
  CHECK_THAT(sphere_octant_volume(0.0, 0.0, 0.0), WithinRel(sphere / 8.0, 1e-15));
  CHECK_THAT(sphere_octant_volume(-1.0, 0.0, -1.0), WithinRel(sphere / 2.0, 1e-15));
  CHECK_THAT(sphere_octant_volume(0.0, -1.0, 0.0), WithinRel(sphere / 4.0, 1e-15));
  // One plane (a cap of height 1 - t, along each axis), including the poles: relative 1e-12
  // down to caps of 1e-2 of the unit ball, absolute 1e-15 everywhere (a cap of height 1e-3
  // holds 3.1e-6: the closed form sums terms of order one, so its error is absolute).
  for (double t : {-0.999999, -0.7, -0.2, 0.0, 0.3, 0.9, 0.999, 0.999999}) {
    const double cap = pi * (1.0 - t) * (1.0 - t) * (2.0 + t) / 3.0;
    INFO("t = " << t);
    for (double v : {sphere_octant_volume(-1.0, -1.0, t), sphere_octant_volume(t, -1.0, -1.0),
                     sphere_octant_volume(-1.0, t, -1.0)}) {
      CHECK(std::abs(v - cap) < 1e-15);
      if (cap > 1e-2) CHECK_THAT(v, WithinRel(cap, 1e-12));
    }
  }
  // Corners outside the sphere in the positive octant hold nothing; near the pole a sliver.
  CHECK(sphere_octant_volume(0.6, 0.6, 0.6) == 0.0);
  CHECK(sphere_octant_volume(1.0, 0.0, 0.0) == 0.0);
  CHECK(sphere_octant_volume(0.0, 0.0, 1.0) == 0.0);
}

TEST_CASE("The exact sphere-box overlap matches an independent quadrature on boxes cut by 1, 2 and 3 planes",
          "[coupling][solid-fraction]") {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  const Vec3 c(0.1, -0.2, 0.3);
  const double r = 0.9;
  double worst_rel = 0.0, worst_abs = 0.0;
  for (int t = 0; t < 400; ++t) {
    Vec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      double p = u(gen) * r, q = u(gen) * r;
      // Every second box: one or two faces far outside, so that only 3, 2 or 1 planes cut.
      if (t % 2 == 0 && a < (t / 2) % 3) p = -2.0 * r;
      lo[a] = c[a] + std::min(p, q);
      hi[a] = c[a] + std::max(p, q);
    }
    const double exact = coupling::detail::sphere_box_volume_exact(c, r, lo, hi);
    const double ref = quadrature_overlap(c, r, lo, hi);
    worst_abs = std::max(worst_abs, std::abs(exact - ref) / (r * r * r));
    if (ref > 1e-2 * r * r * r) worst_rel = std::max(worst_rel, std::abs(exact / ref - 1.0));
  }
  // Boxes at the poles: thin slabs under the top of the sphere, centred and off-centre.
  for (double e : {1e-3, 1e-2, 0.1}) {
    for (double off : {0.0, 0.3}) {
      const Vec3 lo = c + r * Vec3(off - 0.2, -0.2, 1.0 - e), hi = c + r * Vec3(off + 0.2, 0.2, 1.2);
      const double exact = coupling::detail::sphere_box_volume_exact(c, r, lo, hi);
      const double ref = quadrature_overlap(c, r, lo, hi);
      INFO("pole slab " << e << ", offset " << off << ": " << exact << " vs " << ref);
      CHECK(std::abs(exact - ref) < 1e-13 * r * r * r);
    }
  }
  // Measured: 3.1e-14 relative (boxes holding at least 1 % of r^3), 1.1e-14 r^3 absolute; the
  // quadrature itself is good to about 1e-14 r^3 (60 -> 200 nodes changed the worst by 4e-14).
  INFO("worst relative " << worst_rel << ", worst absolute " << worst_abs << " r^3");
  CHECK(worst_rel < 1e-12);
  CHECK(worst_abs < 1e-13);
  // The octree (1 level, r / 4 leaves) agrees to its own accuracy.
  const Vec3 lo = c + Vec3(-0.3, 0.2, -1.0), hi = c + Vec3(0.5, 1.0, 0.1);
  CHECK_THAT(coupling::detail::sphere_box_volume(c, r, lo, hi, 1),
             WithinRel(coupling::detail::sphere_box_volume_exact(c, r, lo, hi), 1e-3));
}

TEST_CASE("Covered fractions at every MAC location add up to the sphere volume",
          "[coupling][solid-fraction]") {
  const cfd::MacGrid grid({16, 16, 16}, Vec3(1.6, 1.6, 1.6), Vec3(-0.1, 0.2, 0.0));
  const SolidFraction sf(grid, {true, true, true});
  const SolidFraction octree(grid, {true, true, true}, {1, OverlapMethod::octree});
  const Vec3 c(0.6123, 0.9871, 0.7345);
  const double h = 0.1, h3 = 0.001;
  // 2, 5 and 8 cells per diameter: exact to rounding (measured 1.6e-15); the octree's
  // measured errors at its default 1 level are below 7.1e-5.
  double worst_cell = 0.0;
  for (double r : {0.1, 0.25, 0.4}) {
    SphereCover cov, oct;
    sf.cover(c, r, cov);
    octree.cover(c, r, oct);
    const double exact = 4.0 / 3.0 * pi * r * r * r;
    for (int loc = 0; loc < 4; ++loc) {
      INFO("r = " << r << ", location " << loc);
      CHECK_THAT(cov.covered_cells(loc) * h3, WithinRel(exact, 1e-13));
      CHECK_THAT(oct.covered_cells(loc) * h3, WithinRel(exact, 2e-4));
      for (const auto& e : cov.at[static_cast<std::size_t>(loc)]) {
        CHECK(e.fraction > 0.0);
        CHECK(e.fraction <= 1.0);
        if (e.fraction < 1.0 && (&e - cov.at[static_cast<std::size_t>(loc)].data()) % 3 == 0) {
          // Every third cut control volume against the quadrature.
          const Vec3 m = c + e.arm, half = Vec3::Constant(0.5 * h);
          worst_cell =
              std::max(worst_cell, std::abs(e.fraction - quadrature_overlap(c, r, m - half, m + half) / h3));
        }
      }
    }
  }
  // Measured: 9.3e-14 of a cell (at r / h = 4; the inclusion-exclusion of 8 corner volumes of
  // up to a sphere's size cancels to a cell: the error grows like (r / h)^3 eps).
  INFO("worst cut-cell fraction error " << worst_cell);
  CHECK(worst_cell < 1e-12);
  // A 0/1 centre test would give a staircase volume; the overlap gives partial cells.
  SphereCover cov;
  sf.cover(c, 0.25, cov);
  int partial = 0;
  for (const auto& e : cov.at[cell_location]) partial += (e.fraction < 1.0);
  CHECK(partial > 100);
}

TEST_CASE("A sphere crossing periodic faces wraps, one touching a wall leaves the wall faces alone",
          "[coupling][solid-fraction]") {
  const cfd::MacGrid grid({8, 8, 8}, Vec3(1, 1, 1));
  const auto field = grid.make_field();
  const double r = 0.2, exact = 4.0 / 3.0 * pi * r * r * r, h3 = 1.0 / 512.0;
  {
    const SolidFraction sf(grid, {true, true, true});
    CHECK(sf.linear(3, 5, 7) == field.linear(3, 5, 7));
    CHECK(sf.linear(0, 0, 0) == field.linear(0, 0, 0));
    SphereCover cov;
    sf.cover(Vec3(0.05, 0.97, 0.5), r, cov);  // crosses x = 0 and y = 1
    for (int loc = 0; loc < 4; ++loc) CHECK_THAT(cov.covered_cells(loc) * h3, WithinRel(exact, 1e-13));
    for (const auto& e : cov.at[0]) {
      CHECK(e.q >= field.linear(0, 0, 0));
      CHECK(e.q <= field.linear(7, 7, 7));
      CHECK(e.arm.norm() < r + 1.0);  // minimum image: arms stay short
    }
  }
  {
    // Walls normal to z: a sphere resting on z = 0 covers no w face at k = 0.
    const SolidFraction sf(grid, {true, true, false});
    SphereCover cov;
    sf.cover(Vec3(0.5, 0.5, r + 1e-3), r, cov);
    for (const auto& e : cov.at[2]) CHECK(e.q >= field.linear(0, 0, 1));
    CHECK_THAT(cov.covered_cells(cell_location) * h3, WithinRel(exact, 1e-13));
  }
  const SolidFraction sf(grid, {true, true, true});
  SphereCover cov;
  CHECK_THROWS_WITH(sf.cover(Vec3(0.5, 0.5, 0.5), 0.6, cov),
                    "SolidFraction: diameter / periodic length = 1.2 is outside (0, 1)");
  CHECK_THROWS_WITH(sf.cover(Vec3(0.5, 0.5, 0.5), -1.0, cov),
                    "SolidFraction: radius = -1 is outside (0, inf)");
  CHECK_THROWS_WITH(SolidFraction(grid, {true, true, true}, {9}),
                    "SolidFraction: subdivision_levels = 9 is outside [0, 8]");
  CHECK_THROWS_WITH(SolidFraction(grid, {true, true, true}, {1, static_cast<OverlapMethod>(7)}),
                    "SolidFraction: method = 7 is outside {0 exact, 1 octree}");
}

TEST_CASE("Overlapping spheres accumulate into fraction fields clipped at one",
          "[coupling][solid-fraction]") {
  const cfd::MacGrid grid({8, 8, 8}, Vec3(1, 1, 1));
  const SolidFraction sf(grid, {true, true, true});
  std::array<Field3<double>, 4> f{grid.make_field(), grid.make_field(), grid.make_field(), grid.make_field()};
  SphereCover a, b;
  sf.cover(Vec3(0.5, 0.5, 0.5), 0.3, a);
  sf.cover(Vec3(0.55, 0.5, 0.5), 0.3, b);
  sf.accumulate(a, {&f[0], &f[1], &f[2], &f[3]});
  sf.accumulate(b, {&f[0], &f[1], &f[2], &f[3]});
  double maxv = 0.0, sum = 0.0;
  f[3].for_each_interior([&](Index i, Index j, Index k) {
    if (i < 8 && j < 8 && k < 8) {
      maxv = std::max(maxv, f[3](i, j, k));
      sum += f[3](i, j, k);
    }
  });
  CHECK(maxv == 1.0);
  CHECK(sum < a.covered_cells(3) + b.covered_cells(3));  // clipped where they overlap
}

TEST_CASE("A sphere far larger than a cell takes the exact box formula per control volume",
          "[coupling][solid-fraction]") {
  // r = 90 h: its corner lattice (182^3 corners) exceeds the shared scratch, so each cut control
  // volume is evaluated on its own; the covered volume is the sphere's all the same.
  const cfd::MacGrid grid({200, 200, 200}, Vec3(2.0, 2.0, 2.0));
  const SolidFraction sf(grid, {true, true, true});
  const double r = 0.9, h3 = 1e-6;
  SphereCover cov;
  sf.cover(Vec3(1.0012, 0.9987, 1.0003), r, cov, false);
  for (int loc = 0; loc < 3; ++loc)
    CHECK_THAT(cov.covered_cells(loc) * h3, WithinRel(4.0 / 3.0 * pi * r * r * r, 1e-12));
}
