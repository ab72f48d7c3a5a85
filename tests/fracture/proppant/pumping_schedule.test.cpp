// The pumping schedule: the shipped 40/70 slickwater file, exact volumes against an independent
// field-practice computation, and clear errors (file, line, column) for malformed files.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "proppant/fracture/proppant/pumping_schedule.hpp"

using namespace proppant;
using namespace proppant::fracture;

namespace {
const std::filesystem::path shipped =
    std::filesystem::path(PROPPANT_SOURCE_DIR) / "examples/10_planar_fracture/schedule_40_70_slickwater.csv";

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& name, const std::string& text) {
  try {
    (void)PumpingSchedule::read(write(name, text));
  } catch (const IoError& e) {
    return e.what();
  }
  return "accepted";
}

constexpr const char* header = "stage,kind,duration_min,rate_bpm,ppa_start,ppa_end\n";
constexpr double rho_p = 2650.0;
}  // namespace

// Reference: field practice counts proppant as loading x clean fluid, mass = integral of
// ppa(t) [lbm/gal] * q_clean(t) [gal/min] dt, with q_clean = (1 - c) q_slurry; evaluated here by
// composite Simpson quadrature (10^4 panels per stage) of the loading alone, with the clean
// fraction 1 - c = b / (a ppa + b) written out. The schedule's closed-form
// rho_p * integral c Q dt must agree (1e-10: quadrature error).
TEST_CASE("The shipped 40/70 slickwater schedule: stages, volumes, proppant mass",
          "[fracture][proppant][schedule]") {
  const PumpingSchedule s = PumpingSchedule::read(shipped);
  REQUIRE(s.stages().size() == 6);
  CHECK(s.stages().front().kind == StageKind::pad);
  CHECK(s.stages().back().kind == StageKind::flush);
  CHECK(s.end_time() == Approx(55.0 * 60.0).epsilon(1e-15));
  const double bpm = 42.0 * 3.785411784e-3 / 60.0;  // m^3/s per bbl/min (42 US gal of 231 in^3)
  CHECK(s.rate(100.0) == Approx(25.0 * bpm).epsilon(1e-14));
  CHECK(s.slurry_volume(0.0, s.end_time()) == Approx(25.0 * 55.0 * 42.0 * 3.785411784e-3).epsilon(1e-14));
  // Loading at mid-ramp and at the boundary (the later stage starts at its own ppa_start).
  CHECK(s.ppa(15.0 * 60.0) == Approx(0.375).epsilon(1e-14));
  CHECK(s.ppa(20.0 * 60.0) == Approx(0.5).epsilon(1e-14));
  CHECK(s.ppa(5.0 * 60.0) == 0.0);

  const double lbm = 0.45359237, gal = 3.785411784e-3, a = lbm / rho_p;
  double mass_lbm = 0.0;
  for (const auto& st : s.stages()) {
    const int n = 10000;
    const double hstep = st.duration / n;
    const double q_gal_per_s = st.rate / gal;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double p = st.ppa_start + (st.ppa_end - st.ppa_start) * k / n;
      const double f = p * q_gal_per_s * gal / (a * p + gal);  // ppa * clean gal/s
      sum += f * (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0));
    }
    mass_lbm += sum * hstep / 3.0;
  }
  const double mass_kg = rho_p * s.proppant_volume(0.0, s.end_time(), rho_p);
  CHECK(mass_kg == Approx(mass_lbm * lbm).epsilon(1e-10));
  CHECK(mass_lbm == Approx(41512.0).epsilon(1e-4));  // the 41,500 lbm the file's comment quotes
  // Over a part of a ramp, exact too: the average inlet concentration of a step.
  const double t0 = 21.0 * 60.0, t1 = 23.5 * 60.0;
  const double c_avg = s.average_inlet_concentration(t0, t1, rho_p);
  CHECK(c_avg > s.inlet_concentration(t0, rho_p));
  CHECK(c_avg < s.inlet_concentration(t1, rho_p));
  CHECK(s.max_inlet_concentration(rho_p) == Approx(units::ppa_to_volume_fraction(2.0, rho_p)).epsilon(1e-15));
  // The 15 bbl/min variant keeps the stages and scales every volume by 15/25.
  const PumpingSchedule s15 = s.with_rate(15.0 * bpm);
  CHECK(s15.proppant_volume(0.0, s15.end_time(), rho_p) ==
        Approx(0.6 * s.proppant_volume(0.0, s.end_time(), rho_p)).epsilon(1e-13));
  // A step that lands on the end by rounding is at the end; beyond that is an error.
  CHECK(s.rate(s.end_time() * (1.0 + 1e-13)) == s.stages().back().rate);
  CHECK_THROWS_WITH(s.rate(s.end_time() * 1.001),
                    Catch::Contains("PumpingSchedule::stage_index: t = 3303.3"));
  CHECK(s.stage_end_times().size() == 6);
  CHECK(s.stage_end_times()[1] == Approx(20.0 * 60.0).epsilon(1e-15));
}

