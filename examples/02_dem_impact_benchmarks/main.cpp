// Example 02: the Chung & Ooi (2011) DEM impact benchmarks, tests 1-8, run through
// proppant::dem::Simulation<HertzMindlin> and compared with Hertz theory and the rigid-body
// sliding solution. Writes test1.csv ... test8.csv and PNG figures (plot.py) to --out DIR.
//
//   example_02_dem_impact_benchmarks [--out DIR] [--steps-per-contact N]
//                                    [--contact-lever full_radius|liggghts] [--paper-curves FILE]
//
// test4.csv has the columns incident_angle_deg, tangential_restitution (of the centre
// velocity), angular_velocity_rad_s (|omega'|) and rebound_angle_deg (of the contact point)
// for the aluminium-oxide sphere from 0 to 90 degrees every 2.5 degrees (end points 0.001 deg
// inside), as in the paper's figures; test5*.csv from Vt = 0.1 m/s, test6*.csv a sphere spinning
// on the plane; all with the default law (tensile damped tail, LIGGGHTS' Coulomb cap).
// test4_mindlin_deresiewicz.csv: test 4 (both materials) with the Mindlin-Deresiewicz policy.
// --paper-curves FILE (tests/dem/reference/chung_ooi_2011_paper_curves.csv) instead writes
// paper_points.csv: each digitised point of the paper's curves with the value of the default
// law, the default law with LIGGGHTS' lever and the Mindlin-Deresiewicz policy at its abscissa,
// and prints each curve's distance (max and RMS) for each.
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "proppant/dem/validation/chung_ooi.hpp"
#include "proppant/dem/validation/chung_ooi_paper.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/plot.hpp"

#include "run_guarded.hpp"

namespace chung_ooi = proppant::dem::chung_ooi;

using namespace proppant;
using namespace proppant::dem;
using chung_ooi::Body;

