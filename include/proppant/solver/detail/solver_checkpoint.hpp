#pragma once
/// \file
/// Save and load of the whole coupled state of a ResolvedSolver (io/checkpoint.hpp's byte
/// format), behind solver/resolved_solver.hpp: one file, five sections,
///   "configuration" the named configuration entries the header's digest is made of (read
///                   only to name what differs when the digest does not match);
///   "solver"    the coupled clock: steps taken and the last plan (N, dt_DEM, dt);
///   "flow"      cfd::IncompressibleFlow::save (fields, AB2 history, pressure, drive, clocks;
///               k and epsilon of a transported turbulence closure);
///   "dem"       dem::Simulation::save (particles, contact history, walls, counters, inserters,
///               the RNG, the DEM clock and its current dt_DEM);
///   "coupling"  the scheme's state carried between steps (FictitiousDomain: the inner momentum
///               per particle id; DirectForcing: the marker forcing F_l, the inner momentum and
///               the last force per particle id).
/// The header names the solver (its composed name) and a digest of the whole configuration:
/// the flow's and the DEM's configuration digests, the scheme's parameters, the coupling
/// interval, the lubrication parameters, the configured DEM step and, with a transported
/// turbulence closure, the closure's name and every one of its constants (C_mu, C1, C2, the
/// sigmas, the wall function, ...). A checkpoint of another composition or configuration
/// throws IoError naming the entries that differ (from the file's "configuration" section),
/// a truncated or corrupted file throws IoError; both before any state is changed (the reader
/// checks header and every section's checksum first). Loading is all or nothing: the
/// "solver" section is read into temporaries, the current flow, DEM and coupling state is kept
/// in memory while their sections are read, and put back if any of them refuses its section,
/// so a refused load leaves the solver bitwise as it was (tests/solver/checkpoint_refusal.test.cpp).
/// Not state: the covers, markers, lubrication pairs and prescribed-velocity lists (rebuilt
/// every step), FFT plans.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::solver::detail {

/// The friend of ResolvedSolver that reads and writes its private state.
struct SolverCheckpoint {
  using Entries = std::vector<std::pair<std::string, std::string>>;

