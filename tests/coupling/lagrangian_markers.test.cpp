// Lagrangian markers on a retracted sphere: counts, volumes, and how evenly the spiral covers it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "proppant/coupling/lagrangian_markers.hpp"

using namespace proppant;
using namespace proppant::coupling;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("Marker counts follow one marker per h^3 of shell, Uhlmann's count plus one without retraction",
          "[coupling][markers]") {
  // Uhlmann (2005) / IAMReX count from the area, N = floor(4 pi (R/h)^2): 804 at D/h = 16, 50 at
  // D/h = 4; the shell volume 4 pi h (R^2 + h^2/12) rounded gives one more (805, 51).
  CHECK(static_cast<int>(4.0 * pi * 64.0) == 804);
  CHECK(make_marker_shell(8.0, 1.0, 0.0).count() == 805);
  CHECK(make_marker_shell(2.0, 1.0, 0.0).count() == 51);
  // Retracted by 0.3 h: R_L = 7.7 h, N = round(4 pi (7.7^2 + 1/12)) = 746.
  const MarkerShell s = make_marker_shell(8e-3, 1e-3, 0.3);
  CHECK(s.count() == 746);
  CHECK_THAT(s.marker_radius, WithinRel(7.7e-3, 1e-14));
  // The markers' volumes fill the shell of thickness h about R_L.
  const double shell = 4.0 * pi / 3.0 * (std::pow(8.2e-3, 3) - std::pow(7.2e-3, 3));
  CHECK_THAT(s.marker_volume * static_cast<double>(s.count()), WithinRel(shell, 1e-12));
  CHECK_THAT(s.marker_volume, WithinRel(1e-9, 0.01));  // about h^3
}

TEST_CASE("Spiral markers are unit directions spread evenly over the sphere", "[coupling][markers]") {
  for (double r_over_h : {2.0, 4.0, 8.0, 16.0}) {
    const MarkerShell s = make_marker_shell(r_over_h, 1.0, 0.3);
    const auto n = static_cast<double>(s.count());
    Vec3 m1 = Vec3::Zero();
    Mat3 m2 = Mat3::Zero();
    for (const auto& d : s.direction) {
      CHECK_THAT(d.norm(), WithinAbs(1.0, 1e-14));
      m1 += d;
      m2 += d * d.transpose();
    }
    INFO("R/h = " << r_over_h << ", N = " << s.count());
    // Quadrature of the sphere: mean direction 0, mean n n^T = I/3 (first-order accurate in 1/N).
    CHECK(m1.norm() / n < 2.0 / n + 1e-3);
    CHECK((m2 / n - Mat3::Identity() / 3.0).cwiseAbs().maxCoeff() < 3.0 / n);
    // Even spacing: every marker's nearest neighbour lies between 0.5 and 1.6 of the mean spacing
    // sqrt(4 pi / N) on the unit sphere.
    const double mean = std::sqrt(4.0 * pi / n);
    double dmin = 1e9, dmax = 0.0;
    for (std::size_t a = 0; a < s.direction.size(); ++a) {
      double nearest = 1e9;
      for (std::size_t b = 0; b < s.direction.size(); ++b)
        if (a != b) nearest = std::min(nearest, (s.direction[a] - s.direction[b]).norm());
      dmin = std::min(dmin, nearest);
      dmax = std::max(dmax, nearest);
    }
    INFO("nearest-neighbour spacing / mean: " << dmin / mean << " .. " << dmax / mean);
    CHECK(dmin / mean > 0.5);  // measured 0.56-0.57 (next to the poles), max 1.04-1.07
    CHECK(dmax / mean < 1.6);
  }
}

TEST_CASE("Marker shells reject spheres too small for their grid", "[coupling][markers]") {
  CHECK_THROWS_WITH(
      make_marker_shell(0.7, 1.0, 0.3),
      "make_marker_shell: radius / spacing = 0.7 is outside (0.8, inf) (the marker shell needs R_L > h/2)");
  CHECK_THROWS_WITH(make_marker_shell(4.0, 1.0, 1.5),
                    "make_marker_shell: retraction = 1.5 is outside [0, 1]");
  CHECK_THROWS_WITH(make_marker_shell(-1.0, 1.0), "make_marker_shell: radius = -1 is outside (0, inf)");
}