namespace {
// Test 4: 0-90 deg, every 2.5 deg. The end points are taken 0.001 deg inside: at 0 deg the
// tangential restitution v_x'/v_x is 0/0, at 90 deg the sphere never reaches the plane.
std::vector<double> test4_angles() {
  std::vector<double> a;
  for (int k = 0; k <= 36; ++k) a.push_back(2.5 * k);
  a.front() = 1e-3;
  a.back() = 90.0 - 1e-3;
  return a;
}
// Test 5 from 0.1 m/s (stick) to 70 m/s (gross sliding from Vt/Vn = 3.5 mu (1 + e) = 2.1).
std::vector<double> test5_speeds() {
  return {0.1,  0.2,  0.5,  1.0,  2.0,  3.0,  4.0,  5.0,  6.0, 8.0,
          10.0, 12.0, 15.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0};
}
// Test 6: sliding for R w > 3.5 mu (1 + e) Vn = 0.42 m/s, w > 4.2 rad/s.
std::vector<double> test6_spins() {
  return {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 8.0, 10.0, 15.0, 20.0, 30.0, 40.0};
}

// --paper-curves: the three laws at every point of the paper's curves, and their distances.
int paper_points(const std::string& curves_file, const std::filesystem::path& out,
                 chung_ooi::RunOptions opt) {
  const auto pts = chung_ooi::read_paper_curves(curves_file);
  auto lig = opt;
  lig.contact_lever = ContactLever::liggghts;
  std::ofstream f(out / "paper_points.csv");
  f.precision(12);
  f << "test,quantity,curve,x,paper,default,liggghts_lever,mindlin_deresiewicz\n";
  std::map<std::string, std::array<std::vector<double>, 4>> curves;  // paper, default, lever, MD
  std::vector<std::string> order;
  for (const auto& p : pts) {
    const double v[4] = {p.y, chung_ooi::paper_quantity(p, opt), chung_ooi::paper_quantity(p, lig),
                         chung_ooi::paper_quantity<HertzMindlinDeresiewicz>(p, opt)};
    f << p.test << ',' << p.quantity << ',' << p.curve << ',' << p.x;
    for (double q : v) f << ',' << q;
    f << '\n';
    const std::string key = p.test + " " + p.quantity + " " + p.curve;
    if (!curves.count(key)) order.push_back(key);
    for (int k = 0; k < 4; ++k) curves[key][k].push_back(v[k]);
  }
  f.close();  // complete before plot.py reads it
  std::cout << "distance from the paper's curves: max |d| (max/range), rms |d| (rms/range)\n";
  const char* names[3] = {"default", "liggghts_lever", "mindlin_deresiewicz"};
  for (const auto& key : order) {
    for (int k = 1; k < 4; ++k) {
      const auto d = chung_ooi::curve_distance(curves[key][0], curves[key][k]);
      std::cout << key << " " << names[k - 1] << ": max " << d.max_abs << " (" << d.max_rel() << "), rms "
                << d.rms << " (" << d.rms_rel() << "), range " << d.range << "\n";
    }
  }
  io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", out);
  std::cout << "wrote " << (out / "paper_points.csv").string() << " and paper_curves.png\n";
  return 0;
}

int run(int argc, char** argv) {
  std::string out_dir = "example_02_output";
  chung_ooi::RunOptions opt;
  std::string lever = "full_radius";
  std::string paper_curves;
  proppant::examples::Args args(
      "example_02_dem_impact_benchmarks",
      "Chung & Ooi (2011) DEM tests 1-8 against Hertz theory and rigid-body limits");
  args.text("--out", out_dir, "output directory")
      .real("--steps-per-contact", opt.steps_per_contact, "time steps per Hertz contact duration", 5.0, 1e6)
      .choice("--contact-lever", lever, {"full_radius", "liggghts"},
              "lever arm of the contact point: r (default) or r - delta/2 (LIGGGHTS)")
      .text("--paper-curves", paper_curves, "digitised paper curves: write paper_points.csv only");
  args.parse(argc, argv);
  if (lever == "liggghts") opt.contact_lever = ContactLever::liggghts;
  const std::filesystem::path out = out_dir;
  std::filesystem::create_directories(out);
  if (!paper_curves.empty()) return paper_points(paper_curves, out, opt);
  double worst = 0;  // largest relative error against theory in the sliding/Hertz checks
  auto rel = [&](double a, double b) {
    const double e = std::abs(a - b) / std::abs(b);
    worst = std::max(worst, e);
    return e;
  };

  // Tests 1-2: Hertz peaks. case: 0 glass, 1 limestone (test 1); 2 Al alloy, 3 Mg alloy (test 2).
  for (int test : {1, 2}) {
    io::CsvWriter csv(out / ("test" + std::to_string(test) + ".csv"),
                      {"case", "max_overlap_m", "theory_max_overlap_m", "max_force_N", "theory_max_force_N",
                       "contact_time_s", "theory_contact_time_s"});
    const Material mats[2] = {test == 1 ? chung_ooi::glass() : chung_ooi::aluminium_alloy(),
                              test == 1 ? chung_ooi::limestone() : chung_ooi::magnesium_alloy()};
    for (int c = 0; c < 2; ++c) {
      const Material& m = mats[c];
      chung_ooi::ImpactResult r;
      chung_ooi::HertzPrediction h;
      if (test == 1) {
        const Body a{m, 0.01, Vec3(10, 0, 0), Vec3::Zero()}, b{m, 0.01, Vec3(-10, 0, 0), Vec3::Zero()};
        r = chung_ooi::sphere_on_sphere(a, b, opt);
        h = chung_ooi::hertz_prediction(pair_material(m, m).effective_youngs_modulus, 0.005,
                                        0.5 * chung_ooi::sphere_mass(a), 20.0);
      } else {
        const Body a{m, 0.1, Vec3(0, 0, -0.2), Vec3::Zero()};
        r = chung_ooi::sphere_on_plane(a, opt);
        h = chung_ooi::hertz_prediction(pair_material(m, std::nullopt).effective_youngs_modulus, 0.1,
                                        chung_ooi::sphere_mass(a), 0.2);
      }
      csv.row({double(2 * (test - 1) + c), r.max_overlap, h.max_overlap, r.max_normal_force, h.max_force,
               r.contact_time, h.contact_time});
      std::cout << "test " << test << " case " << c << ": overlap err " << rel(r.max_overlap, h.max_overlap)
                << ", force err " << rel(r.max_normal_force, h.max_force) << ", t_c err "
                << rel(r.contact_time, h.contact_time) << "\n";
    }
  }

  // Test 3: restitution sweep, unclamped and clamped normal force.
  {
    io::CsvWriter csv(out / "test3.csv",
                      {"material", "restitution_in", "restitution_out", "restitution_out_clamped"});
    int mi = 0;
    for (const Material& m0 : {chung_ooi::aluminium_oxide(), chung_ooi::cast_iron()}) {
      for (int k = 1; k <= 9; ++k) {
        const double e = 0.1 * (k + 1);
        const Body b{chung_ooi::with(m0, e, 0.0), 0.0025, Vec3(0, 0, -3.9), Vec3::Zero()};
        auto o2 = opt;
        o2.normal_force = NormalForce::clamp_at_zero;
        const auto r = chung_ooi::sphere_on_plane(b, opt);
        const auto rc = chung_ooi::sphere_on_plane(b, o2);
        csv.row({double(mi), e, r.velocity_a.z() / 3.9, rc.velocity_a.z() / 3.9});
        rel(r.velocity_a.z() / 3.9, e);
      }
      ++mi;
    }
  }

  // Test 4: oblique impacts at constant speed, Al oxide (the CSV) and Al alloy.
  {
    io::CsvWriter csv(out / "test4.csv", {"incident_angle_deg", "tangential_restitution",
                                          "angular_velocity_rad_s", "rebound_angle_deg"});
    io::CsvWriter csv2(out / "test4_al_alloy.csv", {"incident_angle_deg", "tangential_restitution",
                                                    "angular_velocity_rad_s", "rebound_angle_deg"});
    const double R = 0.0025, v = 3.9, mu = 0.092, e = 0.98;
    for (int which = 0; which < 2; ++which) {
      const Material m = chung_ooi::with(
          which == 0 ? chung_ooi::aluminium_oxide() : chung_ooi::aluminium_alloy_test4(), e, mu);
      for (double deg : test4_angles()) {
        const double th = deg * pi / 180.0;
        const Vec3 v0(v * std::sin(th), 0, -v * std::cos(th));
        const auto r = chung_ooi::sphere_on_plane(Body{m, R, v0, Vec3::Zero()}, opt);
        const Vec3 vcp = r.velocity_a + r.angular_velocity_a.cross(Vec3(0, 0, -R));
        const double et = r.velocity_a.x() / v0.x(), w = std::abs(r.angular_velocity_a.y());
        const double ang = std::atan2(vcp.x(), vcp.z()) * 180.0 / pi;
        (which == 0 ? csv : csv2).row({deg, et, w, ang});
        if (which == 0 && deg >= 35) {
          const double tt = std::tan(th);
          rel(et, 1 - mu * (1 + e) / tt);
          rel(w, 2.5 * mu * (1 + e) * v0.z() * -1 / R);
        }
      }
    }
  }

  // Test 4 with the Mindlin-Deresiewicz tangential policy (both materials).
  {
    io::CsvWriter csv(out / "test4_mindlin_deresiewicz.csv",
                      {"material", "incident_angle_deg", "tangential_restitution", "angular_velocity_rad_s",
                       "rebound_angle_deg"});
    const double R = 0.0025, v = 3.9, mu = 0.092, e = 0.98;
    for (int which = 0; which < 2; ++which) {
      const Material m = chung_ooi::with(
          which == 0 ? chung_ooi::aluminium_oxide() : chung_ooi::aluminium_alloy_test4(), e, mu);
      for (double deg : test4_angles()) {
        const double th = deg * pi / 180.0;
        const Vec3 v0(v * std::sin(th), 0, -v * std::cos(th));
        const auto r = chung_ooi::sphere_on_plane<HertzMindlinDeresiewicz>(Body{m, R, v0, Vec3::Zero()}, opt);
        const Vec3 vcp = r.velocity_a + r.angular_velocity_a.cross(Vec3(0, 0, -R));
        csv.row({double(which), deg, r.velocity_a.x() / v0.x(), std::abs(r.angular_velocity_a.y()),
                 std::atan2(vcp.x(), vcp.z()) * 180.0 / pi});
      }
    }
  }

  // Tests 5-8: rigid-body sliding limit.
  auto sliding_row = [&](io::CsvWriter& csv, double x, const chung_ooi::ImpactResult& r,
                         const chung_ooi::RigidBodyOutcome& rb, int axis_v, int axis_w) {
    csv.row({x, r.velocity_a[axis_v], rb.velocity_a[axis_v], r.angular_velocity_a[axis_w],
             rb.angular_velocity_a[axis_w], rb.slides ? 1.0 : 0.0});
  };
  const std::vector<std::string> cols = {"x",
                                         "velocity_t_m_s",
                                         "theory_velocity_t_m_s",
                                         "angular_velocity_rad_s",
                                         "theory_angular_velocity_rad_s",
                                         "theory_slides"};
  // The default law's friction impulse in gross sliding: mu * integral |F_n| (its tensile tail
  // included), in units of m* |v_n| (damped_hertz_impulses); 2 for e = 1.
  const double abs_impulse_e05 = chung_ooi::damped_hertz_impulses(0.5).abs_impulse;
  {
    const double R = 1e-5, vn = 5.0, mu = 0.3;
    for (int which = 0; which < 2; ++which) {
      io::CsvWriter csv(out / (which == 0 ? "test5.csv" : "test5_polyethylene.csv"), cols);
      const Material m =
          chung_ooi::with(which == 0 ? chung_ooi::steel() : chung_ooi::polyethylene(), 1.0, mu);
      const Body b0{m, R, Vec3::Zero(), Vec3::Zero()};
      for (double vt : test5_speeds()) {
        const Body b{m, R, Vec3(vt, 0, -vn), Vec3::Zero()};
        const auto r = chung_ooi::sphere_on_plane(b, opt);
        const auto rb = chung_ooi::rigid_body_sliding(Vec3::UnitZ(), 1.0, mu, 1 / chung_ooi::sphere_mass(b0),
                                                      chung_ooi::sphere_inv_inertia(b0), R, b.velocity,
                                                      Vec3::Zero(), 0, 0, 0, Vec3::Zero(), Vec3::Zero());
        sliding_row(csv, vt, r, rb, 0, 1);
      }
    }
  }
  // Test 6 as in the paper: a sphere spinning about y hits the plane z = 0 at Vn = 0.2 m/s.
  for (int which = 0; which < 2; ++which) {
    io::CsvWriter csv(out / (which == 0 ? "test6.csv" : "test6_nylon.csv"), cols);
    const Material m =
        chung_ooi::with(which == 0 ? chung_ooi::aluminium_alloy() : chung_ooi::nylon(), 0.5, 0.4);
    const double R = 0.1;
    for (double w : test6_spins()) {
      const Body a{m, R, Vec3(0, 0, -0.2), Vec3(0, w, 0)};
      const auto r = chung_ooi::sphere_on_plane(a, opt);
      const auto rb = chung_ooi::rigid_body_sliding(
          Vec3::UnitZ(), 0.5, 0.4, 1 / chung_ooi::sphere_mass(a), chung_ooi::sphere_inv_inertia(a), R,
          a.velocity, a.angular_velocity, 0, 0, 0, Vec3::Zero(), Vec3::Zero(), abs_impulse_e05);
      sliding_row(csv, w, r, rb, 0, 1);
    }
  }
  // Two spinning spheres (the suite's other form of test 6) and test 8, default law.
  for (int test : {6, 8}) {
    io::CsvWriter csv(out / (test == 6 ? "test6_two_spheres.csv" : "test8.csv"), cols);
    const Material m = chung_ooi::with(chung_ooi::aluminium_alloy(), 0.5, 0.4);
    const double r1 = 0.1, r2 = test == 6 ? 0.1 : 0.5;
    for (double w : {1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 15.0, 20.0, 30.0, 40.0}) {
      const Body a{m, r1, Vec3(0.2, 0, 0), Vec3(0, 0, w)};
      const Body b{m, r2, Vec3(-0.2, 0, 0), test == 6 ? Vec3(0, 0, w) : Vec3::Zero()};
      const auto r = chung_ooi::sphere_on_sphere(a, b, opt);
      const auto rb = chung_ooi::rigid_body_sliding(
          -Vec3::UnitX(), 0.5, 0.4, 1 / chung_ooi::sphere_mass(a), chung_ooi::sphere_inv_inertia(a), r1,
          a.velocity, a.angular_velocity, 1 / chung_ooi::sphere_mass(b), chung_ooi::sphere_inv_inertia(b), r2,
          b.velocity, b.angular_velocity, abs_impulse_e05);
      sliding_row(csv, w, r, rb, 1, 2);
    }
  }
  {
    io::CsvWriter csv(out / "test7.csv", {"angular_velocity_in_rad_s", "angular_velocity_out_a_rad_s",
                                          "angular_velocity_out_b_rad_s", "max_tangential_velocity_m_s"});
    const Material m = chung_ooi::with(chung_ooi::aluminium_alloy(), 0.5, 0.4);
    for (double w : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0}) {
      const Body a{m, 0.1, Vec3(0.2, 0, 0), Vec3(0, 0, w)}, b{m, 0.1, Vec3(-0.2, 0, 0), Vec3(0, 0, -w)};
      const auto r = chung_ooi::sphere_on_sphere(a, b, opt);
      csv.row({w, r.angular_velocity_a.z(), r.angular_velocity_b.z(), r.max_tangential_velocity});
    }
  }
  std::cout << "largest relative error against theory (tests 1, 2, 3 unclamped, 4 sliding): " << worst
            << "\n";
  io::run_plot_script(std::filesystem::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", out);
  std::cout << "wrote " << out.string() << "/test1.csv ... test8.csv and PNG figures\n";
  return worst < 0.02 ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
