// The sub-grid lubrication correction: closed forms, symmetry, cut-off and clamp, and the
// sphere-wall term against Brenner's (1961) exact series at small gaps.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/coupling.hpp"

using namespace proppant;
using namespace proppant::coupling;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Brenner (1961), Chem. Eng. Sci. 16:242-251, eq. (2.19): drag on a sphere moving normal to a
// plane wall, F = 6 pi mu a U lambda, with cosh(alpha) = h/a (h centre to wall):
// lambda = 4/3 sinh(alpha) sum_n n(n+1)/((2n-1)(2n+3)) *
//          [ (2 sinh((2n+1) alpha) + (2n+1) sinh(2 alpha)) / (4 sinh^2((n+1/2) alpha) - (2n+1)^2
//          sinh^2(alpha)) - 1 ].
double brenner(double h_over_a) {
  const double al = std::acosh(h_over_a);
  double s = 0.0;
  for (int n = 1; n < 2000; ++n) {
    const double dn = n;
    const double num = 2.0 * std::sinh((2 * dn + 1) * al) + (2 * dn + 1) * std::sinh(2 * al);
    const double den =
        4.0 * std::pow(std::sinh((dn + 0.5) * al), 2) - std::pow((2 * dn + 1) * std::sinh(al), 2);
    const double term = dn * (dn + 1) / ((2 * dn - 1) * (2 * dn + 3)) * (num / den - 1.0);
    s += term;
    if (std::abs(term) < 1e-16 * std::abs(s)) break;
  }
  return 4.0 / 3.0 * std::sinh(al) * s;
}
}  // namespace

TEST_CASE("Brenner's series reproduces the tabulated normal wall factors", "[coupling][lubrication]") {
  // shared/reference/wall_corrections.md: K = 11.459 at h/a = 1.1, 2.1255 at h/a = 2.
  CHECK_THAT(brenner(1.1), WithinRel(11.459, 2e-4));
  CHECK_THAT(brenner(2.0), WithinRel(2.1255, 2e-4));
}

TEST_CASE("The sphere-wall lubrication force is the small-gap limit of Brenner's exact drag",
          "[coupling][lubrication]") {
  // With an infinite cut-off the correction is 6 pi mu a^2 U / delta: Brenner's lambda times
  // 6 pi mu a U approaches it as the gap delta -> 0 (Cox & Brenner 1967: lambda = a/delta +
  // (1/5) ln(a/delta) + O(1)). Measured ratio 0.873, 0.981, 0.9977 at delta/a = 0.1, 0.01, 0.001.
  const double mu = 1e-3, a = 1e-3, U = 1e-3;
  const Lubrication lub({true, 1e9, 1e-9}, 1.0);
  double last = 1.0;
  for (double delta : {1e-1, 1e-2, 1e-3}) {
    const double f = lub.wall_force(mu, a, delta * a, Vec3::UnitZ(), Vec3(0, 0, -U)).z();
    const double exact = 6.0 * pi * mu * a * U * brenner(1.0 + delta);
    const double ratio = f / exact;
    INFO("delta/a = " << delta << ": lubrication / Brenner = " << ratio);
    CHECK(ratio < 1.0);  // the leading term alone underestimates
    CHECK(1.0 - ratio < last);
    last = 1.0 - ratio;
  }
  CHECK(last < 0.01);
}

