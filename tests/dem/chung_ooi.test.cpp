// Chung & Ooi (2011) DEM impact benchmarks, tests 1-8, against Hertz theory and the rigid-body
// impulse solution (see ../shared/reference/chung_ooi_2011_dem_benchmarks.md). Tolerances: the
// reference table prints 4 significant digits and the paper's curves follow theory within
// 0.5 %, so 1 % is the acceptance bound; dt = t_c/1000 makes the time-discretisation
// error (O(dt^2) for the peaks, O(dt^2) for the zero-crossing interpolation) far below it.
#include <catch2/catch.hpp>

#include "proppant/dem/validation/chung_ooi.hpp"

namespace chung_ooi = proppant::dem::chung_ooi;

using namespace proppant;
using namespace proppant::dem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using chung_ooi::Body;

namespace {
struct Row {
  const char* name;
  Material material;
  double radius, speed;
  double max_overlap, max_force, contact_time;  // reference table values
};
}  // namespace

TEST_CASE("Chung-Ooi test 1: head-on impact of identical spheres matches Hertz overlap, force and duration",
          "[dem][contact][chung_ooi]") {
  // Reference table, test 1: v = +-10 m/s, R = 0.01 m, elastic, mu = 0.35.
  const Row rows[] = {
      {"glass", chung_ooi::with(chung_ooi::glass(), 1.0, 0.35), 0.01, 10.0, 274.1e-6, 10.70e3, 40.34e-6},
      {"limestone", chung_ooi::with(chung_ooi::limestone(), 1.0, 0.35), 0.01, 10.0, 368.3e-6, 7.108e3,
       54.2e-6}};
  for (const auto& row : rows) {
    INFO(row.name);
    const Body a{row.material, row.radius, Vec3(row.speed, 0, 0), Vec3::Zero()};
    const Body b{row.material, row.radius, Vec3(-row.speed, 0, 0), Vec3::Zero()};
    const auto r = chung_ooi::sphere_on_sphere(a, b);
    CHECK_THAT(r.max_overlap, WithinRel(row.max_overlap, 0.01));
    CHECK_THAT(r.max_normal_force, WithinRel(row.max_force, 0.01));
    CHECK_THAT(r.contact_time, WithinRel(row.contact_time, 0.01));
    // elastic: restitution 1
    CHECK_THAT(-r.velocity_a.x() / row.speed, WithinRel(1.0, 1e-4));
  }
}

TEST_CASE("Chung-Ooi test 2: sphere on a rigid plane matches Hertz overlap, force and duration",
          "[dem][contact][chung_ooi]") {
  const Row rows[] = {{"Al alloy", chung_ooi::aluminium_alloy(), 0.1, 0.2, 49.72e-6, 11.37e3, 731.7e-6},
                      {"Mg alloy", chung_ooi::magnesium_alloy(), 0.1, 0.2, 52.12e-6, 7.233e3, 767.1e-6}};
  for (const auto& row : rows) {
    INFO(row.name);
    const auto r =
        chung_ooi::sphere_on_plane(Body{row.material, row.radius, Vec3(0, 0, -row.speed), Vec3::Zero()});
    CHECK_THAT(r.max_overlap, WithinRel(row.max_overlap, 0.01));
    CHECK_THAT(r.max_normal_force, WithinRel(row.max_force, 0.01));
    CHECK_THAT(r.contact_time, WithinRel(row.contact_time, 0.01));
    CHECK_THAT(r.velocity_a.z() / row.speed, WithinRel(1.0, 1e-4));
  }
}

