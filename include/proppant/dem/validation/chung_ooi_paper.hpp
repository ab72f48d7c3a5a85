#pragma once
/// \file
/// The published curves of Chung & Ooi (2011) for tests 4, 5 and 6 (sphere on a rigid plane)
/// and the same quantities computed by a contact law at the curves' abscissae, for the distance
/// of a law from the paper (tests/dem/chung_ooi_paper.test.cpp, examples/02_dem_impact_benchmarks
/// --paper-curves, bench/peers/liggghts/impact_peer.py --paper).
///
/// Curves: tests/dem/reference/chung_ooi_2011_paper_curves.csv (digitised copies published in
/// the Kratos repository; the file's header gives the source, the axes and how they were
/// confirmed). Quantities, in the frame of sphere_on_plane (impact along -z, tangential motion
/// along +x, spin about y; slip of the contact point s = v_x - R w_y):
///   test4 tangential_restitution v_x'/v_x, angular_velocity_rad_s -w_y' (the paper's sign),
///         rebound_angle_deg atan2(s', v_z') [deg]; x = incident angle [deg], |v| = 3.9 m/s;
///   test5 normalised_recoil_contact_velocity s'/(mu v_z'), normalised_angular_velocity
///         -R w_y'/(mu V_n); x = V_t/(mu V_n), V_n = 5 m/s;
///   test6 contact_velocity_ratio_beta -s'/s0 with x = 3.5 mu (1 + e) V_n / |s0|, tan_recoil_angle
///         -s'/v_z' with x = |s0|/V_n; s0 = -R w0 (spin only), V_n = 0.2 m/s.

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/dem/validation/chung_ooi.hpp"

namespace proppant::dem::chung_ooi {

/// One digitised point of a paper curve.
struct PaperPoint {
  std::string test, quantity, curve;
  double x = 0, y = 0;
};

/// Reads the curves file (comment lines start with '#'; header test,quantity,curve,x,y).
inline std::vector<PaperPoint> read_paper_curves(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidParameter("chung_ooi::read_paper_curves: cannot open '" + path + "'");
  std::vector<PaperPoint> pts;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("test,", 0) == 0) continue;
    std::stringstream ss(line);
    PaperPoint p;
    std::string xs, ys;
    std::getline(ss, p.test, ',');
    std::getline(ss, p.quantity, ',');
    std::getline(ss, p.curve, ',');
    std::getline(ss, xs, ',');
    std::getline(ss, ys, ',');
    p.x = std::stod(xs);
    p.y = std::stod(ys);
    pts.push_back(p);
  }
  if (pts.empty()) throw InvalidParameter("chung_ooi::read_paper_curves: no points in '" + path + "'");
  return pts;
}

/// The sphere of a paper curve's impact (material, radius, initial velocity and spin) at x.
inline Body paper_impact(const PaperPoint& p) {
  if (p.test == "test4") {
    const Material m = p.curve == "al_alloy_test4" ? aluminium_alloy_test4() : aluminium_oxide();
    const double th = p.x * proppant::pi / 180.0;
    return {with(m, 0.98, 0.092), 0.0025, Vec3(3.9 * std::sin(th), 0, -3.9 * std::cos(th)), Vec3::Zero()};
  }
  if (p.test == "test5") {
    const Material m = p.curve == "polyethylene" ? polyethylene() : steel();
    return {with(m, 1.0, 0.3), 1e-5, Vec3(p.x * 0.3 * 5.0, 0, -5.0), Vec3::Zero()};
  }
  if (p.test == "test6") {
    const Material m = p.curve == "nylon" ? nylon() : aluminium_alloy();
    const double R = 0.1, vn = 0.2, mu = 0.4, e = 0.5;
    const double s0 = p.quantity == "contact_velocity_ratio_beta" ? 3.5 * mu * (1 + e) * vn / p.x : p.x * vn;
    return {with(m, e, mu), R, Vec3(0, 0, -vn), Vec3(0, s0 / R, 0)};
  }
  throw InvalidParameter("chung_ooi::paper_impact: test '" + p.test + "' is not one of test4, test5, test6");
}

/// The paper curve's quantity computed by the law Law at the point's abscissa.
template <class Law = proppant::dem::HertzMindlin>
double paper_quantity(const PaperPoint& p, RunOptions o = {}) {
  const Body b = paper_impact(p);
  const ImpactResult r = sphere_on_plane<Law>(b, o);
  const double R = b.radius;
  const double s0 = b.velocity.x() - R * b.angular_velocity.y();
  const double s1 = r.velocity_a.x() - R * r.angular_velocity_a.y();
  const double vz = r.velocity_a.z();
  const std::string& q = p.quantity;
  if (q == "tangential_restitution") return r.velocity_a.x() / b.velocity.x();
  if (q == "angular_velocity_rad_s") return -r.angular_velocity_a.y();
  if (q == "rebound_angle_deg") return std::atan2(s1, vz) * 180.0 / proppant::pi;
  if (q == "normalised_recoil_contact_velocity") return s1 / (0.3 * vz);
  if (q == "normalised_angular_velocity") return -R * r.angular_velocity_a.y() / (0.3 * 5.0);
  if (q == "contact_velocity_ratio_beta") return -s1 / s0;
  if (q == "tan_recoil_angle") return -s1 / vz;
  throw InvalidParameter("chung_ooi::paper_quantity: unknown quantity '" + q + "'");
}

/// Distance of model values from a curve's points: largest and root-mean-square |model -
/// paper| in the curve's units, and the curve's range (max - min of the paper values), which
/// the relative distances are measured against (several curves cross zero).
struct CurveDistance {
  double max_abs = 0, rms = 0, range = 0;
  double max_rel() const { return max_abs / range; }
  double rms_rel() const { return rms / range; }
};
inline CurveDistance curve_distance(const std::vector<double>& paper, const std::vector<double>& model) {
  if (paper.size() != model.size() || paper.empty())
    throw InvalidParameter("chung_ooi::curve_distance: " + std::to_string(paper.size()) + " paper values, " +
                           std::to_string(model.size()) + " model values (need equal, > 0)");
  CurveDistance d;
  double lo = paper[0], hi = paper[0], s2 = 0;
  for (std::size_t i = 0; i < paper.size(); ++i) {
    const double e = std::abs(model[i] - paper[i]);
    d.max_abs = std::max(d.max_abs, e);
    s2 += e * e;
    lo = std::min(lo, paper[i]);
    hi = std::max(hi, paper[i]);
  }
  d.rms = std::sqrt(s2 / static_cast<double>(paper.size()));
  d.range = hi - lo;
  return d;
}

}  // namespace proppant::dem::chung_ooi