TEST_CASE("Sphere-sphere lubrication has the closed form, is equal and opposite, and vanishes at the cut-off",
          "[coupling][lubrication]") {
  const double mu = 2e-3, h = 1e-4;
  const Lubrication lub({}, h);  // default: on, cut-off 2 cells, clamp 1e-3 a*
  CHECK(lub.enabled());
  CHECK(lub.cutoff_gap() == 2.0 * h);
  const double a1 = 2e-4, a2 = 3e-4, gap = 5e-5;
  const Vec3 sep(a1 + a2 + gap, 0, 0);
  const Vec3 v1(1e-3, 2e-3, 0), v2(-1e-3, 0, 5e-3);  // approaching along x, sliding in y, z
  const Vec3 f1 = lub.pair_force(mu, a1, a2, sep, v1, v2);
  const Vec3 f2 = lub.pair_force(mu, a2, a1, -sep, v2, v1);
  const double k = a1 * a2 / (a1 + a2);
  const double expect = 6.0 * pi * mu * k * k * (1.0 / gap - 1.0 / (2.0 * h)) * (-2e-3);
  CHECK_THAT(f1.x(), WithinRel(expect, 1e-14));
  CHECK(f1.x() < 0.0);   // pushes 1 away from the approaching 2
  CHECK(f1.y() == 0.0);  // tangential motion: the normal term gives nothing
  CHECK(f1.z() == 0.0);
  CHECK((f1 + f2).norm() <= 1e-15 * f1.norm());
  // Equal spheres: (3/2) pi mu a^2 / gap (Jeffrey 1982), here with the cut-off subtracted; also
  // Lethe's form 3/2 pi mu (d1 d2 / (d1 + d2))^2 (1/h - 1/h_max) with floating-point 3/2.
  const double a = 2e-4;
  const double c = lub.pair_coefficient(mu, a, a, gap);
  CHECK_THAT(c, WithinRel(1.5 * pi * mu * a * a * (1.0 / gap - 1.0 / (2.0 * h)), 1e-14));
  const double d = 2.0 * a;
  CHECK_THAT(c, WithinRel(3.0 / 2.0 * pi * mu * std::pow(d * d / (2 * d), 2) * (1.0 / gap - 1.0 / (2.0 * h)),
                          1e-14));
  // Continuous (zero) at the cut-off, zero beyond and in contact, clamped below h_min.
  CHECK_THAT(lub.pair_coefficient(mu, a, a, 2.0 * h * (1 - 1e-12)), WithinAbs(0.0, 1e-12 * c));
  CHECK(lub.pair_coefficient(mu, a, a, 2.0 * h) == 0.0);
  CHECK(lub.pair_coefficient(mu, a, a, -1e-6) == 0.0);
  CHECK(lub.pair_coefficient(mu, a, a, 1e-12) == lub.pair_coefficient(mu, a, a, 1e-3 * a));
  // Off: nothing.
  const Lubrication off({false}, h);
  CHECK(off.pair_force(mu, a1, a2, sep, v1, v2).isZero(0.0));
  CHECK(off.wall_force(mu, a, gap, Vec3::UnitZ(), Vec3(0, 0, -1)).isZero(0.0));
}

TEST_CASE("Sphere-wall lubrication opposes the approach and follows a moving wall",
          "[coupling][lubrication]") {
  const double mu = 1e-3, h = 1e-4, a = 3e-4, gap = 2e-5;
  const Lubrication lub({}, h);
  const Vec3 n = Vec3(0, 1, 1).normalized();
  const Vec3 f = lub.wall_force(mu, a, gap, n, -1e-3 * n);
  CHECK_THAT(f.dot(n), WithinRel(6.0 * pi * mu * a * a * (1.0 / gap - 1.0 / (2.0 * h)) * 1e-3, 1e-14));
  // A wall moving with the sphere: no squeeze, no force.
  CHECK(lub.wall_force(mu, a, gap, n, -1e-3 * n, -1e-3 * n).norm() == 0.0);
}

TEST_CASE("Lubrication parameters are validated", "[coupling][lubrication][errors]") {
  CHECK_THROWS_WITH(Lubrication({true, -1.0}, 1e-4), "Lubrication: cutoff_cells = -1 is outside [0, inf)");
  CHECK_THROWS_WITH(Lubrication({true, 0.0}, 1e-4),
                    "Lubrication: cutoff_cells = 0 is outside (0, inf) when cutoff_radii = 0");
  CHECK_THROWS_WITH(Lubrication({true, 2.0, 1e-3, -0.1}, 1e-4),
                    "Lubrication: cutoff_radii = -0.1 is outside [0, inf)");
  CHECK_THROWS_WITH(Lubrication({true, 2.0, 1e-3, 0.0, -1.0}, 1e-4),
                    "Lubrication: resolved_offset_cells = -1 is outside [0, inf)");
  CHECK_THROWS_WITH(Lubrication({true, 2.0, 0.0}, 1e-4),
                    "Lubrication: min_gap_fraction = 0 is outside (0, 1)");
  CHECK_THROWS_WITH(Lubrication({}, 0.0), "Lubrication: grid_spacing = 0 is outside (0, inf)");
}

