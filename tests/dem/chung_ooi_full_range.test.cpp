// Chung & Ooi (2011) over the whole range the paper plots (issue 10, DEM item 5): test 4 from 0
// to 90 deg, test 5 from Vt = 0.1 m/s, test 6 as a sphere spinning on a plane, all with the
// default law. References: in the gross-sliding regime the rigid-body impulse solution (1 %, as
// tests/dem/chung_ooi.test.cpp); in the stick / micro-slip regime, where the result depends on
// k_t = 8 G* sqrt(R* delta), LIGGGHTS 3.8 run on the same impacts
// (bench/peers/liggghts/impact_peer.py --write-reference tests/dem/reference/liggghts_chung_ooi.csv)
// with the 3 % limit, relative to max(|LIGGGHTS|, 5 % of the quantity's range over the
// sweep) because the rebound angle crosses zero in the micro-slip regime.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "proppant/dem/validation/chung_ooi.hpp"

namespace chung_ooi = proppant::dem::chung_ooi;

using namespace proppant;
using namespace proppant::dem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using chung_ooi::Body;

namespace {
struct PeerRow {
  double x;
  double q[3];
};

// LIGGGHTS' values of one sweep (test, material), in sweep order. Fails when the file is missing.
std::vector<PeerRow> liggghts(const std::string& test, const std::string& material) {
  const std::string path = std::string(PROPPANT_SOURCE_DIR) + "/tests/dem/reference/liggghts_chung_ooi.csv";
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<PeerRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("test,", 0) == 0) continue;
    std::stringstream ss(line);
    std::string t, m, f;
    std::getline(ss, t, ',');
    std::getline(ss, m, ',');
    if (t != test || m != material) continue;
    PeerRow r{};
    std::getline(ss, f, ',');
    r.x = std::stod(f);
    for (double& q : r.q)
      if (std::getline(ss, f, ',') && !f.empty()) q = std::stod(f);
    rows.push_back(r);
  }
  REQUIRE(!rows.empty());
  return rows;
}

// |ours - peer| / max(|peer|, 5 % of the range of column k over the sweep)
double peer_difference(const std::vector<PeerRow>& rows, std::size_t i, int k, double ours) {
  double lo = rows[0].q[k], hi = rows[0].q[k];
  for (const auto& r : rows) {
    lo = std::min(lo, r.q[k]);
    hi = std::max(hi, r.q[k]);
  }
  return std::abs(ours - rows[i].q[k]) / std::max(std::abs(rows[i].q[k]), 0.05 * (hi - lo));
}
}  // namespace

TEST_CASE(
    "Chung-Ooi test 4 from 0 to 90 deg: sliding theory above 32.5 deg, LIGGGHTS in the micro-slip regime",
    "[dem][contact][chung_ooi][full_range]") {
  const double R = 0.0025, v = 3.9, mu = 0.092, e = 0.98;
  const std::pair<const char*, Material> mats[] = {{"al_oxide", chung_ooi::aluminium_oxide()},
                                                   {"al_alloy_test4", chung_ooi::aluminium_alloy_test4()}};
  for (const auto& [name, m0] : mats) {
    const Material m = chung_ooi::with(m0, e, mu);
    const auto peer = liggghts("test4", name);
    REQUIRE(peer.size() == 37);  // 0, 2.5, ..., 90 deg
    double worst_et = 0, worst_angle = 0;
    for (std::size_t i = 0; i < peer.size(); ++i) {
      const double deg = peer[i].x;
      INFO(name << ", theta = " << deg);
      CHECK_THAT(deg, WithinAbs(i == 0 ? 1e-3 : (i == 36 ? 90 - 1e-3 : 2.5 * static_cast<double>(i)), 1e-9));
      const double th = deg * pi / 180.0;
      const Vec3 v0(v * std::sin(th), 0, -v * std::cos(th));
      const auto r = chung_ooi::sphere_on_plane(Body{m, R, v0, Vec3::Zero()});
      const double et = r.velocity_a.x() / v0.x();
      const double spin = std::abs(r.angular_velocity_a.y());
      const Vec3 vcp = r.velocity_a + r.angular_velocity_a.cross(Vec3(0, 0, -R));
      const double angle = std::atan2(vcp.x(), vcp.z()) * 180.0 / pi;
      // columns: q0 |w'|, q1 rebound angle, q2 e_t
      const double d_et = peer_difference(peer, i, 2, et), d_angle = peer_difference(peer, i, 1, angle);
      worst_et = std::max(worst_et, d_et);
      worst_angle = std::max(worst_angle, d_angle);
      CHECK(d_et < 0.03);
      CHECK(d_angle < 0.03);
      if (deg >= 35) {  // gross sliding (tan theta >= 3.5 mu (1 + e)): rigid-body theory
        const double t = std::tan(th);
        CHECK_THAT(et, WithinRel(1 - mu * (1 + e) / t, 0.01));
        CHECK_THAT(spin, WithinRel(2.5 * mu * (1 + e) * v * std::cos(th) / R, 0.01));
        if (deg < 89) CHECK_THAT(angle, WithinRel(std::atan((t - 3.5 * mu * (1 + e)) / e) * 180 / pi, 0.01));
      }
    }
    // measured (2026-12-15): largest differences Al oxide 0.24 % (e_t), 1.0 % (rebound angle);
    // Al alloy 0.41 %, 1.6 %
    CHECK(worst_et < 0.03);
  }
}