TEST_CASE("Chung-Ooi test 3: rebound restitution equals the input restitution, and the clamped values",
          "[dem][contact][chung_ooi]") {
  // Hertz peaks (table): Al oxide 8.089 um, 615.4 N, 6.105 us; cast iron 17.19 um, 506.8 N, 12.97 us.
  const Row rows[] = {{"Al oxide", chung_ooi::aluminium_oxide(), 0.0025, 3.9, 8.089e-6, 615.4, 6.105e-6},
                      {"cast iron", chung_ooi::cast_iron(), 0.0025, 3.9, 17.19e-6, 506.8, 12.97e-6}};
  for (const auto& row : rows) {
    INFO(row.name);
    const auto el =
        chung_ooi::sphere_on_plane(Body{row.material, row.radius, Vec3(0, 0, -row.speed), Vec3::Zero()});
    CHECK_THAT(el.max_overlap, WithinRel(row.max_overlap, 0.01));
    CHECK_THAT(el.max_normal_force, WithinRel(row.max_force, 0.01));
    CHECK_THAT(el.contact_time, WithinRel(row.contact_time, 0.01));
    for (double e : {0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0}) {
      INFO("e = " << e);
      const Body b{chung_ooi::with(row.material, e, 0.0), row.radius, Vec3(0, 0, -row.speed), Vec3::Zero()};
      const auto r = chung_ooi::sphere_on_plane(b);
      CHECK_THAT(r.velocity_a.z() / row.speed, WithinRel(e, 0.01));
    }
    // Clamped normal force (F_n >= 0): reference values 0.2 -> 0.325, 0.5 -> 0.550, 0.9 -> 0.902
    // (3 digits printed: 1 % bound).
    const std::pair<double, double> clamped[] = {{0.2, 0.325}, {0.5, 0.550}, {0.9, 0.902}};
    for (auto [e, out] : clamped) {
      INFO("clamped e = " << e);
      const Body b{chung_ooi::with(row.material, e, 0.0), row.radius, Vec3(0, 0, -row.speed), Vec3::Zero()};
      const auto r = chung_ooi::sphere_on_plane(b, {.normal_force = NormalForce::clamp_at_zero});
      CHECK_THAT(r.velocity_a.z() / row.speed, WithinRel(out, 0.01));
    }
  }
}

TEST_CASE(
    "Chung-Ooi test 4: oblique impacts in the sliding regime match tangential restitution, spin and "
    "rebound angle",
    "[dem][contact][chung_ooi]") {
  // Table (Al oxide): theta, e_t, |w'|, rebound angle of the contact point.
  const double table[][4] = {{35, 0.7398, 581.9, 3.66},  {40, 0.7829, 544.2, 11.62},
                             {45, 0.8178, 502.3, 20.30}, {50, 0.8471, 456.7, 29.49},
                             {60, 0.8948, 355.2, 48.16}, {70, 0.9337, 243.0, 65.09},
                             {80, 0.9679, 123.4, 78.98}, {85, 0.9841, 61.9, 84.81}};
  const double R = 0.0025, v = 3.9, mu = 0.092, e = 0.98;
  for (const Material& m0 : {chung_ooi::aluminium_oxide(), chung_ooi::aluminium_alloy_test4()}) {
    const Material m = chung_ooi::with(m0, e, mu);
    for (const auto& row : table) {
      INFO("E = " << m.youngs_modulus << ", theta = " << row[0]);
      const double th = row[0] * pi / 180.0;
      const Vec3 v0(v * std::sin(th), 0, -v * std::cos(th));
      const auto r = chung_ooi::sphere_on_plane(Body{m, R, v0, Vec3::Zero()});
      const double et = r.velocity_a.x() / v0.x();
      const double spin = std::abs(r.angular_velocity_a.y());
      // contact point (at -R z) velocity: v + w x (-R e_z)
      const Vec3 vcp = r.velocity_a + r.angular_velocity_a.cross(Vec3(0, 0, -R));
      const double angle = std::atan2(vcp.x(), vcp.z()) * 180.0 / pi;
      CHECK_THAT(et, WithinRel(row[1], 0.01));
      CHECK_THAT(spin, WithinRel(row[2], 0.01));
      // The rebound angle is a small difference at 35 deg (3.66 deg from tan = 0.7002 - 0.6440):
      // 1 % of the angle there is 0.04 deg; we hold all angles to 1 % of the value.
      CHECK_THAT(angle, WithinRel(row[3], 0.01));
    }
  }
}

namespace {
// Compare a simulated impact against the rigid-body sliding solution.
void check_sliding(const chung_ooi::ImpactResult& r, const chung_ooi::RigidBodyOutcome& rb, double vscale,
                   double wscale, bool has_b) {
  REQUIRE(rb.slides);
  for (int k = 0; k < 3; ++k) {
    CHECK_THAT(r.velocity_a[k], WithinAbs(rb.velocity_a[k], 0.01 * vscale));
    CHECK_THAT(r.angular_velocity_a[k], WithinAbs(rb.angular_velocity_a[k], 0.01 * wscale));
    if (has_b) {
      CHECK_THAT(r.velocity_b[k], WithinAbs(rb.velocity_b[k], 0.01 * vscale));
      CHECK_THAT(r.angular_velocity_b[k], WithinAbs(rb.angular_velocity_b[k], 0.01 * wscale));
    }
  }
}
}  // namespace

