#pragma once
/// \file
/// Save and load of the whole coupled state of a ResolvedSolver (io/checkpoint.hpp's byte
/// format), behind solver/resolved_solver.hpp: one file, four sections,
///   "solver"    the coupled clock: steps taken and the last plan (N, dt_DEM, dt);
///   "flow"      cfd::IncompressibleFlow::save (fields, AB2 history, pressure, drive, clocks);
///   "dem"       dem::Simulation::save (particles, contact history, walls, counters, inserters,
///               the RNG, the DEM clock and its current dt_DEM);
///   "coupling"  the scheme's state carried between steps (FictitiousDomain: the inner momentum
///               per particle id; DirectForcing: the marker forcing F_l, the inner momentum and
///               the last force per particle id).
/// The header names the solver (its composed name) and a digest of the whole configuration:
/// the flow's and the DEM's configuration digests, the scheme's parameters, the coupling
/// interval, the lubrication parameters and the configured DEM step. A checkpoint of another
/// composition or configuration, or a truncated or corrupted file, throws IoError before any
/// state is changed (the reader checks header and every section's checksum first).
/// Not state: the covers, markers, lubrication pairs and prescribed-velocity lists (rebuilt
/// every step), FFT plans.

#include <cstdint>
#include <filesystem>
#include <string>

#include "proppant/io/checkpoint.hpp"

namespace proppant::solver::detail {

/// The friend of ResolvedSolver that reads and writes its private state.
struct SolverCheckpoint {
  template <class S>
  static std::uint64_t digest(const S& s) {
    io::BinaryOut b;
    b << s.flow_.configuration_digest() << s.dem_.configuration_digest()
      << s.coupling_.configuration_digest();
    const auto& iv = s.params_.interval;
    b << iv.fixed_substeps << iv.particle_cfl << iv.max_substeps;
    const auto& lu = s.params_.lubrication;
    b << static_cast<std::uint8_t>(lu.enabled) << lu.cutoff_cells << lu.min_gap_fraction << lu.cutoff_radii
      << lu.resolved_offset_cells;
    b << s.dem_max_step_;
    return io::detail::fnv1a(b.bytes());
  }

  template <class S>
  static void save(const S& s, const std::filesystem::path& file) {
    io::CheckpointWriter w(file, S::checkpoint_kind(), digest(s));
    w.section("solver", [&](io::BinaryOut& o) {
      o << static_cast<std::int64_t>(s.steps_) << static_cast<std::int32_t>(s.plan_.substeps)
        << s.plan_.dem_step << s.plan_.fluid_step << static_cast<std::uint8_t>(s.plan_.courant_exceeded);
    });
    w.section("flow", [&](io::BinaryOut& o) { s.flow_.save(o); });
    w.section("dem", [&](io::BinaryOut& o) { s.dem_.save(o); });
    w.section("coupling", [&](io::BinaryOut& o) { s.coupling_.save(o); });
    w.commit();
  }

  template <class S>
  static void load(S& s, const std::filesystem::path& file) {
    const io::CheckpointReader r(file, S::checkpoint_kind(), digest(s));
    for (const char* name : {"solver", "flow", "dem", "coupling"})
      if (!r.has(name))
        throw IoError("CheckpointReader: " + file.string() + " has no section '" + name + "'");
    r.section("solver", [&](io::BinaryIn& in) {
      std::int64_t steps = 0;
      std::int32_t substeps = 0;
      std::uint8_t exceeded = 0;
      in >> steps >> substeps >> s.plan_.dem_step >> s.plan_.fluid_step >> exceeded;
      if (steps < 0 || substeps < 0)
        throw IoError("checkpoint " + in.where() + ": a negative step count (corrupted file)");
      s.steps_ = static_cast<long>(steps);
      s.plan_.substeps = substeps;
      s.plan_.courant_exceeded = exceeded != 0;
    });
    r.section("flow", [&](io::BinaryIn& in) { s.flow_.load(in); });
    r.section("dem", [&](io::BinaryIn& in) { s.dem_.load(in); });
    r.section("coupling", [&](io::BinaryIn& in) { s.coupling_.load(in); });
  }
};

}  // namespace proppant::solver::detail