TEST_CASE("Chung-Ooi test 5 from Vt = 0.1 m/s: LIGGGHTS in the stick regime, rigid-body limit when sliding",
          "[dem][contact][chung_ooi][full_range]") {
  const double R = 1e-5, vn = 5.0, mu = 0.3, e = 1.0;
  const std::pair<const char*, Material> mats[] = {{"steel", chung_ooi::steel()},
                                                   {"polyethylene", chung_ooi::polyethylene()}};
  for (const auto& [name, m0] : mats) {
    const Material m = chung_ooi::with(m0, e, mu);
    const auto peer = liggghts("test5", name);
    REQUIRE(peer.front().x == 0.1);
    const Body b0{m, R, Vec3::Zero(), Vec3::Zero()};
    for (std::size_t i = 0; i < peer.size(); ++i) {
      const double vt = peer[i].x;
      INFO(name << ", Vt = " << vt);
      const Body b{m, R, Vec3(vt, 0, -vn), Vec3::Zero()};
      const auto r = chung_ooi::sphere_on_plane(b);
      CHECK(peer_difference(peer, i, 1, r.velocity_a.x()) < 0.03);  // q1 = v_x'
      const auto rb = chung_ooi::rigid_body_sliding(Vec3::UnitZ(), e, mu, 1.0 / chung_ooi::sphere_mass(b0),
                                                    chung_ooi::sphere_inv_inertia(b0), R, b.velocity,
                                                    Vec3::Zero(), 0.0, 0.0, 0.0, Vec3::Zero(), Vec3::Zero());
      if (rb.slides && vt > 3.5 * mu * (1 + e) * vn * 1.1) {
        CHECK_THAT(r.velocity_a.x(), WithinAbs(rb.velocity_a.x(), 0.01 * mu * (1 + e) * vn));
        CHECK_THAT(r.angular_velocity_a.y(),
                   WithinAbs(rb.angular_velocity_a.y(), 0.01 * 2.5 * mu * (1 + e) * vn / R));
      }
    }
  }
}

TEST_CASE(
    "Chung-Ooi test 6 as a sphere spinning on a plane: default law vs LIGGGHTS, sliding limit unclamped",
    "[dem][contact][chung_ooi][full_range]") {
  // Vn = 0.2 m/s, R = 0.1 m, mu = 0.4, e = 0.5, spin w about y: the contact point slips at R w;
  // gross sliding for R w > 3.5 mu (1 + e) Vn, w > 4.2 rad/s.
  const double R = 0.1, vn = 0.2, mu = 0.4, e = 0.5;
  // mu integral |F_n| dt is the friction impulse of a gross slide, tensile tail included
  const double abs_impulse = chung_ooi::damped_hertz_impulses(e).abs_impulse;
  const std::pair<const char*, Material> mats[] = {{"al_alloy", chung_ooi::aluminium_alloy()},
                                                   {"nylon", chung_ooi::nylon()}};
  for (const auto& [name, m0] : mats) {
    const Material m = chung_ooi::with(m0, e, mu);
    const auto peer = liggghts("test6", name);
    for (std::size_t i = 0; i < peer.size(); ++i) {
      const double w = peer[i].x;
      INFO(name << ", w = " << w);
      const Body a{m, R, Vec3(0, 0, -vn), Vec3(0, w, 0)};
      const auto r = chung_ooi::sphere_on_plane(a);  // default law
      CHECK(peer_difference(peer, i, 1, r.velocity_a.x()) < 0.03);
      CHECK(peer_difference(peer, i, 0, r.angular_velocity_a.y()) < 0.03);
      const auto rb = chung_ooi::rigid_body_sliding(
          Vec3::UnitZ(), e, mu, 1.0 / chung_ooi::sphere_mass(a), chung_ooi::sphere_inv_inertia(a), R,
          a.velocity, a.angular_velocity, 0.0, 0.0, 0.0, Vec3::Zero(), Vec3::Zero(), abs_impulse);
      if (w > 5.0) {
        // LAMMPS' criterion caps spring plus damper, so a gross slide transfers mu |F_n| exactly;
        // LIGGGHTS' cap (the default) lets the damper exceed it while the spring is below the
        // limit, ~9 % more impulse here (LIGGGHTS itself shows the same, see the check above)
        REQUIRE(rb.slides);
        const auto s = chung_ooi::sphere_on_plane(a, {.coulomb_limit = CoulombLimit::lammps_criterion});
        CHECK_THAT(s.velocity_a.x(), WithinAbs(rb.velocity_a.x(), 0.01 * mu * (1 + e) * vn));
        CHECK_THAT(s.angular_velocity_a.y(),
                   WithinAbs(rb.angular_velocity_a.y(), 0.01 * 2.5 * mu * (1 + e) * vn / R));
      }
    }
  }
}