TEST_CASE(
    "Chung-Ooi test 5: constant normal, varying tangential velocity follows the rigid-body sliding limit",
    "[dem][contact][chung_ooi]") {
  // Vn = 5 m/s, R = 1e-5 m, mu = 0.3, e = 1: sliding for Vt / Vn >= 3.5 mu (1 + e) = 2.1.
  const double R = 1e-5, vn = 5.0, mu = 0.3, e = 1.0;
  for (const Material& m0 : {chung_ooi::steel(), chung_ooi::polyethylene()}) {
    const Material m = chung_ooi::with(m0, e, mu);
    const Body b0{m, R, Vec3::Zero(), Vec3::Zero()};
    for (double vt : {12.0, 20.0, 40.0, 70.0}) {
      INFO("E = " << m.youngs_modulus << ", Vt = " << vt);
      const Body b{m, R, Vec3(vt, 0, -vn), Vec3::Zero()};
      const auto r = chung_ooi::sphere_on_plane(b);
      const auto rb = chung_ooi::rigid_body_sliding(Vec3::UnitZ(), e, mu, 1.0 / chung_ooi::sphere_mass(b0),
                                                    chung_ooi::sphere_inv_inertia(b0), R, b.velocity,
                                                    Vec3::Zero(), 0.0, 0.0, 0.0, Vec3::Zero(), Vec3::Zero());
      // scales: the tangential impulse changes v_t by mu (1+e) Vn = 3 m/s and w by 2.5 x that / R
      check_sliding(r, rb, mu * (1 + e) * vn, 2.5 * mu * (1 + e) * vn / R, false);
    }
  }
}

TEST_CASE(
    "Chung-Ooi test 6 (two-sphere form): equal spins follow the rigid-body sliding limit, F_n unclamped",
    "[dem][contact][chung_ooi]") {
  // Vn = 0.2 m/s each, R = 0.1 m, mu = 0.4, e = 0.5. Both spin +w about z, so the contact points
  // slip at 2 R w; gross sliding for 2 R w > 7 mu (1 + e) Vn (= 0.84 m/s here).
  const double R = 0.1, vn = 0.2, mu = 0.4, e = 0.5;
  // Unclamped normal force: the friction impulse of the slide is mu integral |F_n| dt, the
  // tensile tail included (damped_hertz_impulses; 1.6006 m*|v_n| at e = 0.5, against 1 + e =
  // 1.5), with LAMMPS' criterion, which caps spring plus damper at mu |F_n|. (The default,
  // LIGGGHTS' cap, lets the damper exceed mu |F_n| while the spring is below it; its reference
  // is LIGGGHTS itself: chung_ooi_full_range.test.cpp.)
  const double abs_impulse = chung_ooi::damped_hertz_impulses(e).abs_impulse;
  for (const Material& m0 : {chung_ooi::aluminium_alloy(), chung_ooi::nylon()}) {
    const Material m = chung_ooi::with(m0, e, mu);
    for (double w : {5.0, 10.0, 20.0}) {
      INFO("E = " << m.youngs_modulus << ", w = " << w);
      const Body a{m, R, Vec3(vn, 0, 0), Vec3(0, 0, w)};
      const Body b{m, R, Vec3(-vn, 0, 0), Vec3(0, 0, w)};
      const auto r = chung_ooi::sphere_on_sphere(a, b, {.coulomb_limit = CoulombLimit::lammps_criterion});
      const double mi = 1.0 / chung_ooi::sphere_mass(a), ii = chung_ooi::sphere_inv_inertia(a);
      const auto rb =
          chung_ooi::rigid_body_sliding(-Vec3::UnitX(), e, mu, mi, ii, R, a.velocity, a.angular_velocity, mi,
                                        ii, R, b.velocity, b.angular_velocity, abs_impulse);
      check_sliding(r, rb, mu * (1 + e) * vn, 2.5 * mu * (1 + e) * vn / R, true);
    }
  }
}

