// The particle transport coefficient (analysis/ptc.hpp, eq. 6.8) on synthetic counter records:
// the regression and its standard error against a hand computation, exact rates, Poisson
// arrivals against the known rates, the too-few-particles rule of 6.2.3, the seed spread.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "proppant/analysis/ptc.hpp"
#include "proppant/core/rng.hpp"

using namespace proppant;
using namespace proppant::analysis;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// A counter record of particles of mass m crossing at the given times.
dem::CrossingRecord record(const std::vector<double>& times, double m) {
  dem::CrossingRecord r;
  for (double t : times) {
    ++r.count;
    r.mass += m;
    r.time.push_back(t);
    r.cumulative_mass.push_back(r.mass);
  }
  return r;
}
std::vector<double> regular(double t0, double rate, double t_end) {
  std::vector<double> t;
  for (double s = t0; s <= t_end; s += 1.0 / rate) t.push_back(s);
  return t;
}
std::vector<double> poisson(double t0, double rate, double t_end, Rng& rng) {
  std::vector<double> t;
  double s = t0;
  while (true) {
    s += -std::log(1.0 - rng.uniform()) / rate;
    if (s > t_end) return t;
    t.push_back(s);
  }
}
}  // namespace

TEST_CASE("fit_mass_rate: slope and OLS standard error equal the hand computation", "[analysis][ptc]") {
  // (0,0), (1,1), (2,3), (3,3): <t> 1.5, <M> 1.75, Sxx 5, Sxy 5.5 -> slope 1.1, intercept 0.1,
  // residuals -0.1, -0.2, 0.7, -0.4, SSR 0.70, se = sqrt(0.70 / 2 / 5) = sqrt(0.07).
  const RateFit f = fit_mass_rate({0, 1, 2, 3}, {0, 1, 3, 3});
  CHECK_THAT(f.rate, WithinRel(1.1, 1e-14));
  CHECK_THAT(f.standard_error, WithinRel(std::sqrt(0.07), 1e-13));
  CHECK(f.points == 4);
  // From t_start = 1: (1,1), (2,3), (3,3): slope 1, residuals -1/3, 2/3, -1/3, se = sqrt((2/3)/1/2).
  const RateFit g = fit_mass_rate({0, 1, 2, 3}, {0, 1, 3, 3}, 1.0);
  CHECK_THAT(g.rate, WithinRel(1.0, 1e-14));
  CHECK_THAT(g.standard_error, WithinRel(std::sqrt(1.0 / 3.0), 1e-13));
  CHECK_THROWS_AS(fit_mass_rate({0, 1}, {0}), InvalidParameter);
  CHECK_THROWS_AS(fit_mass_rate({0, 1, 2}, {0, 1, 2}, 1.5), InvalidParameter);  // one record left
  CHECK_THROWS_AS(fit_mass_rate({1, 1, 1}, {0, 1, 2}), InvalidParameter);       // no time spread
  CHECK_THROWS_AS(fit_mass_rate({0, NAN, 2}, {0, 1, 2}), InvalidParameter);
}

TEST_CASE("PTC (6.8) of regular arrivals is the ratio of the rates over beta, exactly", "[analysis][ptc]") {
  // Counter 1 at 2000 particles/s from t = 0, counter 3 at 100 /s from t = 0.1 s, beta 0.05:
  // PTC = (100 / 2000) / 0.05 = 1, with zero regression error (exactly linear records).
  const double m = 8.9e-8;
  const auto c1 = record(regular(0.0, 2000.0, 0.5), m);
  const auto c3 = record(regular(0.1, 100.0, 0.5), m);
  const PtcResult r = particle_transport_coefficient(c1, c3, 0.05);
  CHECK(r.status == PtcStatus::reported);
  CHECK_THAT(r.ptc, WithinRel(1.0, 1e-9));
  CHECK(r.standard_error < 1e-6);
  CHECK_THAT(r.first_arrival, WithinAbs(0.1, 1e-12));
  CHECK(r.n3 == static_cast<long long>(c3.time.size()));
  // The fit starts at the first arrival at counter 3: a slower counter-1 rate before it is ignored.
  auto early = regular(0.0, 500.0, 0.1 - 1e-9);
  auto late = regular(0.1, 2000.0, 0.5);
  early.insert(early.end(), late.begin(), late.end());
  const PtcResult s = particle_transport_coefficient(record(early, m), c3, 0.05);
  CHECK_THAT(s.ptc, WithinRel(1.0, 1e-3));
}