TEST_CASE("Chung-Ooi two-sphere tests 6 and 8: default law and LIGGGHTS' lever vs LIGGGHTS 3.8",
          "[dem][contact][chung_ooi][full_range]") {
  // Sphere a (R = 0.1 m, +0.2 m/s, spin w about z) meets sphere b (-0.2 m/s): test 6, b the same
  // size spinning w too; test 8, b of 5R, free, not spinning. Al alloy, mu 0.4, e 0.5. LIGGGHTS
  // 3.8 `pair gran model hertz tangential history` on the same pairs (impact_peer.py, recorded);
  // 3 % limit as for the plane impacts, relative to max(|LIGGGHTS|, 5 % of the sweep's range).
  // Measured: default lever <= 0.047 %, LIGGGHTS' lever 4e-12 (the same arithmetic).
  const Material m = chung_ooi::with(chung_ooi::aluminium_alloy(), 0.5, 0.4);
  for (const char* test : {"test6_pair", "test8_pair"}) {
    const bool six = std::string(test) == "test6_pair";
    const auto peer = liggghts(test, "al_alloy");
    REQUIRE(peer.size() == 10);
    for (const ContactLever lever : {ContactLever::full_radius, ContactLever::liggghts}) {
      for (std::size_t i = 0; i < peer.size(); ++i) {
        const double w = peer[i].x;
        INFO(test << ", w = " << w << ", lever " << static_cast<int>(lever));
        const Body a{m, 0.1, Vec3(0.2, 0, 0), Vec3(0, 0, w)};
        const Body b{m, six ? 0.1 : 0.5, Vec3(-0.2, 0, 0), six ? Vec3(0, 0, w) : Vec3::Zero()};
        const auto r = chung_ooi::sphere_on_sphere(a, b, {.contact_lever = lever});
        const double dw = peer_difference(peer, i, 0, r.angular_velocity_a.z());
        const double dv = peer_difference(peer, i, 1, r.velocity_a.y());
        CHECK(dw < 0.03);
        CHECK(dv < 0.03);
        if (lever == ContactLever::liggghts) {
          CHECK(dw < 1e-9);
          CHECK(dv < 1e-9);
        }
      }
    }
  }
}

TEST_CASE("The damped Hertz impulse ODE reproduces the clamped restitution table and e itself",
          "[dem][contact][chung_ooi]") {
  // Reference table (test 3): clamped rebound restitution 0.2 -> 0.325, 0.5 -> 0.550, 0.9 -> 0.902.
  const std::pair<double, double> clamped[] = {{0.2, 0.325}, {0.5, 0.550}, {0.9, 0.902}};
  for (auto [e, out] : clamped) {
    CHECK_THAT(chung_ooi::damped_hertz_impulses(e, false).restitution, WithinAbs(out, 0.0015));
    const auto t = chung_ooi::damped_hertz_impulses(e);
    CHECK_THAT(t.restitution, WithinAbs(e, 1e-4));  // the damper law's design property
    CHECK_THAT(t.positive_impulse - (t.abs_impulse - t.positive_impulse), WithinAbs(1 + e, 1e-4));
  }
  CHECK_THAT(chung_ooi::damped_hertz_impulses(1.0).abs_impulse, WithinAbs(2.0, 1e-4));
}