TEST_CASE("Malformed schedule files are rejected naming file, line and column",
          "[fracture][proppant][schedule]") {
  CHECK_THROWS_WITH(PumpingSchedule::read("/nonexistent/schedule.csv"),
                    Catch::Contains("cannot open /nonexistent/schedule.csv"));
  const std::string h = header;
  CHECK_THAT(error_of("s1.csv", "stage,kind,minutes,rate_bpm,ppa_start,ppa_end\npad,pad,1,1,0,0\n"),
             Catch::Contains("s1.csv:1:1: expected the header"));
  CHECK_THAT(error_of("s2.csv", "# c\n" + h + "pad,pad,10,25,0\n"),
             Catch::Contains("s2.csv:3:1: a stage has 6 fields") && Catch::Contains("found 5"));
  CHECK_THAT(error_of("s3.csv", h + "pad,pad,10,2x5,0,0\n"),
             Catch::Contains("s3.csv:2:12: field 4 (rate_bpm): \"2x5\" is not a finite number"));
  CHECK_THAT(error_of("s4.csv", h + "pad, pad, -3, 25, 0, 0\n"),
             Catch::Contains("s4.csv:2:11: stage \"pad\": duration_min = -3 is outside (0, inf)"));
  CHECK_THAT(error_of("s5.csv", h + "pad,pad,10,25,0.5,0\n"),
             Catch::Contains("s5.csv:2:15: stage \"pad\": a pad stage must have ppa_start = ppa_end = 0"));
  CHECK_THAT(
      error_of("s6.csv", h + "p,sand,10,25,1,1\n"),
      Catch::Contains("s6.csv:2:3: field 2 (kind): \"sand\" is not one of pad, proppant, flush, shut-in"));
  CHECK_THAT(error_of("s7.csv", h + "p,proppant,10,0,1,1\n"),
             Catch::Contains("s7.csv:2:15: stage \"p\": rate_bpm = 0 is only allowed in a shut-in stage"));
  CHECK_THAT(error_of("s8.csv", h), Catch::Contains("no stages after the header"));
  CHECK_THAT(error_of("s9.csv", h + "ramp,proppant,10,25,0,0\n"),
             Catch::Contains("a proppant stage needs ppa_start or ppa_end > 0"));
  CHECK_THAT(error_of("s10.csv", h + "shut,shut-in,30,5,0,0\n"),
             Catch::Contains("s10.csv:2:17: stage \"shut\": a shut-in stage must have rate_bpm = 0"));
  // Windows line ends, comments and blank lines are fine; a shut-in stage is allowed.
  const auto ok = PumpingSchedule::read(
      write("ok.csv", "# x\r\n\r\n" + std::string(header) + "pad,pad,1,10,0,0\r\nshut,shut-in,2,0,0,0\r\n"));
  CHECK(ok.stages().size() == 2);
  CHECK(ok.rate(90.0) == 0.0);
  // Built in code: errors name the stage.
  CHECK_THROWS_WITH(PumpingSchedule({{"r", StageKind::proppant, 60.0, 0.1, -1.0, 1.0}}),
                    Catch::Contains("stage 1 (\"r\"): ppa_start = -1 is outside [0, inf)"));
  CHECK_THROWS_WITH(PumpingSchedule({}), Catch::Contains("no stages"));
  CHECK_THROWS_WITH(ok.rate(200.0), Catch::Contains("t = 200"));
}