TEST_CASE(
    "The held lubrication force is the damper integrated over the interval: never reverses the approach",
    "[coupling][lubrication]") {
  // A resolved solver holds the force over a fluid step of DEM sub-steps. Reference: the exact
  // solution of m dv/dt = -c v over dt, impulse m v0 (1 - exp(-c dt / m)). The plain damper held
  // over dt (explicit Euler) gives v1 = v0 (1 - c dt / m): for c dt / m > 2 the relative velocity
  // grows in magnitude each step and flips sign (the 2 mm glass sphere on a floor of
  // tests/solver/touching.test.cpp: c dt / m ~ 90).
  const double mu = 0.05, h = 5e-4, a = 1e-3, gap = 1e-6, dt = 1e-3;
  const double m = 2500.0 * 4.0 / 3.0 * pi * a * a * a;
  const Lubrication lub({}, h);
  const Vec3 n = Vec3::UnitZ(), v = Vec3(0, 0, -1e-3);
  const double c = lub.wall_coefficient(mu, a, gap);
  REQUIRE(c * dt / m > 50.0);
  const Vec3 plain = lub.wall_force(mu, a, gap, n, v);
  const Vec3 held = lub.held_wall_force(mu, a, gap, n, v, 1.0 / m, dt);
  // Impulse of the exact damper; the held force never stops more than the approach itself.
  CHECK_THAT(held.z() * dt, WithinRel(m * 1e-3 * -std::expm1(-c * dt / m), 1e-12));
  CHECK(held.z() * dt <= m * 1e-3 * (1.0 + 1e-12));
  CHECK(plain.z() * dt > 50.0 * m * 1e-3);  // the plain force would reverse it 50-fold
  // The soft limit c dt / m -> 0 gives back the plain force, and a fixed body (1/m = 0) too.
  const double tiny = 1e-12;  // c tiny / m ~ 9e-8: relative difference ~ x / 2
  CHECK_THAT(lub.held_wall_force(mu, a, gap, n, v, 1.0 / m, tiny).z(), WithinRel(plain.z(), 1e-6));
  CHECK(lub.held_wall_force(mu, a, gap, n, v, 0.0, dt).z() == plain.z());
  // The pair: reduced mass, equal and opposite, along the line of centres.
  const Vec3 sep(2.0 * a + gap, 0, 0), v1(1e-3, 0, 0), v2(-1e-3, 0, 0);
  const Vec3 f1 = lub.held_pair_force(mu, a, a, sep, v1, v2, 1.0 / m, 1.0 / m, dt);
  const Vec3 f2 = lub.held_pair_force(mu, a, a, -sep, v2, v1, 1.0 / m, 1.0 / m, dt);
  CHECK(f1.x() == -f2.x());
  const double cp = lub.pair_coefficient(mu, a, a, gap), closing = 2e-3;
  CHECK_THAT(-f1.x() * dt, WithinRel(0.5 * m * closing * -std::expm1(-cp * dt / (0.5 * m)), 1e-12));
  CHECK(-f1.x() * dt <= 0.5 * m * closing * (1.0 + 1e-12));
}

