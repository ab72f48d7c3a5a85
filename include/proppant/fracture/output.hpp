#pragma once
/// \file
/// Output of a planar fracture run: VTK snapshots of the fracture plane as an image grid
/// (ParaView opens .vti directly; x along the length, z in height, one cell thick), a CSV dump of
/// the cell fields for the examples' PNG maps, and a progress line with an estimated time to go.
///
/// ETA. Radial and height-contained runs take time steps that grow with t, so progress is
/// measured in log time, f = ln(t/t0)/ln(t_end/t0) (t0 the start time; linear in t when t0 = 0),
/// and ETA = elapsed (1 - f)/f.
/// Units: SI.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "proppant/fracture/state.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/vtk_fields.hpp"

namespace proppant::fracture {

/// Extra per-cell fields for snapshots (proppant concentration, ...): name and one value per cell.
struct ExtraField {
  std::string name;
  VecX values;
};

/// Write the fracture plane as VTK ImageData: width, fluid pressure, net pressure, cell status
/// (0 rock, 1 channel, 2 tip), filling fraction, arrival time, leaked volume per area, extras.
inline void write_fracture_vtk(const std::filesystem::path& path, const FractureState& s, const VecX& sigma,
                               const std::vector<ExtraField>& extra = {}) {
  const Mesh& m = s.mesh;
  const std::size_t n = static_cast<std::size_t>(m.size());
  std::vector<io::VtkCellScalars> f;
  auto add = [&](const std::string& name, auto&& value) {
    io::VtkCellScalars a{name, std::vector<double>(n)};
    for (std::size_t c = 0; c < n; ++c) a.values[c] = value(static_cast<Index>(c));
    f.push_back(std::move(a));
  };
  std::vector<double> fill(n, 0.0);
  for (Index c : s.footprint.channel) fill[static_cast<std::size_t>(c)] = 1.0;
  for (const FrontCell& t : s.footprint.tip) fill[static_cast<std::size_t>(t.cell)] = t.fill;
  add("width", [&](Index c) { return s.w[c]; });
  add("pressure", [&](Index c) { return s.footprint.status[static_cast<std::size_t>(c)] ? s.p[c] : 0.0; });
  add("net_pressure",
      [&](Index c) { return s.footprint.status[static_cast<std::size_t>(c)] ? s.p[c] - sigma[c] : 0.0; });
  add("status", [&](Index c) { return double(s.footprint.status[static_cast<std::size_t>(c)]); });
  add("fill", [&](Index c) { return fill[static_cast<std::size_t>(c)]; });
  add("arrival_time", [&](Index c) { return std::isnan(s.arrival[c]) ? -1.0 : s.arrival[c]; });
  add("leaked_per_area", [&](Index c) { return s.leaked[c] / m.cell_area(); });
  add("sigma_hmin", [&](Index c) { return sigma[c]; });
  for (const ExtraField& e : extra) add(e.name, [&](Index c) { return e.values[c]; });
  io::write_vtk_image(path, {m.nx(), m.nz(), 1}, Vec3(m.x_min(), m.z_min(), 0.0),
                      Vec3(m.hx(), m.hz(), m.hx()), f);
}

/// Write the cell fields as CSV (x, z, width, pressure, net_pressure, status, extras) for plots.
inline void write_fracture_csv(const std::filesystem::path& path, const FractureState& s, const VecX& sigma,
                               const std::vector<ExtraField>& extra = {}) {
  std::vector<std::string> cols = {"x", "z", "width", "pressure", "net_pressure", "status"};
  for (const ExtraField& e : extra) cols.push_back(e.name);
  io::CsvWriter csv(path, cols);
  for (Index c = 0; c < s.mesh.size(); ++c) {
    const bool in = s.footprint.status[static_cast<std::size_t>(c)] != 0;
    std::vector<double> row = {s.mesh.x(c),
                               s.mesh.z(c),
                               s.w[c],
                               in ? s.p[c] : 0.0,
                               in ? s.p[c] - sigma[c] : 0.0,
                               double(s.footprint.status[static_cast<std::size_t>(c)])};
    for (const ExtraField& e : extra) row.push_back(e.values[c]);
    csv.row(row);
  }
}

/// Progress line with an estimated time to go, at most every `interval` seconds of wall time.
class Progress {
 public:
  Progress(double t_start, double t_end, double interval = 2.0, std::ostream* os = &std::cerr)
      : t0_(t_start), t1_(t_end), interval_(interval), os_(os), start_(clock::now()), last_(start_) {}

  /// Fraction done at simulated time t (log time when t0 > 0).
  double fraction(double t) const {
    if (t0_ > 0 && t1_ > t0_) return std::clamp(std::log(t / t0_) / std::log(t1_ / t0_), 0.0, 1.0);
    return t1_ > t0_ ? std::clamp((t - t0_) / (t1_ - t0_), 0.0, 1.0) : 1.0;
  }
  /// Seconds of wall time still to go, from the rate so far (infinity before any progress).
  double eta(double t) const {
    const double f = fraction(t), el = elapsed();
    return f > 0 ? el * (1 - f) / f : std::numeric_limits<double>::infinity();
  }
  double elapsed() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

  /// Print "t = ..., step, note, done %, ETA" if the interval has passed (or force).
  void report(double t, int step, const std::string& note, bool force = false) {
    const auto now = clock::now();
    if (!os_ || (!force && std::chrono::duration<double>(now - last_).count() < interval_)) return;
    last_ = now;
    char buf[256];
    std::snprintf(buf, sizeof buf, "t = %.4g s (step %d) %s  %5.1f %%  elapsed %.1f s  ETA %.1f s\n", t, step,
                  note.c_str(), 100.0 * fraction(t), elapsed(), eta(t));
    *os_ << buf << std::flush;
  }

 private:
  using clock = std::chrono::steady_clock;
  double t0_, t1_, interval_;
  std::ostream* os_;
  clock::time_point start_, last_;
};

}  // namespace proppant::fracture
