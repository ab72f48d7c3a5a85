#pragma once
// The chapter 3 figures of example 07 as sweeps (io/sweep.hpp): each figure is a list of CaseSpec
// run in worker processes (--workers K) and gathered into one CSV in case order (byte-identical
// for any K). Per-case CPU times go to timing/*.txt beside it (not into the CSV: they differ run
// to run) and are summed into timings.csv.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cases.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/sweep.hpp"

namespace slot07 {

/// How the figures run: full (the --all scale) or quick (ctest), with optional overrides.
struct Scale {
  bool quick = false;
  double t_end = 0.0;   // 0: the figure's own
  int cells_per_d = 0;  // 0: 6 (full) or 3 (quick)
  double cfl = 0.0;     // 0: CaseSpec's default
  int workers = 1;
  int stride = 1;  // every stride-th value of each parameter list (a coarser figure)
  std::vector<std::string> argv;
  std::filesystem::path out;

  int cells() const { return cells_per_d > 0 ? cells_per_d : (quick ? 3 : 6); }
  double time(double full) const { return t_end > 0.0 ? t_end : (quick ? 0.002 : full); }
  /// Full list, or its first and last entries (quick).
  /// Full list, every stride-th entry of it, or its first and last entries (quick).
  std::vector<double> pick(std::vector<double> v) const {
    if (quick && v.size() > 2) return {v.front(), v.back()};
    std::vector<double> every;
    for (std::size_t i = 0; i < v.size(); i += static_cast<std::size_t>(stride)) every.push_back(v[i]);
    return every;
  }
};

/// A summary figure's columns: the case's parameters and its measured ratios.
inline const std::vector<std::string>& summary_columns() {
  static const std::vector<std::string> c = {"d_over_w",
                                             "c_nominal",
                                             "seed",
                                             "re",
                                             "consistency",
                                             "flow_index",
                                             "diameter",
                                             "rho_p",
                                             "youngs",
                                             "leak",
                                             "y0_over_d",
                                             "c",
                                             "particles",
                                             "up_over_uf",
                                             "up_over_uf_modified",
                                             "up_over_umax",
                                             "faxen_up_over_umax",
                                             "h_5_2",
                                             "slot_model_3_17"};
  return c;
}

inline std::vector<double> summary_row(const CaseSpec& s, const CaseResult& r) {
  const double cr = s.kind == Kind::single ? 0.0 : r.c_real;
  const bool slot = s.kind != Kind::uniform;
  return {s.d_over_w,
          s.c,
          static_cast<double>(s.seed),
          s.re,
          s.consistency,
          s.flow_index,
          s.diameter,
          s.rho_p,
          s.youngs,
          s.leak,
          s.y0_over_d,
          cr,
          r.particles,
          r.up_over_uf,
          r.up_over_u,
          slot ? r.up_over_umax : 0.0,
          r.faxen,
          slot ? h_5_2(cr, s.d_over_w) : 1.0 - cr,
          slot ? slot_model_3_17(cr, s.d_over_w) : 1.0 - cr};
}

/// The rows of one figure's CSV from its cases' results.
using RowsOf = std::function<io::SweepRows(const CaseSpec&, const CaseResult&)>;

struct Figure {
  std::string name;  // "3_10"
  std::vector<std::string> columns;
  std::vector<CaseSpec> cases;
  RowsOf rows;
};

/// Run one figure as a sweep; write <out>/figure_<name>.csv and its case timings. Returns the
/// sweep's exit status (0: every case ran). In a worker process this runs its share and exits.
inline int run_figure(const Figure& f, const Scale& sc, std::ostream& log) {
  io::SweepSpec spec;
  spec.columns = f.columns;
  spec.cases = f.cases.size();
  const auto tdir = sc.out / "timing";
  auto fn = [&](const io::SweepCase& k) {
    const CaseSpec& s = f.cases[k.index];
    const CaseResult r = run_case(s);
    std::filesystem::create_directories(tdir);
    std::ofstream t(tdir / ("figure_" + f.name + "_case_" + std::to_string(k.index) + ".txt"));
    t << r.cpu_s << ' ' << r.steps << ' ' << r.particles << '\n';
    return f.rows(s, r);
  };
  io::SweepOptions opt;
  opt.processes = std::max(1, std::min<int>(sc.workers, static_cast<int>(f.cases.size())));
  opt.argv = sc.argv;
  const auto report = io::run_sweep(spec, fn, opt);
  if (io::in_sweep_worker()) return 0;
  report.write(sc.out / ("figure_" + f.name + ".csv"), log);
  double cpu = 0.0, steps = 0.0;
  for (std::size_t i = 0; i < f.cases.size(); ++i) {
    std::ifstream t(tdir / ("figure_" + f.name + "_case_" + std::to_string(i) + ".txt"));
    double a = 0.0, b = 0.0;
    if (t >> a >> b) {
      cpu += a;
      steps += b;
    }
  }
  const auto tf = sc.out / "timings.csv";
  const bool fresh = !std::filesystem::exists(tf);
  std::ofstream tt(tf, std::ios::app);
  if (fresh) tt << "figure,cases,cpu_s,steps,failed\n";
  tt << f.name << ',' << f.cases.size() << ',' << cpu << ',' << steps << ',' << report.errors().size()
     << '\n';
  log << "figure " << f.name << ": " << f.cases.size() << " cases, " << report.errors().size() << " failed, "
      << cpu << " s CPU in the cases\n";
  return report.exit_status();
}

/// Parse a sweep CSV (header + numeric rows) back, for tables derived from it.
inline std::vector<std::vector<double>> read_rows(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> out;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    out.push_back(std::move(row));
  }
  return out;
}