TEST_CASE("The resolved-offset form subtracts the exact force at the widened gap and vanishes at the cut-off",
          "[coupling][lubrication]") {
  // F = 6 pi mu k^2 (f(h) - f(h_c)), f(x) = 1/x - 1/(x + delta): the exact leading-term force less
  // the one at the gap widened by delta (what the grid resolves), docs/coupling.md.
  const double mu = 1e-3, h = 1e-4, a = 4e-4, delta = 0.45 * h, hc = 3.0 * h;
  const Lubrication lub({true, 3.0, 1e-3, 0.0, 0.45}, h);
  CHECK(lub.cutoff_gap() == 3.0 * h);
  const auto f = [&](double x) { return 1.0 / x - 1.0 / (x + delta); };
  for (const double gap : {1e-6, 2e-5, 1e-4, 2.9e-4}) {
    const double expect = 6.0 * pi * mu * a * a * (f(std::max(gap, 1e-3 * a)) - f(hc));
    CHECK_THAT(lub.wall_coefficient(mu, a, gap), WithinRel(expect, 1e-13));
    const double k = 0.5 * a;  // equal spheres
    CHECK_THAT(lub.pair_coefficient(mu, a, a, gap),
               WithinRel(6.0 * pi * mu * k * k * (f(std::max(gap, 1e-3 * a)) - f(hc)), 1e-13));
  }
  CHECK_THAT(lub.wall_coefficient(mu, a, hc * (1 - 1e-12)),
             WithinAbs(0.0, 1e-9 * lub.wall_coefficient(mu, a, h)));
  CHECK(lub.wall_coefficient(mu, a, hc) == 0.0);
  // delta -> inf gives back the classic form (delta = 0 stands for it).
  const Lubrication wide({true, 3.0, 1e-3, 0.0, 1e9}, h), classic({true, 3.0, 1e-3, 0.0, 0.0}, h);
  CHECK_THAT(wide.wall_coefficient(mu, a, 2e-5), WithinRel(classic.wall_coefficient(mu, a, 2e-5), 1e-6));
  CHECK_THAT(classic.wall_coefficient(mu, a, 2e-5),
             WithinRel(6.0 * pi * mu * a * a * (1 / 2e-5 - 1 / hc), 1e-14));
  // The smaller the offset, the more of the force the grid is taken to resolve.
  CHECK(lub.wall_coefficient(mu, a, 2e-5) < classic.wall_coefficient(mu, a, 2e-5));
}

TEST_CASE("A cut-off in radii scales with the sphere, and the schemes get their calibrated corrections",
          "[coupling][lubrication]") {
  const double mu = 1e-3, h = 1e-4;
  const Lubrication lub({true, 0.0, 1e-3, 0.4, 0.0}, h);
  CHECK(lub.cutoff_gap(5e-4) == 0.4 * 5e-4);
  CHECK(lub.wall_coefficient(mu, 5e-4, 1.99e-4) > 0.0);
  CHECK(lub.wall_coefficient(mu, 2.5e-4, 1.01e-4) == 0.0);  // beyond 0.4 a of the smaller sphere
  CHECK_THAT(lub.wall_coefficient(mu, 5e-4, 1e-4),
             WithinRel(6.0 * pi * mu * 25e-8 * (1.0 / 1e-4 - 1.0 / 2e-4), 1e-14));
  // pairs: the cut-off is 0.4 a*, a* = 2 a1 a2 / (a1 + a2)
  const double a1 = 2e-4, a2 = 6e-4, astar = 2 * a1 * a2 / (a1 + a2);
  CHECK(lub.pair_coefficient(mu, a1, a2, 0.399 * astar) > 0.0);
  CHECK(lub.pair_coefficient(mu, a1, a2, 0.401 * astar) == 0.0);
  // calibrated_lubrication<Scheme>(): docs/coupling.md, "Lubrication below the grid".
  constexpr LubricationParams fd = calibrated_lubrication<FictitiousDomain<WithRotation>>();
  CHECK(fd.cutoff_cells == 2.5);
  CHECK(fd.resolved_offset_cells == 0.55);
  CHECK(calibrated_lubrication<FictitiousDomain<WithoutRotation>>().resolved_offset_cells == 0.55);
  constexpr LubricationParams df = calibrated_lubrication<DirectForcing<>>();
  CHECK(df.cutoff_cells == 0.0);
  CHECK(df.cutoff_radii == 0.4);
  CHECK(df.resolved_offset_cells == 0.0);
  CHECK(df.enabled);
  CHECK(fd.enabled);
}
