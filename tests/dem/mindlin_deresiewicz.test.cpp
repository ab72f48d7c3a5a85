// The Mindlin-Deresiewicz tangential policy (HertzMindlinDeresiewicz, issue 10 DEM item 5):
// its force-displacement law against the closed-form Mindlin-Deresiewicz curves at constant
// normal force (Mindlin & Deresiewicz 1953; Thornton 1991): virgin loading
//   T(u) = mu N (1 - (1 - u/u*)^(3/2)),  u* = 3 mu N / (16 G* a),  a = sqrt(R* delta),
// unloading from (u_r, T_r) on the Masing curve
//   T(u) = T_r - 2 mu N (1 - (1 - (u_r - u)/(2 u*))^(3/2)),
// and the closed symmetric loop. The increments use the stiffness of the start of the step
// (explicit), so the error is first order in the step; the tests check the order too.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>

#include "proppant/dem.hpp"
#include "proppant/dem/validation/chung_ooi.hpp"

using namespace proppant;
using namespace proppant::dem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
struct Setup {
  Material m{7.0e10, 0.3, 2700, 1.0, 0.3};  // e = 1: no damping, so F_t is the MD spring alone
  PairMaterial pm = pair_material(m, std::nullopt);
  double R = 0.01, delta = 1e-6;
  double a = std::sqrt(R * delta);
  double N = 4.0 / 3.0 * pm.effective_youngs_modulus * a * delta;
  double mu = 0.3;
  double ustar = 3 * mu * N / (16 * pm.effective_shear_modulus * a);
  ContactKinematics kin(double vt) const {
    ContactKinematics k;
    k.normal = Vec3::UnitZ();
    k.overlap = delta;
    k.normal_velocity = 0;
    k.tangential_velocity = Vec3(vt, 0, 0);
    k.effective_radius = R;
    k.effective_mass = 1.0;
    return k;
  }
};

double virgin(const Setup& s, double u) { return s.mu * s.N * (1 - std::pow(1 - u / s.ustar, 1.5)); }

// Loads to u_end in `steps` equal slip increments; returns the largest |T - T_MD| / (mu N).
double loading_error(int steps, double u_end) {
  const Setup s;
  const HertzMindlinDeresiewicz law;
  Vec3 h = Vec3::Zero();
  const double dt = 1e-6, vt = u_end / (steps * dt);
  double worst = 0;
  for (int k = 1; k <= steps; ++k) {
    const Vec3 f = law.force(s.pm, s.kin(vt), h, dt);
    worst = std::max(worst, std::abs(-f.x() - virgin(s, k * vt * dt)) / (s.mu * s.N));
  }
  return worst;
}
}  // namespace

TEST_CASE("Mindlin-Deresiewicz: virgin loading follows the closed-form curve, first order in the step",
          "[dem][contact][mindlin_deresiewicz]") {
  const Setup s;
  REQUIRE(s.ustar > 0);
  // up to 0.95 u* (T = 0.989 mu N); the curve's slope 8 G* a (1 - T/(mu N))^(1/3) stays finite
  const double e1 = loading_error(500, 0.95 * s.ustar), e2 = loading_error(1000, 0.95 * s.ustar);
  INFO("errors " << e1 << " " << e2);
  CHECK(e2 < 5e-4);  // measured 2.6e-4 (500 steps: 5.2e-4)
  CHECK_THAT(std::log2(e1 / e2), WithinAbs(1.0, 0.15));
  // initial stiffness: the first increment is 8 G* a du, the default law's k_t
  const HertzMindlinDeresiewicz law;
  Vec3 h = Vec3::Zero();
  const double du = 1e-4 * s.ustar;
  const Vec3 f = law.force(s.pm, s.kin(du / 1e-6), h, 1e-6);
  CHECK_THAT(-f.x(), WithinRel(8 * s.pm.effective_shear_modulus * s.a * du, 1e-12));
  // past u* the force is capped at mu N (gross slip)
  Vec3 g = Vec3::Zero();
  Vec3 last;
  for (int k = 0; k < 1200; ++k) last = law.force(s.pm, s.kin(1.2 * s.ustar / 1200 / 1e-6), g, 1e-6);
  CHECK_THAT(-last.x(), WithinRel(s.mu * s.N, 1e-12));
}