// ---- the figures ------------------------------------------------------------------------------

/// Simulated time of a multi-particle case at the --all scale [s]: 0.06 s (the dissertation ran
/// 0.1 s; 0.06 s keeps --all within the hour on 2 cores, docs/performance.md), averaged
/// over its second half (the mean response at d/W 0.1 takes ~0.02 s, Figure 3.8).
inline constexpr double multi_t_end = 0.06;

inline CaseSpec base(const Scale& sc, Kind k, double t_full) {
  CaseSpec s;
  s.kind = k;
  s.cells_per_d = sc.cells();
  s.t_end = sc.time(t_full);
  if (sc.cfl > 0.0) s.cfl = sc.cfl;
  return s;
}

/// Run the mu and d variants over the same number of viscous times as the base case (d 0.4 mm,
/// mu 1e-3 Pa s): at equal Re_s and d/W the time scale W^2 rho / mu (and the particle response
/// time rho_p d^2 / (18 mu)) grows as d^2 / mu, while the step count for a given dimensionless
/// time stays the same (U t / h is unchanged). Without it the mu 2e-4 case would stop at 1/5 and
/// the d 1 mm case at 1/6.25 of the base case's dimensionless time, before the particle responds.
inline void scale_viscous_time(CaseSpec& s) {
  if (s.flow_index != 1.0) return;
  const double f = (1.0e-3 / s.consistency) * (s.diameter / 4.0e-4) * (s.diameter / 4.0e-4);
  s.t_end *= f;
}

inline RowsOf summary_rows() {
  return [](const CaseSpec& s, const CaseResult& r) { return io::SweepRows{summary_row(s, r)}; };
}

/// Figure 3.2: single-particle transients at the centre and near the wall (d/W 0.1, Re_s 1).
inline Figure figure_3_2(const Scale& sc) {
  Figure f{"3_2", {"position", "t", "up_over_uf_modified"}, {}, {}};
  for (const double y0 : {-1.0, 0.6}) {
    CaseSpec s = base(sc, Kind::single, 0.1);
    s.re = 1.0;
    s.y0_over_d = y0;
    s.average_from = 0.75;
    f.cases.push_back(s);
  }
  f.rows = [](const CaseSpec& s, const CaseResult& r) {
    io::SweepRows rows;
    for (const auto& [t, v] : r.transient) rows.push_back({s.y0_over_d < 0.0 ? 0.0 : 1.0, t, v});
    return rows;
  };
  return f;
}