TEST_CASE("Chung-Ooi test 7: opposite spins give no tangential force, spins unchanged to round-off",
          "[dem][contact][chung_ooi]") {
  const double R = 0.1, vn = 0.2, mu = 0.4, e = 0.5;
  for (const Material& m0 : {chung_ooi::aluminium_alloy(), chung_ooi::copper()}) {
    const Material m = chung_ooi::with(m0, e, mu);
    for (double w : {1.0, 10.0, 100.0}) {
      INFO("E = " << m.youngs_modulus << ", w = " << w);
      const Body a{m, R, Vec3(vn, 0, 0), Vec3(0, 0, w)};
      const Body b{m, R, Vec3(-vn, 0, 0), Vec3(0, 0, -w)};
      const auto r = chung_ooi::sphere_on_sphere(a, b);
      CHECK_THAT(r.angular_velocity_a.z(), WithinRel(w, 1e-14));
      CHECK_THAT(r.angular_velocity_b.z(), WithinRel(-w, 1e-14));
      CHECK_THAT(r.angular_velocity_a.x(), WithinAbs(0.0, 1e-14 * w));
      CHECK_THAT(r.angular_velocity_a.y(), WithinAbs(0.0, 1e-14 * w));
      CHECK_THAT(r.max_tangential_velocity, WithinAbs(0.0, 1e-14 * vn));
      CHECK(r.velocity_a.x() < 0.0);  // it did collide
    }
  }
}

TEST_CASE(
    "Chung-Ooi test 8: a small spinning sphere on a 5x larger sphere follows the rigid-body sliding limit, "
    "F_n "
    "unclamped",
    "[dem][contact][chung_ooi]") {
  // Small sphere R = 0.1 m, large 0.5 m (125x the mass), Vn = 0.2 m/s each, mu = 0.4, e = 0.5;
  // the small sphere spins w about z; also checks Hertz with R* = R1 R2 / (R1 + R2).
  const double r1 = 0.1, r2 = 0.5, vn = 0.2, mu = 0.4, e = 0.5;
  const double abs_impulse = chung_ooi::damped_hertz_impulses(e).abs_impulse;  // as in test 6
  for (const Material& m0 : {chung_ooi::aluminium_alloy(), chung_ooi::nylon()}) {
    const Material m = chung_ooi::with(m0, e, mu);
    for (double w : {10.0, 20.0, 40.0}) {
      INFO("E = " << m.youngs_modulus << ", w = " << w);
      const Body a{m, r1, Vec3(vn, 0, 0), Vec3(0, 0, w)};
      const Body b{m, r2, Vec3(-vn, 0, 0), Vec3::Zero()};
      const auto r = chung_ooi::sphere_on_sphere(a, b, {.coulomb_limit = CoulombLimit::lammps_criterion});
      const auto rb = chung_ooi::rigid_body_sliding(
          -Vec3::UnitX(), e, mu, 1.0 / chung_ooi::sphere_mass(a), chung_ooi::sphere_inv_inertia(a), r1,
          a.velocity, a.angular_velocity, 1.0 / chung_ooi::sphere_mass(b), chung_ooi::sphere_inv_inertia(b),
          r2, b.velocity, b.angular_velocity, abs_impulse);
      check_sliding(r, rb, mu * (1 + e) * vn, 2.5 * mu * (1 + e) * vn / r1, true);
    }
    // elastic frictionless version: peak overlap against Hertz with R* and m*
    const Material el = chung_ooi::with(m0, 1.0, 0.0);
    const Body a{el, r1, Vec3(vn, 0, 0), Vec3::Zero()};
    const Body b{el, r2, Vec3(-vn, 0, 0), Vec3::Zero()};
    const auto r = chung_ooi::sphere_on_sphere(a, b);
    const double ms = 1.0 / (1.0 / chung_ooi::sphere_mass(a) + 1.0 / chung_ooi::sphere_mass(b));
    const auto h = chung_ooi::hertz_prediction(pair_material(el, el).effective_youngs_modulus,
                                               r1 * r2 / (r1 + r2), ms, 2 * vn);
    CHECK_THAT(r.max_overlap, WithinRel(h.max_overlap, 0.01));
    CHECK_THAT(r.contact_time, WithinRel(h.contact_time, 0.01));
  }
}

