#pragma once
/// \file
/// The particle transport coefficient of the branched slot (dissertation 6.2.2, eq. 6.8):
///     PTC = (m_dot_3 / m_dot_1) / beta,
/// m_dot_1 and m_dot_3 the mass rates at counters 1 (main slot, before the branch) and 3 (in
/// the branch), each the slope of the least-squares line through the counter's cumulative mass
/// versus time from the first arrival at counter 3 on (6.2.2).
///
/// Uncertainty. Each slope comes with its ordinary-least-squares standard error,
///     se = sqrt( sum r_k^2 / (n - 2) / sum (t_k - <t>)^2 ),   r_k the residuals,
/// and the PTC's by first-order propagation, se_PTC = PTC sqrt((se_3/m_dot_3)^2 + (se_1/m_dot_1)^2).
/// The residuals of a cumulative record are correlated, so this understates the run-to-run
/// scatter; the dissertation's own measure is the spread over seeds (seed_spread: smallest,
/// middle, largest, as its Figure 6.3 error bars).
///
/// The "too few particles" rule (6.2.3, 6.3.2): with n_3 particles at counter 3,
///   - n_3 = 0: PTC reported as zero, noting that none arrived;
///   - 0 < n_3 < minimum_particles: the run-mean estimate (M_3 / M_1) / beta (total masses) is
///     computed; below report_zero_below (0.5) the PTC is reported as zero, noting that a few
///     arrived ("one or two particles corresponds to a PTC of less than 0.5"); otherwise it is
///     not reported (too few for a meaningful mean: the dissertation's beta = 0.01 cases, "at
///     most 7 particles"). The default minimum, 8, is the fewest the dissertation reported
///     (beta = 0.02: "15 and 8 particles").
/// Units: s, kg, kg/s.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/dem/plane_counter.hpp"

namespace proppant::analysis {

/// A least-squares mass rate and its standard error.
struct RateFit {
  double rate = 0.0;            ///< slope [kg/s]
  double standard_error = 0.0;  ///< OLS standard error of the slope [kg/s] (0 for n = 2)
  std::size_t points = 0;       ///< records used
};

/// OLS slope of (time[k], cumulative_mass[k]) over the records with time >= t_start, and its
/// standard error. Needs >= 2 records with a time spread.
inline RateFit fit_mass_rate(const std::vector<double>& time, const std::vector<double>& cumulative_mass,
                             double t_start = -1e300) {
  constexpr const char* who = "fit_mass_rate";
  if (time.size() != cumulative_mass.size())
    throw_invalid(who, "cumulative_mass size - time size",
                  static_cast<double>(cumulative_mass.size()) - static_cast<double>(time.size()), "[0, 0]");
  double st = 0, sm = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (!std::isfinite(time[k]) || !std::isfinite(cumulative_mass[k]))
      throw_invalid(who, "record " + std::to_string(k), std::isfinite(time[k]) ? cumulative_mass[k] : time[k],
                    "finite values");
    if (time[k] < t_start) continue;
    st += time[k];
    sm += cumulative_mass[k];
    ++n;
  }
  if (n < 2) throw_invalid(who, "number of records", static_cast<double>(n), "[2, inf)");
  const double mt = st / static_cast<double>(n), mm = sm / static_cast<double>(n);
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < time.size(); ++k)
    if (time[k] >= t_start) {
      sxy += (time[k] - mt) * (cumulative_mass[k] - mm);
      sxx += (time[k] - mt) * (time[k] - mt);
    }
  if (!(sxx > 0)) throw_invalid(who, "time spread", sxx, "(0, inf)");
  RateFit f;
  f.rate = sxy / sxx;
  f.points = n;
  if (n > 2) {
    const double a = mm - f.rate * mt;
    double ssr = 0;
    for (std::size_t k = 0; k < time.size(); ++k)
      if (time[k] >= t_start) {
        const double r = cumulative_mass[k] - (a + f.rate * time[k]);
        ssr += r * r;
      }
    f.standard_error = std::sqrt(ssr / static_cast<double>(n - 2) / sxx);
  }
  return f;
}

/// What became of a PTC (6.2.3's rule).
enum class PtcStatus {
  reported,     ///< from the two regressions
  zero_none,    ///< reported as zero: no particle arrived at counter 3
  zero_few,     ///< reported as zero: a few arrived, their run-mean PTC < report_zero_below
  not_reported  ///< too few particles for a meaningful mean, and not small enough to call zero
};