/// Single particles at the centre plane and near the wall vs d/W at Re_s 1 (Figure 3.3, against
/// Faxen's free-sphere value; Staben et al.'s tables are not public here).
inline Figure figure_3_3(const Scale& sc) {
  Figure f{"3_3", summary_columns(), {}, summary_rows()};
  for (const double dw : sc.pick({0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}))
    for (const double y0 : {-1.0, 0.6}) {
      CaseSpec s = base(sc, Kind::single, 0.1);
      s.re = 1.0;
      s.d_over_w = dw;
      s.y0_over_d = y0;
      s.average_from = 0.75;
      f.cases.push_back(s);
    }
  return f;
}

/// Single particle on the centre plane vs d/W: Re_s 1 / 1000 / 2000, mu 2e-4, d 1 mm, fluid loss
/// (Figure 3.4), and power-law n 0.2, K 0.1 (Figure 3.5).
inline Figure figure_3_4(const Scale& sc, bool power_law) {
  Figure f{power_law ? "3_5" : "3_4", summary_columns(), {}, summary_rows()};
  for (const double dw : sc.pick({0.1, 0.3, 0.5, 0.7})) {
    CaseSpec s = base(sc, Kind::single, 0.1);
    s.d_over_w = dw;
    s.average_from = 0.75;
    if (power_law) {
      s.consistency = 0.1;
      s.flow_index = 0.2;
      f.cases.push_back(s);
      continue;
    }
    std::vector<CaseSpec> v(6, s);
    v[0].re = 1.0;
    v[2].re = 2000.0;
    v[3].consistency = 2.0e-4;
    v[4].diameter = 1.0e-3;
    v[5].leak = 1.0e-5;  // 3.6.2: four orders of magnitude below <u_f> 0.125 m/s
    scale_viscous_time(v[3]);
    scale_viscous_time(v[4]);
    if (sc.quick) v.resize(2);
    for (const auto& c : v) f.cases.push_back(c);
  }
  return f;
}

/// Uniform flow (3.4): <u_p>/<u_f> vs c at Re_p 10 and 100 (Figure 3.6; the (1 - c) law (3.16)).
inline Figure figure_3_6(const Scale& sc) {
  Figure f{"3_6", summary_columns(), {}, summary_rows()};
  for (const double re : sc.pick({10.0, 100.0}))
    for (const double c : sc.pick({0.05, 0.1, 0.15, 0.2, 0.25})) {
      CaseSpec s = base(sc, Kind::uniform, 0.1);
      s.re = re;
      s.c = c;
      s.d_over_w = 0.0;
      f.cases.push_back(s);
    }
  return f;
}

/// Figures 3.8 and 3.9: d/W 0.1, c 0.15, Re_s 1000: per-particle u_p/U across the slot and the
/// 9-bin concentration at four times, and the mean transient (the ~0.02 s response).
inline Figure figure_3_8(const Scale& sc) {
  Figure f{"3_8", {"t", "kind", "y_over_w", "value"}, {}, {}};
  CaseSpec s = base(sc, Kind::multi, multi_t_end);
  s.snapshots = {0.0, 0.25 * s.t_end, 0.5 * s.t_end, s.t_end};
  f.cases.push_back(s);
  // kind 0: a particle (y/W, u_p/U); 1: a bin (centre y/W, c); 2: the mean transient (-, mean u_p/U)
  f.rows = [](const CaseSpec&, const CaseResult& r) {
    io::SweepRows rows;
    for (const auto& sn : r.snaps) {
      for (std::size_t i = 0; i < sn.y_over_w.size(); ++i)
        rows.push_back({sn.t, 0.0, sn.y_over_w[i], sn.up_over_u[i]});
      for (std::size_t b = 0; b < sn.bins.size(); ++b)
        rows.push_back({sn.t, 1.0, (static_cast<double>(b) + 0.5) / 9.0, sn.bins[b]});
    }
    for (const auto& [t, v] : r.transient) rows.push_back({t, 2.0, 0.0, v});
    return rows;
  };
  return f;
}