  /// The configuration as named entries (value as text): what the header digest is made of.
  template <class S>
  static Entries configuration(const S& s) {
    auto num = [](double v) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      return std::string(buf);
    };
    Entries e;
    e.emplace_back("flow configuration digest", std::to_string(s.flow_.configuration_digest()));
    e.emplace_back("DEM configuration digest", std::to_string(s.dem_.configuration_digest()));
    e.emplace_back("coupling scheme configuration digest",
                   std::to_string(s.coupling_.configuration_digest()));
    const auto& iv = s.params_.interval;
    e.emplace_back("interval.fixed_substeps", std::to_string(iv.fixed_substeps));
    e.emplace_back("interval.particle_cfl", num(iv.particle_cfl));
    e.emplace_back("interval.max_substeps", std::to_string(iv.max_substeps));
    const auto& lu = s.params_.lubrication;
    e.emplace_back("lubrication.enabled", lu.enabled ? "1" : "0");
    e.emplace_back("lubrication.cutoff_cells", num(lu.cutoff_cells));
    e.emplace_back("lubrication.min_gap_fraction", num(lu.min_gap_fraction));
    e.emplace_back("lubrication.cutoff_radii", num(lu.cutoff_radii));
    e.emplace_back("lubrication.resolved_offset_cells", num(lu.resolved_offset_cells));
    e.emplace_back("configured DEM step", num(s.dem_max_step_));
    const auto& t = s.flow_.turbulence();
    if constexpr (requires { t.constants(); }) {
      const std::string model(t.name());
      e.emplace_back("turbulence closure", model);
      for (const auto& [name, value] : t.constants()) e.emplace_back(model + " " + name, num(value));
    }
    return e;
  }

  template <class S>
  static std::uint64_t digest(const S& s) {
    return io::detail::fnv1a(entry_bytes(configuration(s)));
  }

  template <class S>
  static void save(const S& s, const std::filesystem::path& file) {
    const Entries config = configuration(s);
    io::CheckpointWriter w(file, S::checkpoint_kind(), io::detail::fnv1a(entry_bytes(config)));
    w.section("configuration", [&](io::BinaryOut& o) { put_entries(o, config); });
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
    const Entries ours = configuration(s);
    const std::uint64_t expected = io::detail::fnv1a(entry_bytes(ours));
    const io::CheckpointReader r = open(file, S::checkpoint_kind(), expected, ours);
    for (const char* name : {"solver", "flow", "dem", "coupling"})
      if (!r.has(name))
        throw IoError("CheckpointReader: " + file.string() + " has no section '" + name + "'");
    // 1. The coupled clock into temporaries.
    std::int64_t steps = 0;
    auto plan = s.plan_;
    r.section("solver", [&](io::BinaryIn& in) {
      std::int32_t substeps = 0;
      std::uint8_t exceeded = 0;
      in >> steps >> substeps >> plan.dem_step >> plan.fluid_step >> exceeded;
      if (steps < 0 || substeps < 0)
        throw IoError("checkpoint " + in.where() + ": a negative step count (corrupted file)");
      plan.substeps = substeps;
      plan.courant_exceeded = exceeded != 0;
    });
    // 2. The parts read their own sections; their present state is kept to be put back.
    io::BinaryOut flow_was, dem_was, coupling_was;
    s.flow_.save(flow_was);
    s.dem_.save(dem_was);
    s.coupling_.save(coupling_was);
    try {
      r.section("flow", [&](io::BinaryIn& in) { s.flow_.load(in); });
      r.section("dem", [&](io::BinaryIn& in) { s.dem_.load(in); });
      r.section("coupling", [&](io::BinaryIn& in) { s.coupling_.load(in); });
    } catch (...) {
      io::BinaryIn f(flow_was.bytes(), "the state before the refused load [flow]");
      s.flow_.load(f);
      io::BinaryIn d(dem_was.bytes(), "the state before the refused load [dem]");
      s.dem_.load(d);
      io::BinaryIn c(coupling_was.bytes(), "the state before the refused load [coupling]");
      s.coupling_.load(c);
      throw;
    }
    // 3. Commit.
    s.steps_ = static_cast<long>(steps);
    s.plan_ = plan;
  }

 private:
  static std::string entry_bytes(const Entries& e) {
    io::BinaryOut b;
    put_entries(b, e);
    return b.bytes();
  }
  static void put_entries(io::BinaryOut& o, const Entries& e) {
    o << static_cast<std::uint64_t>(e.size());
    for (const auto& [name, value] : e) o << name << value;
  }

  /// The reader of `file`; on a digest mismatch an IoError naming the entries that differ.
  static io::CheckpointReader open(const std::filesystem::path& file, const std::string& kind,
                                   std::uint64_t expected, const Entries& ours) {
    try {
      return io::CheckpointReader(file, kind, expected);
    } catch (const IoError& refused) {
      const std::string named = differences(file, kind, expected, ours);
      if (named.empty()) throw;
      throw IoError(std::string(refused.what()) + "; " + named);
    }
  }

  /// "a: checkpoint X, this solver Y; ..." from the file's configuration section, or "" when
  /// the file's digest is ours (the refusal was for another reason) or it cannot tell.
  static std::string differences(const std::filesystem::path& file, const std::string& kind,
                                 std::uint64_t expected, const Entries& ours) {
    try {
      std::ifstream is(file, std::ios::binary);
      std::string all((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
      io::BinaryIn head(std::move(all), file.string());
      std::string magic(io::detail::checkpoint_magic.size(), '\0');
      head.read_array(magic.data(), magic.size());
      std::uint32_t version = 0;
      std::string got_kind;
      std::uint64_t got_digest = 0;
      head >> version >> got_kind >> got_digest;
      if (magic != io::detail::checkpoint_magic || got_kind != kind || got_digest == expected) return {};
      const io::CheckpointReader r(file, kind, got_digest);
      if (!r.has("configuration")) return "the file has no configuration section to name the difference";
      Entries theirs;
      r.section("configuration", [&](io::BinaryIn& in) {
        std::uint64_t n = 0;
        in >> n;
        if (n > in.remaining()) throw IoError("configuration: corrupted entry count");
        for (std::uint64_t i = 0; i < n; ++i) {
          std::string name, value;
          in >> name >> value;
          theirs.emplace_back(std::move(name), std::move(value));
        }
      });
      std::string out;
      auto add = [&](const std::string& what) { out += (out.empty() ? "" : "; ") + what; };
      for (const auto& [name, value] : ours) {
        const std::string* other = nullptr;
        for (const auto& t : theirs)
          if (t.first == name) other = &t.second;
        if (!other)
          add(name + ": absent in the checkpoint, " + value + " in this solver");
        else if (*other != value)
          add(name + ": " + *other + " in the checkpoint, " + value + " in this solver");
      }
      for (const auto& [name, value] : theirs) {
        bool found = false;
        for (const auto& o : ours) found = found || o.first == name;
        if (!found) add(name + ": " + value + " in the checkpoint, absent in this solver");
      }
      return out.empty() ? out : "differences: " + out;
    } catch (const Error&) {
      return {};
    }
  }
};

}  // namespace proppant::solver::detail