TEST_CASE("PTC of Poisson arrivals recovers the true value within its uncertainty over seeds",
          "[analysis][ptc]") {
  // True PTC = (150 / 1800) / 0.1 = 0.8333. 60 seeds of 2 s each (~300 particles at counter 3,
  // ~6 % scatter per run): the mean is within 3 % of the truth (4 standard deviations of the
  // mean), the seed spread brackets it.
  const double truth = (150.0 / 1800.0) / 0.1;
  std::vector<PtcResult> runs;
  double sum = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    Rng rng(seed);
    const auto c1 = record(poisson(0.0, 1800.0, 2.0, rng), 1.0);
    const auto c3 = record(poisson(0.0, 150.0, 2.0, rng), 1.0);
    runs.push_back(particle_transport_coefficient(c1, c3, 0.1));
    REQUIRE(runs.back().status == PtcStatus::reported);
    CHECK(runs.back().standard_error > 0.0);
    sum += runs.back().ptc;
  }
  CHECK_THAT(sum / 60.0, WithinRel(truth, 0.03));
  const SeedSpread spread = seed_spread(runs);
  CHECK(spread.low < truth);
  CHECK(spread.high > truth);
  CHECK_THAT(spread.middle, WithinRel(truth, 0.1));
  CHECK(spread.used == 60);
}

TEST_CASE("The too-few-particles rule of 6.2.3: zero, a few (< 0.5), too few, enough", "[analysis][ptc]") {
  const auto c1 = record(regular(0.0, 2000.0, 0.5), 1.0);  // ~1000 particles
  // None arrived: reported as zero, saying so.
  const PtcResult none = particle_transport_coefficient(c1, dem::CrossingRecord{}, 0.005);
  CHECK(none.status == PtcStatus::zero_none);
  CHECK(none.ptc == 0.0);
  CHECK(none.note.find("no particle") != std::string::npos);
  // Two particles at beta 0.005: run-mean PTC 2 / 1000 / 0.005 = 0.40 < 0.5 -> zero, "a few".
  const PtcResult few = particle_transport_coefficient(c1, record({0.2, 0.4}, 1.0), 0.005);
  CHECK(few.status == PtcStatus::zero_few);
  CHECK(few.ptc == 0.0);
  CHECK_THAT(few.estimate, WithinRel(2.0 / static_cast<double>(c1.count) / 0.005, 1e-12));
  CHECK(few.note.find("2 particle(s)") != std::string::npos);
  // Seven particles at beta 0.01 (run-mean 0.70): too few to report (the dissertation's beta 0.01).
  const PtcResult seven = particle_transport_coefficient(c1, record(regular(0.1, 17.5, 0.45), 1.0), 0.01);
  REQUIRE(seven.n3 == 7);
  CHECK(seven.status == PtcStatus::not_reported);
  // Eight: reported (the fewest the dissertation reported, beta 0.02).
  const PtcResult eight = particle_transport_coefficient(c1, record(regular(0.1, 20.0, 0.47), 1.0), 0.02);
  REQUIRE(eight.n3 == 8);
  CHECK(eight.status == PtcStatus::reported);
  CHECK_THAT(eight.ptc, WithinRel(20.0 / 2000.0 / 0.02, 1e-6));
  // Invalid input.
  CHECK_THROWS_AS(particle_transport_coefficient(c1, c1, 0.0), InvalidParameter);
  CHECK_THROWS_AS(particle_transport_coefficient(c1, c1, 1.5), InvalidParameter);
  PtcRule bad;
  bad.minimum_particles = 1;
  CHECK_THROWS_AS(particle_transport_coefficient(c1, c1, 0.1, bad), InvalidParameter);
  CHECK_THROWS_AS(seed_spread({seven}), InvalidParameter);
}