/// Figure 3.10: <u_p>/<u_f> vs d/W at c 0.15 with seeds 1-3; Figure 3.11: c 0.05, 0.1, 0.2, 0.25
/// with seed 1 (its c 0.15 points are Figure 3.10's).
inline Figure figure_h(const Scale& sc, bool three_seeds) {
  Figure f{three_seeds ? "3_10" : "3_11", summary_columns(), {}, summary_rows()};
  const auto dws = sc.pick({0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9});
  const std::vector<double> cs = three_seeds ? std::vector<double>{0.15} : sc.pick({0.05, 0.1, 0.2, 0.25});
  for (const double dw : dws)
    for (const double c : cs)
      for (int seed = 1; seed <= (three_seeds && !sc.quick ? 3 : 1); ++seed) {
        CaseSpec s = base(sc, Kind::multi, multi_t_end);
        s.d_over_w = dw;
        s.c = c;
        s.seed = seed;
        f.cases.push_back(s);
      }
  return f;
}

/// Figures 3.13-3.15: c 0.15 vs d/W with one parameter changed: Re_s 2000, mu 2e-4, d 1 mm, fluid
/// loss (3.13, with the base case); power law n 0.2, K 0.1 (3.14); E 50 MPa, nu 0.25, rho_p 3600
/// (3.15).
inline Figure figure_3_13(const Scale& sc, const std::string& which) {
  Figure f{which, summary_columns(), {}, summary_rows()};
  for (const double dw : sc.pick({0.1, 0.3, 0.5, 0.7})) {
    CaseSpec s = base(sc, Kind::multi, multi_t_end);
    s.d_over_w = dw;
    std::vector<CaseSpec> v;
    if (which == "3_13") {
      // v[0]: the base case (Figure 3.10's seed 1 at the same scale), so that 3.13-3.15 compare
      // with a base run at their own resolution and t_end (figures.py takes it from here).
      v.assign(5, s);
      v[1].re = 2000.0;
      v[2].consistency = 2.0e-4;
      v[3].diameter = 1.0e-3;
      v[4].leak = 1.0e-5;
      scale_viscous_time(v[2]);
      scale_viscous_time(v[3]);
    } else if (which == "3_14") {
      v.assign(1, s);
      v[0].consistency = 0.1;
      v[0].flow_index = 0.2;
    } else {
      v.assign(2, s);
      v[0].youngs = 5.0e7;
      v[0].poisson = 0.25;
      v[1].rho_p = 3600.0;
    }
    if (sc.quick) v.resize(1);
    for (const auto& c : v) f.cases.push_back(c);
  }
  return f;
}

/// Flow and gravity together (beyond the dissertation): combined.csv rows.
inline Figure figure_settling(const Scale& sc) {
  Figure f{
      "combined", {"d_over_w", "c", "up_x_over_uf", "settling_velocity", "settling_velocity_liu"}, {}, {}};
  for (const double dw : sc.pick({0.1, 0.3, 0.5}))
    for (const double c : sc.pick({0.05, 0.15})) {
      CaseSpec s = base(sc, Kind::multi, multi_t_end);
      s.d_over_w = dw;
      s.c = c;
      s.gravity = true;
      f.cases.push_back(s);
    }
  f.rows = [](const CaseSpec& s, const CaseResult& r) {
    CaseSpec q = s;
    q.c = r.c_real;
    return io::SweepRows{
        {s.d_over_w, r.c_real, r.up_over_u * r.u_modified / r.uf_measured, r.settling, liu_5_1(q)}};
  };
  return f;
}

}  // namespace slot07
