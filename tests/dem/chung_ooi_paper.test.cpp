// Distance of the default contact law from the published curves of Chung & Ooi (2011), tests
// 4, 5, 6 on a rigid plane (issue 10, DEM item 5). The curves: tests/dem/reference/
// chung_ooi_2011_paper_curves.csv (digitised copies from the Kratos repository; source, axes and
// how the axes were confirmed are in its header). The law is evaluated at each digitised
// abscissa (chung_ooi::paper_quantity).
//
// Tolerance: the dissertation's engine is LIGGGHTS 3.8, whose law ours reproduces (3 % peer
// limit, chung_ooi_full_range.test.cpp); LIGGGHTS run at the same abscissae
// (tests/dem/reference/liggghts_chung_ooi_paper_points.csv, bench/peers/liggghts/impact_peer.py
// --paper) is itself off the paper's DEM curves in the stick / micro-slip regime. By the
// triangle inequality our law may be as far from the paper as LIGGGHTS plus the peer limit:
//   max_i |ours - paper| <= max_i |LIGGGHTS - paper| + 3 % max_i |LIGGGHTS|, the same for RMS.
// In gross sliding (tests 4 and 5) paper, LIGGGHTS and rigid-body theory agree, and there the
// law must meet the curve to 1.5 % of the curve's range (digitisation ~0.5 % of an axis plus
// the law's 1 % from rigid-body theory).
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "proppant/dem/validation/chung_ooi_paper.hpp"

namespace chung_ooi = proppant::dem::chung_ooi;
using namespace proppant;
using namespace proppant::dem;

namespace {
const std::string ref_dir = std::string(PROPPANT_SOURCE_DIR) + "/tests/dem/reference/";

struct Curve {
  std::vector<chung_ooi::PaperPoint> pts;
  std::vector<double> paper, liggghts;
};

// The paper's curves keyed "test quantity curve", with LIGGGHTS' value at each point.
std::map<std::string, Curve> curves() {
  const auto pts = chung_ooi::read_paper_curves(ref_dir + "chung_ooi_2011_paper_curves.csv");
  std::ifstream in(ref_dir + "liggghts_chung_ooi_paper_points.csv");
  REQUIRE(in.good());
  std::vector<double> lig;
  std::string line;
  std::size_t k = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("test,", 0) == 0) continue;
    std::stringstream ss(line);
    std::string f[5];
    for (auto& s : f) std::getline(ss, s, ',');
    REQUIRE(k < pts.size());
    INFO(line);
    REQUIRE((f[0] == pts[k].test && f[1] == pts[k].quantity && f[2] == pts[k].curve));
    REQUIRE(std::abs(std::stod(f[3]) - pts[k].x) <= 1e-9 * std::max(1.0, std::abs(pts[k].x)));
    lig.push_back(std::stod(f[4]));
    ++k;
  }
  REQUIRE(lig.size() == pts.size());
  std::map<std::string, Curve> c;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    auto& cv = c[pts[i].test + " " + pts[i].quantity + " " + pts[i].curve];
    cv.pts.push_back(pts[i]);
    cv.paper.push_back(pts[i].y);
    cv.liggghts.push_back(lig[i]);
  }
  return c;
}
}  // namespace

TEST_CASE(
    "Chung-Ooi paper curves: the default law is as close to them as LIGGGHTS 3.8 (+ the 3 % peer limit)",
    "[dem][contact][chung_ooi][paper]") {
  const auto cs = curves();
  REQUIRE(cs.size() == 18);  // 8 (test 4) + 6 (test 5) + 4 (test 6) curves
  for (const auto& [key, c] : cs) {
    std::vector<double> ours;
    for (const auto& p : c.pts) ours.push_back(chung_ooi::paper_quantity(p));
    const auto d = chung_ooi::curve_distance(c.paper, ours);
    const auto dl = chung_ooi::curve_distance(c.paper, c.liggghts);
    double lmax = 0;
    for (double v : c.liggghts) lmax = std::max(lmax, std::abs(v));
    INFO(key << ": ours max " << d.max_abs << " rms " << d.rms << "; LIGGGHTS max " << dl.max_abs << " rms "
             << dl.rms << "; range " << d.range);
    CHECK(d.max_abs <= dl.max_abs + 0.03 * lmax);
    CHECK(d.rms <= dl.rms + 0.03 * lmax);
  }
}

TEST_CASE("Chung-Ooi paper curves: in gross sliding the default law meets them to 1.5 % of their range",
          "[dem][contact][chung_ooi][paper]") {
  // gross sliding: test 4 from 35 deg (tan theta >= 3.5 mu (1 + e) at 32.5 deg), test 5 from
  // V_t/(mu V_n) = 7 (points at 10 and 13). Not test 6: there LIGGGHTS' Coulomb cap (the
  // default) adds the damper below the cap and transfers ~9 % more friction impulse than the
  // rigid-body mu (1 + e) m |v_n| the paper's curve follows (measured: tan of the recoil angle
  // 0.67 below the curve at x = 6.1, LIGGGHTS the same; docs/dem.md).
  const auto cs = curves();
  int checked = 0;
  for (const auto& [key, c] : cs) {
    if (c.pts.front().test == "test6" || c.pts.front().curve == "kharaz_experiment") continue;
    const double x0 = c.pts.front().test == "test4" ? 34.5 : 9.5;
    const auto range = chung_ooi::curve_distance(c.paper, c.paper).range;
    for (std::size_t i = 0; i < c.pts.size(); ++i) {
      if (c.pts[i].x < x0) continue;
      INFO(key << " at x = " << c.pts[i].x << ": paper " << c.paper[i]);
      CHECK(std::abs(chung_ooi::paper_quantity(c.pts[i]) - c.paper[i]) <= 0.015 * range);
      ++checked;
    }
  }
  CHECK(checked == 47);  // 35 points of test 4 (>= 35 deg), 12 of test 5 (x >= 10)
}

TEST_CASE(
    "Chung-Ooi paper curves: Mindlin-Deresiewicz is closer than the linear spring to the FEM and the "
    "experiment",
    "[dem][contact][chung_ooi][paper][mindlin_deresiewicz]") {
  // The paper's FEM curves of test 5 (an elastic continuum with micro-slip) and Kharaz et al.'s
  // experiment in test 4 are the physical references; the micro-slip law must be nearer to
  // them than the linear spring (measured: FEM max distance 0.32 against 0.81 and 0.22 against
  // 0.55; experiment e_t 0.065 against 0.24). Against the paper's own DEM curves of test 4 it
  // is farther (e_t at 5 deg: 0.79 against the curve's 0.95), see docs/dem.md.
  const auto cs = curves();
  for (const char* key :
       {"test5 normalised_recoil_contact_velocity fem", "test5 normalised_angular_velocity fem",
        "test4 tangential_restitution kharaz_experiment", "test4 angular_velocity_rad_s kharaz_experiment"}) {
    const Curve& c = cs.at(key);
    std::vector<double> lin, md;
    for (const auto& p : c.pts) {
      lin.push_back(chung_ooi::paper_quantity(p));
      md.push_back(chung_ooi::paper_quantity<HertzMindlinDeresiewicz>(p));
    }
    const auto dl = chung_ooi::curve_distance(c.paper, lin), dm = chung_ooi::curve_distance(c.paper, md);
    INFO(key << ": linear max " << dl.max_abs << " rms " << dl.rms << "; MD max " << dm.max_abs << " rms "
             << dm.rms);
    CHECK(dm.max_abs < 0.6 * dl.max_abs);
    CHECK(dm.rms < 0.6 * dl.rms);
  }
}