TEST_CASE("With LIGGGHTS' lever arm r - delta/2 the impacts match LIGGGHTS in every quantity, spin included",
          "[dem][contact][chung_ooi][full_range]") {
  // The default lever r differs from LIGGGHTS in the spin of the stick regime (measured: up to
  // 3.1 % in |w'| in test 4 at 5 deg, 14 % in test 5 at Vt <= 1 m/s, where the net tangential
  // impulse is a small residue of the stick oscillation); with ContactLever::liggghts the
  // impact peer measured <= 0.01 % in tests 4 and 5.
  const chung_ooi::RunOptions o{.contact_lever = ContactLever::liggghts};
  {
    const double R = 0.0025, v = 3.9, mu = 0.092, e = 0.98;
    const Material m = chung_ooi::with(chung_ooi::aluminium_alloy_test4(), e, mu);
    const auto peer = liggghts("test4", "al_alloy_test4");
    for (std::size_t i = 0; i < peer.size(); ++i) {
      INFO("test 4, theta = " << peer[i].x);
      const double th = peer[i].x * pi / 180.0;
      const Vec3 v0(v * std::sin(th), 0, -v * std::cos(th));
      const auto r = chung_ooi::sphere_on_plane(Body{m, R, v0, Vec3::Zero()}, o);
      const Vec3 vcp = r.velocity_a + r.angular_velocity_a.cross(Vec3(0, 0, -R));
      CHECK(peer_difference(peer, i, 0, std::abs(r.angular_velocity_a.y())) < 0.03);
      CHECK(peer_difference(peer, i, 1, std::atan2(vcp.x(), vcp.z()) * 180.0 / pi) < 0.03);
      CHECK(peer_difference(peer, i, 2, r.velocity_a.x() / v0.x()) < 0.03);
    }
  }
  for (const char* name : {"steel", "polyethylene"}) {
    const Material m = chung_ooi::with(
        std::string(name) == "steel" ? chung_ooi::steel() : chung_ooi::polyethylene(), 1.0, 0.3);
    const auto peer = liggghts("test5", name);
    for (std::size_t i = 0; i < peer.size(); ++i) {
      INFO("test 5, " << name << ", Vt = " << peer[i].x);
      const auto r = chung_ooi::sphere_on_plane(Body{m, 1e-5, Vec3(peer[i].x, 0, -5.0), Vec3::Zero()}, o);
      CHECK(peer_difference(peer, i, 0, r.angular_velocity_a.y()) < 0.03);
      CHECK(peer_difference(peer, i, 1, r.velocity_a.x()) < 0.03);
    }
  }
}

TEST_CASE("ContactLever::liggghts shortens the lever of pair and wall torques to r - delta/2",
          "[dem][contact]") {
  // After a step the torque is l n x F_t of the last force evaluation, at the current positions:
  // |T| / |F_t| = l, with l = r (default) or r - delta/2 (LIGGGHTS), for a wall and a pair.
  const Material m{1e7, 0.3, 2500, 0.5, 0.5};
  const double r = 1e-3, delta = 2e-5;
  for (const ContactLever lever : {ContactLever::full_radius, ContactLever::liggghts}) {
    INFO("lever " << static_cast<int>(lever));
    Simulation<HertzMindlin>::Params p;
    p.time_step = 1e-7;
    p.gravity = Vec3::Zero();
    p.contact_lever = lever;
    Simulation<HertzMindlin> sim(Domain(Vec3::Constant(-0.01), Vec3::Constant(0.01)), {m}, p);
    sim.add_particle({.position = Vec3(0, 0, r - delta), .velocity = Vec3(0.1, 0, 0), .radius = r});
    sim.add_particle({.position = Vec3(0.005, 0, 0.005), .velocity = Vec3(0, 0.1, 0), .radius = r});
    sim.add_particle(
        {.position = Vec3(0.005, 0, 0.005 + 2 * r - delta), .velocity = Vec3(0, -0.1, 0), .radius = r});
    sim.add_wall(PlaneWall(Vec3::Zero(), Vec3::UnitZ()));
    sim.step();
    REQUIRE(sim.wall_contact_count() == 1);
    REQUIRE(sim.pair_contact_count() == 1);
    const auto& P = sim.particles();
    auto tangential = [](const Vec3& f, const Vec3& n) { return (f - f.dot(n) * n).norm(); };
    const double d_wall = r - P.position[0].z();
    const Vec3 n_pair = (P.position[1] - P.position[2]).normalized();
    const double d_pair = 2 * r - (P.position[2] - P.position[1]).norm();
    const double l_wall = lever == ContactLever::liggghts ? r - 0.5 * d_wall : r;
    const double l_pair = lever == ContactLever::liggghts ? r - 0.5 * d_pair : r;
    REQUIRE(tangential(P.force[0], Vec3::UnitZ()) > 0);
    CHECK_THAT(P.torque[0].norm() / tangential(P.force[0], Vec3::UnitZ()), WithinRel(l_wall, 1e-12));
    CHECK_THAT(P.torque[1].norm() / tangential(P.force[1], n_pair), WithinRel(l_pair, 1e-12));
    CHECK_THAT(P.torque[2].norm() / tangential(P.force[2], n_pair), WithinRel(l_pair, 1e-12));
  }
}