TEST_CASE("Mindlin-Deresiewicz: unloading follows Masing's curve and a symmetric cycle closes",
          "[dem][contact][mindlin_deresiewicz]") {
  const Setup s;
  const HertzMindlinDeresiewicz law;
  const int n = 2000;
  const double dt = 1e-6, ur = 0.6 * s.ustar, vt = ur / (n * dt);
  Vec3 h = Vec3::Zero();
  double t = 0;
  for (int k = 0; k < n; ++k) t = -law.force(s.pm, s.kin(vt), h, dt).x();
  const double tr = virgin(s, ur);
  CHECK_THAT(t, WithinAbs(tr, 3e-4 * s.mu * s.N));  // measured 6.5e-5
  double worst = 0;
  for (int k = 1; k <= 2 * n; ++k) {  // back to -u_r
    t = -law.force(s.pm, s.kin(-vt), h, dt).x();
    const double u = ur - k * vt * dt;
    const double masing = tr - 2 * s.mu * s.N * (1 - std::pow(1 - (ur - u) / (2 * s.ustar), 1.5));
    worst = std::max(worst, std::abs(t - masing) / (s.mu * s.N));
  }
  INFO("largest deviation from Masing's unloading curve " << worst);
  CHECK(worst < 3e-4);                               // measured 6.5e-5
  CHECK_THAT(t, WithinAbs(-tr, 3e-4 * s.mu * s.N));  // the mirror point (measured 3e-9)
  for (int k = 0; k < 2 * n; ++k) t = -law.force(s.pm, s.kin(vt), h, dt).x();  // reload to +u_r
  CHECK_THAT(t, WithinAbs(tr, 3e-4 * s.mu * s.N));                             // the loop closes
  // hysteresis: unloaded back to u = 0, MD leaves T_r - 2 mu N (1 - (1 - u_r/(2 u*))^(3/2)) < 0;
  // the default law's linear spring (8 G* a, below the cap here: 0.9 mu N at u_r) gives 0
  Vec3 g = Vec3::Zero(), g2 = Vec3::Zero();
  const HertzMindlin linear;
  double tl = 0;
  for (int k = 0; k < n; ++k) {
    law.force(s.pm, s.kin(vt), g, dt);
    linear.force(s.pm, s.kin(vt), g2, dt);
  }
  for (int k = 0; k < n; ++k) {
    t = -law.force(s.pm, s.kin(-vt), g, dt).x();
    tl = -linear.force(s.pm, s.kin(-vt), g2, dt).x();
  }
  CHECK_THAT(t,
             WithinAbs(tr - 2 * s.mu * s.N * (1 - std::pow(1 - ur / (2 * s.ustar), 1.5)), 3e-4 * s.mu * s.N));
  CHECK_THAT(tl, WithinAbs(0.0, 1e-9 * s.mu * s.N));
  CHECK(t < -0.05 * s.mu * s.N);
}

TEST_CASE(
    "Mindlin-Deresiewicz: the normal force equals HertzMindlin's, and an impact conserves energy at e = 1",
    "[dem][contact][mindlin_deresiewicz]") {
  namespace co = proppant::dem::chung_ooi;
  const Material m = co::with(co::aluminium_oxide(), 1.0, 0.092);
  const Vec3 v0(3.9 * std::sin(0.3), 0, -3.9 * std::cos(0.3));
  const auto a = co::sphere_on_plane<HertzMindlin>(co::Body{m, 0.0025, Vec3(0, 0, -3.9), Vec3::Zero()});
  const auto b =
      co::sphere_on_plane<HertzMindlinDeresiewicz>(co::Body{m, 0.0025, Vec3(0, 0, -3.9), Vec3::Zero()});
  CHECK(a.velocity_a.z() == b.velocity_a.z());  // head-on: no tangential force, same normal law
  CHECK(a.max_overlap == b.max_overlap);
  // oblique, elastic: MD loses energy only in micro-slip hysteresis and gross slip, never gains
  const auto c = co::sphere_on_plane<HertzMindlinDeresiewicz>(co::Body{m, 0.0025, v0, Vec3::Zero()});
  CHECK(c.energy_after <= c.energy_before * (1 + 1e-9));
  CHECK(c.energy_after > 0.9 * c.energy_before);
  // the pair pass runs it too (one contact per lane): two spheres, oblique, momentum conserved
  const Material al = co::with(co::aluminium_alloy(), 0.5, 0.4);
  const co::Body p{al, 0.1, Vec3(0.2, 0.05, 0), Vec3(0, 0, 2.0)}, q{al, 0.1, Vec3(-0.2, 0, 0), Vec3::Zero()};
  const auto r = co::sphere_on_sphere<HertzMindlinDeresiewicz>(p, q);
  CHECK(r.max_overlap > 0);
  CHECK((r.momentum_after - r.momentum_before).norm() <= 1e-12 * r.momentum_before.norm() + 1e-15);
  CHECK(std::abs(r.velocity_a.y() - 0.05) > 1e-4);  // a tangential force acted
  CHECK(r.energy_after < r.energy_before);
}

TEST_CASE("Mindlin-Deresiewicz: a tangential increment below mu dN adds no slip (full stiffness 8 G* a)",
          "[dem][contact][mindlin_deresiewicz]") {
  // Mindlin & Deresiewicz for oblique loading: while |dT| < mu dN the slip annulus does not
  // grow, so even on the reduced part of the virgin curve (T = 0.9 mu N) the increment is
  // 8 G* a du (Thornton 1991: theta = 1); with dN = 0 it is 8 G* a theta du, theta < 1.
  const Setup s;
  const HertzMindlinDeresiewicz law;
  const double dt = 1e-6, n = 3000, u1 = s.ustar * (1 - std::pow(0.1, 2.0 / 3.0));  // T(u1) = 0.9 mu N
  Vec3 h = Vec3::Zero();
  double t = 0;
  for (int k = 0; k < n; ++k) t = -law.force(s.pm, s.kin(u1 / (n * dt)), h, dt).x();
  REQUIRE_THAT(t, WithinAbs(0.9 * s.mu * s.N, 1e-3 * s.mu * s.N));
  const double du = 1e-6 * s.ustar, st = 8 * s.pm.effective_shear_modulus * s.a;
  // approach velocity such that mu dN = mu 2 E* a (-v_n) dt = 2 (8 G* a du)
  auto k = s.kin(du / dt);
  k.normal_velocity = -2 * st * du / (s.mu * 2 * s.pm.effective_youngs_modulus * s.a * dt);
  Vec3 h1 = h;
  const double t1 = -law.force(s.pm, k, h1, dt).x();
  CHECK_THAT(t1 - t, WithinRel(st * du, 1e-6));
  // the same increment at constant N: reduced stiffness theta = (1 - 0.9)^(1/3) (explicit: T of the step
  // start)
  Vec3 h2 = h;
  const double t2 = -law.force(s.pm, s.kin(du / dt), h2, dt).x();
  CHECK_THAT(t2 - t, WithinRel(st * du * std::cbrt(1 - t / (s.mu * s.N)), 1e-6));
}
