// Sphere-cell overlap on the MAC grid against exact volumes (plane cuts, octants, caps, whole
// spheres), per staggered location, with periodic wrap and wall faces.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/coupling/solid_fraction.hpp"

using namespace proppant;
using namespace proppant::coupling;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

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

TEST_CASE("Covered fractions at every MAC location add up to the sphere volume",
          "[coupling][solid-fraction]") {
  const cfd::MacGrid grid({16, 16, 16}, Vec3(1.6, 1.6, 1.6), Vec3(-0.1, 0.2, 0.0));
  const SolidFraction sf(grid, {true, true, true});
  const Vec3 c(0.6123, 0.9871, 0.7345);
  const double h3 = 0.001;
  // 2, 5 and 8 cells per diameter; measured errors at the default 1 level are below 7.1e-5.
  for (double r : {0.1, 0.25, 0.4}) {
    SphereCover cov;
    sf.cover(c, r, cov);
    const double exact = 4.0 / 3.0 * pi * r * r * r;
    for (int loc = 0; loc < 4; ++loc) {
      INFO("r = " << r << ", location " << loc);
      CHECK_THAT(cov.covered_cells(loc) * h3, WithinRel(exact, 2e-4));
      for (const auto& e : cov.at[static_cast<std::size_t>(loc)]) {
        CHECK(e.fraction > 0.0);
        CHECK(e.fraction <= 1.0);
      }
    }
  }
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
    for (int loc = 0; loc < 4; ++loc) CHECK_THAT(cov.covered_cells(loc) * h3, WithinRel(exact, 2e-4));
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
    CHECK_THAT(cov.covered_cells(cell_location) * h3, WithinRel(exact, 2e-4));
  }
  const SolidFraction sf(grid, {true, true, true});
  SphereCover cov;
  CHECK_THROWS_WITH(sf.cover(Vec3(0.5, 0.5, 0.5), 0.6, cov),
                    "SolidFraction: diameter / periodic length = 1.2 is outside (0, 1)");
  CHECK_THROWS_WITH(sf.cover(Vec3(0.5, 0.5, 0.5), -1.0, cov),
                    "SolidFraction: radius = -1 is outside (0, inf)");
  CHECK_THROWS_WITH(SolidFraction(grid, {true, true, true}, {9}),
                    "SolidFraction: subdivision_levels = 9 is outside [0, 8]");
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
