#pragma once
/// \file
/// Internal: save and load of a whole DEM simulation state in the checkpoint byte format
/// (proppant/io/checkpoint.hpp). Include proppant/dem/simulation.hpp instead.
///
/// Saved: particles (every array, ids and the id counter), time, step and rebuild counts, the
/// time step, the RNG state, the neighbour list as built (entry order, image shifts, build
/// positions) with every pair history, the particle-wall candidates with theirs, the walls
/// (geometry as it is now, material, velocity, last reaction, displacement since the build),
/// the counters with their records and the insertion regions with what they owe. Not saved:
/// the configuration (domain, materials, Params other than time_step and seed, the law), which
/// the reader constructs and the digest checks; scratch arrays rewritten before they are read.
/// A run resumed from a checkpoint is therefore bitwise the uninterrupted run.

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>

#include "proppant/core/error.hpp"
#include "proppant/core/rng.hpp"
#include "proppant/dem/detail/checkpoint_io.hpp"
#include "proppant/dem/plane_counter.hpp"
#include "proppant/dem/wall.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::dem::detail {

struct SimulationCheckpoint {
  /// FNV-1a of the configuration that a checkpoint's state belongs to.
  template <class S>
  static std::uint64_t digest(const S& s) {
    io::BinaryOut c;
    put(c, s.domain_.lo());
    put(c, s.domain_.hi());
    for (int k = 0; k < 3; ++k) c << static_cast<std::int32_t>(s.domain_.periodic(k));
    for (const auto& m : s.materials_)
      c << m.youngs_modulus << m.poisson_ratio << m.density << m.restitution << m.friction;
    const auto& p = s.params_;
    put(c, p.gravity);
    c << p.time_step_safety_fraction << static_cast<std::int32_t>(p.time_step_check) << p.max_impact_speed
      << p.skin << p.max_overlap_fraction << static_cast<std::int32_t>(p.ordering);
    using LawParams = std::decay_t<decltype(s.law_.params())>;
    if constexpr (std::has_unique_object_representations_v<LawParams>) c << s.law_.params();
    return io::detail::fnv1a(c.bytes());
  }

  template <class S>
  static void save(const S& s, io::BinaryOut& out) {
    s.particles_.save(out);
    out << s.time_ << s.steps_ << s.rebuilds_ << s.pair_contacts_ << s.wall_contacts_ << s.params_.time_step;
    out << static_cast<std::uint8_t>(s.dirty_) << static_cast<std::uint8_t>(s.initialised_)
        << static_cast<std::uint8_t>(s.force_rebuild_);
    const Rng::State r = s.rng_.state();
    for (std::uint64_t w : r.words) out << w;
    out << r.spare_normal << static_cast<std::uint8_t>(r.has_spare_normal);
    s.history_.save(out);
    const auto& ws = s.walls_;
    out << static_cast<std::uint64_t>(ws.size());
    for (std::size_t k = 0; k < ws.size(); ++k) {
      out << static_cast<std::uint32_t>(ws.walls[k].index());
      std::visit([&](const auto& w) { WallCheckpoint::save(out, w); }, ws.walls[k]);
      out << static_cast<std::int64_t>(ws.material[k] ? *ws.material[k] : -1);
      for (const Vec3* v : {&ws.velocity[k], &ws.force[k], &ws.torque[k], &ws.shift[k]}) put(out, *v);
    }
    out << static_cast<std::uint64_t>(s.counters_.size());
    for (const auto& c : s.counters_) c.save(out);
    out << static_cast<std::uint64_t>(s.inserters_.size());
    for (const auto& ins : s.inserters_) ins.save(out);
  }

  template <class S>
  static void load(S& s, io::BinaryIn& in) {
    const auto nm = static_cast<std::int64_t>(s.materials_.size());
    auto fail = [&](const std::string& what) { throw IoError("checkpoint " + in.where() + ": " + what); };
    s.particles_.load(in);
    for (Index m : s.particles_.material)
      if (m < 0 || m >= nm) fail("a particle material index outside the materials");
    std::uint8_t dirty = 0, initialised = 0, force_rebuild = 0, spare = 0;
    in >> s.time_ >> s.steps_ >> s.rebuilds_ >> s.pair_contacts_ >> s.wall_contacts_ >> s.params_.time_step;
    in >> dirty >> initialised >> force_rebuild;
    s.dirty_ = dirty != 0;
    s.initialised_ = initialised != 0;
    s.force_rebuild_ = force_rebuild != 0;
    Rng::State r{};
    for (std::uint64_t& w : r.words) in >> w;
    in >> r.spare_normal >> spare;
    r.has_spare_normal = spare != 0;
    s.rng_.set_state(r);
    s.history_.load(in);
    std::uint64_t n = 0;
    in >> n;
    if (n > in.remaining()) fail("wall count runs past the end");
    s.walls_ = {};
    for (std::uint64_t k = 0; k < n; ++k) {
      std::uint32_t type = 0;
      in >> type;
      typename S::WallType w = PlaneWall(Vec3::Zero(), Vec3::UnitZ());
      if (type == 0) {
        PlaneWall p(Vec3::Zero(), Vec3::UnitZ());
        WallCheckpoint::load(in, p);
        w = p;
      } else if (type == 1) {
        w = WallCheckpoint::load_polygon(in);
      } else {
        fail("unknown wall type " + std::to_string(type));
      }
      std::int64_t m = -1;
      in >> m;
      if (m < -1 || m >= nm) fail("a wall material index outside the materials");
      s.walls_.add(std::move(w), m < 0 ? std::nullopt : std::optional<Index>(m), Vec3::Zero());
      const std::size_t last = s.walls_.size() - 1;
      for (Vec3* v :
           {&s.walls_.velocity[last], &s.walls_.force[last], &s.walls_.torque[last], &s.walls_.shift[last]})
        get(in, *v);
    }
    for (const auto& e : s.history_.walls)
      if (e.particle < 0 || e.particle >= s.particles_.size() || e.wall < 0 ||
          static_cast<std::uint64_t>(e.wall) >= n)
        fail("a particle-wall entry outside the particles or walls");
    in >> n;
    if (n > in.remaining()) fail("counter count runs past the end");
    s.counters_.clear();
    for (std::uint64_t k = 0; k < n; ++k) s.counters_.push_back(PlaneCounter::load(in));
    in >> n;
    if (n > in.remaining()) fail("insertion region count runs past the end");
    s.inserters_.assign(static_cast<std::size_t>(n), {});
    for (auto& ins : s.inserters_) {
      ins.load(in);
      if (ins.params.material < 0 || ins.params.material >= nm)
        fail("an insertion material outside the materials");
    }
  }
};

}  // namespace proppant::dem::detail