TEST_CASE("An elastic frictionless collision conserves energy to 1e-6 and momentum to round-off",
          "[dem][contact][conservation]") {
  // Oblique, with spin: frictionless, so spins are untouched and the energy exchange is Hertzian.
  const Material m = chung_ooi::with(chung_ooi::glass(), 1.0, 0.0);
  const Body a{m, 0.01, Vec3(1.0, 0.3, 0), Vec3(0, 0, 5)};
  const Body b{m, 0.008, Vec3(-0.5, 0.0, 0.1), Vec3(1, 0, 0)};
  const auto r = chung_ooi::sphere_on_sphere(a, b);
  REQUIRE(r.max_overlap > 0);
  CHECK_THAT(r.energy_after, WithinRel(r.energy_before, 1e-6));
  for (int k = 0; k < 3; ++k)
    CHECK_THAT(r.momentum_after[k], WithinAbs(r.momentum_before[k], 1e-14 * r.momentum_before.norm()));
  // a Hertzian force does not decay the energy with the step: halving dt keeps it conserved
  const auto r2 = chung_ooi::sphere_on_sphere(a, b, {.steps_per_contact = 2000});
  CHECK_THAT(r2.energy_after, WithinRel(r2.energy_before, 1e-6));
}

TEST_CASE("Linear spring-dashpot: restitution and contact time match the damped-oscillator solution",
          "[dem][contact][lsd]") {
  // For F = k delta - gamma v_n with gamma = -2 beta sqrt(m k): e_out = e, t_c = pi / (w0 sqrt(1 - beta^2)).
  for (double e : {0.3, 0.7, 1.0}) {
    INFO("e = " << e);
    const Material mat{1e9, 0.3, 2500, e, 0.0};
    const double R = 0.01, k = 1.0e6, v = 1.0;
    Simulation<LinearSpringDashpot>::Params sp;
    const double m = mat.density * 4.0 / 3.0 * pi * R * R * R;
    const double beta = restitution_beta(e);
    const double tc = pi / (std::sqrt(k / m) * std::sqrt(1 - beta * beta));
    sp.time_step = tc / 2000;
    sp.gravity = Vec3::Zero();
    Simulation<LinearSpringDashpot> sim(Domain(Vec3::Constant(-1), Vec3::Constant(1)), {mat}, sp,
                                        LinearSpringDashpot({.normal_stiffness = k}));
    ParticleSpec s;
    s.radius = R;
    s.position = Vec3(0, 0, R + 1e-9);
    s.velocity = Vec3(0, 0, -v);
    sim.add_particle(s);
    sim.add_wall(PlaneWall(Vec3::Zero(), Vec3::UnitZ()));
    long long in_contact = 0;
    while (sim.particles().velocity[0].z() < 0 || sim.particles().position[0].z() < R) {
      sim.step();
      if (sim.particles().position[0].z() < R) ++in_contact;
    }
    CHECK_THAT(sim.particles().velocity[0].z(), WithinRel(e * v, 2e-3));
    CHECK_THAT(in_contact * sp.time_step, WithinRel(tc, 2e-3));
  }
}

TEST_CASE("The time integration of a Hertz impact converges at second order in the step",
          "[dem][convergence]") {
  // Chung-Ooi test 2 (Al alloy on a rigid plane), elastic. Reference: Hertz theory (table).
  // Velocity Verlet is second order for smooth forces; the Hertz force is C^1 at first touch
  // (F ~ delta^{3/2}), which keeps the peak-overlap error at second order.
  const Body b{chung_ooi::aluminium_alloy(), 0.1, Vec3(0, 0, -0.2), Vec3::Zero()};
  const double ref_overlap =
      chung_ooi::hertz_prediction(pair_material(b.material, std::nullopt).effective_youngs_modulus, 0.1,
                                  chung_ooi::sphere_mass(b), 0.2)
          .max_overlap;
  double err[3], rest[3];
  const double steps[3] = {40, 80, 160};  // dt = t_c/40 is the largest the 0.2 Rayleigh rule allows
  for (int k = 0; k < 3; ++k) {
    const auto r = chung_ooi::sphere_on_plane(b, {.steps_per_contact = steps[k]});
    err[k] = std::abs(r.max_overlap - ref_overlap) / ref_overlap;
    rest[k] = std::abs(r.velocity_a.z() / 0.2 - 1.0);
  }
  const double order1 = std::log2(err[0] / err[1]), order2 = std::log2(err[1] / err[2]);
  INFO("peak-overlap errors " << err[0] << " " << err[1] << " " << err[2] << ", orders " << order1 << " "
                              << order2);
  INFO("restitution errors " << rest[0] << " " << rest[1] << " " << rest[2]);
  CHECK(order1 > 1.8);
  CHECK(order2 > 1.8);
  // measured: peak-overlap orders 1.99, 2.00; the restitution error falls at ~4th order (3.96,
  // 4.7): the symplectic scheme returns the energy of an elastic impact almost exactly
  CHECK(std::log2(rest[0] / rest[1]) > 1.8);
}