/// The too-few-particles rule.
struct PtcRule {
  long long minimum_particles = 8;  ///< n_3 below this takes the rule, >= 2
  double report_zero_below = 0.5;   ///< run-mean PTC below which a few particles count as zero, >= 0
};

struct PtcResult {
  PtcStatus status = PtcStatus::not_reported;
  double ptc = 0.0;             ///< (6.8) [-]; 0 for the zero statuses and not_reported
  double standard_error = 0.0;  ///< propagated OLS standard error [-] (reported only)
  double estimate = 0.0;        ///< run-mean (M_3 / M_1) / beta [-] (0 when M_1 = 0)
  RateFit rate1, rate3;         ///< the two regressions (reported only)
  double first_arrival = 0.0;   ///< time of the first crossing of counter 3 [s] (0 if none)
  long long n1 = 0, n3 = 0;     ///< particles through counters 1 and 3 (whole run)
  std::string note;             ///< one sentence for tables
};

/// PTC (6.8) from the positive-direction records of counters 1 and 3 and beta.
inline PtcResult particle_transport_coefficient(const dem::CrossingRecord& counter1,
                                                const dem::CrossingRecord& counter3, double beta,
                                                PtcRule rule = {}) {
  constexpr const char* who = "particle_transport_coefficient";
  require_in_range(who, "beta", beta, 0.0, 1.0, Bound::open, Bound::closed);
  if (rule.minimum_particles < 2)
    throw_invalid(who, "minimum_particles", static_cast<double>(rule.minimum_particles), "[2, inf)");
  require_non_negative(who, "report_zero_below", rule.report_zero_below);
  PtcResult r;
  r.n1 = counter1.count;
  r.n3 = counter3.count;
  r.estimate = counter1.mass > 0 ? counter3.mass / counter1.mass / beta : 0.0;
  if (r.n3 == 0) {
    r.status = PtcStatus::zero_none;
    r.note = "PTC reported as zero: no particle arrived at counter 3";
    return r;
  }
  r.first_arrival = counter3.time.front();
  if (r.n3 < rule.minimum_particles) {
    if (r.estimate < rule.report_zero_below) {
      r.status = PtcStatus::zero_few;
      r.note = "PTC reported as zero: " + std::to_string(r.n3) +
               " particle(s) arrived at counter 3 (run-mean PTC " +
               proppant::detail::format_value(r.estimate) + " < " +
               proppant::detail::format_value(rule.report_zero_below) + ")";
    } else {
      r.status = PtcStatus::not_reported;
      r.note = "PTC not reported: only " + std::to_string(r.n3) +
               " particle(s) arrived at counter 3 (fewer than " + std::to_string(rule.minimum_particles) +
               ")";
    }
    return r;
  }
  r.rate1 = fit_mass_rate(counter1.time, counter1.cumulative_mass, r.first_arrival);
  r.rate3 = fit_mass_rate(counter3.time, counter3.cumulative_mass, r.first_arrival);
  if (!(r.rate1.rate > 0))
    throw_invalid(who, "counter-1 mass rate after the first arrival at counter 3", r.rate1.rate, "(0, inf)");
  r.status = PtcStatus::reported;
  r.ptc = r.rate3.rate / r.rate1.rate / beta;
  const double e3 = r.rate3.rate > 0 ? r.rate3.standard_error / r.rate3.rate : 0.0;
  const double e1 = r.rate1.standard_error / r.rate1.rate;
  r.standard_error = std::abs(r.ptc) * std::sqrt(e3 * e3 + e1 * e1);
  r.note = "PTC from " + std::to_string(r.n3) + " particles at counter 3";
  return r;
}

/// The spread of reported PTCs over seeds: smallest, middle (median), largest (Figure 6.3's
/// error bars). Zero-status results count as 0; not_reported ones are left out.
struct SeedSpread {
  double low = 0.0, middle = 0.0, high = 0.0;
  std::size_t used = 0;
};
inline SeedSpread seed_spread(const std::vector<PtcResult>& runs) {
  std::vector<double> v;
  for (const auto& r : runs)
    if (r.status != PtcStatus::not_reported) v.push_back(r.ptc);
  if (v.empty()) throw_invalid("seed_spread", "reported runs", 0.0, "[1, inf)");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return {v.front(), n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), v.back(), n};
}

}  // namespace proppant::analysis
