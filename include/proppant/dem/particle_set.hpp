#pragma once
/// \file
/// The DEM particle set: spheres stored as a structure of arrays (one contiguous array per
/// quantity) so that the integrator and the contact kernel stream through memory.
///
/// Model: rigid spheres obeying the dissertation's eqs. (2.8)-(2.9),
///   m_i d^2 x_i/dt^2 = F_i,   I_i d omega_i/dt = M_i,   I_i = 2/5 m_i r_i^2 (solid sphere).
/// Fixed bodies (a fixed sphere of Chung & Ooi's test 8) carry inverse mass and inverse inertia 0.
/// The per-particle `external_force` / `external_torque` arrays are the hook through which the
/// fluid force (coupling layer, eqs. 2.11-2.17) enters; they persist between steps until changed.
/// Each particle has a stable id (never reused) and index_of(id) finds it: indices change when
/// particles are removed or reordered (Simulation's spatial sorting); ids do not. Removal and
/// reordering are the engine's (Simulation::remove_if / remove_particle carry the contact
/// histories along), so they are not part of the public interface here.
/// Units: m, m/s, rad/s, kg, kg m^2, N, N m.

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/dem/material.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::dem {

namespace detail {
struct ParticleSetEditor;
}

/// Description of one sphere to add.
struct ParticleSpec {
  Vec3 position = Vec3::Zero();          ///< centre [m]
  Vec3 velocity = Vec3::Zero();          ///< translational velocity [m/s]
  Vec3 angular_velocity = Vec3::Zero();  ///< angular velocity [rad/s]
  double radius = 2.0e-4;                ///< radius [m], > 0 (dissertation: d = 0.4 mm)
  Index material = 0;                    ///< index into the simulation's material table
};

/// Motion of a particle: free, or held fixed (infinite mass and inertia).
struct Free {};
struct Fixed {};

class ParticleSet {
 public:
  std::vector<Vec3> position;           ///< centres [m]
  std::vector<Vec3> velocity;           ///< translational velocities [m/s]
  std::vector<Vec3> angular_velocity;   ///< angular velocities [rad/s]
  std::vector<Vec3> force;              ///< contact + body force of the last evaluation [N]
  std::vector<Vec3> torque;             ///< contact torque of the last evaluation [N m]
  std::vector<Vec3> external_force;     ///< hook: external (fluid) force, persists; added at each kick [N]
  std::vector<Vec3> external_torque;    ///< hook: external (fluid) torque, persists; added at each kick [N m]
  std::vector<double> radius;           ///< radii [m]
  std::vector<double> mass;             ///< masses [kg] (physical mass, also for fixed bodies)
  std::vector<double> inverse_mass;     ///< 1/m [1/kg]; 0 for fixed bodies
  std::vector<double> inverse_inertia;  ///< 1/I [1/(kg m^2)]; 0 for fixed bodies
  std::vector<Index> material;          ///< material index
  std::vector<std::uint64_t> id;        ///< stable identifier (survives deletions and reordering)

  Index size() const { return static_cast<Index>(position.size()); }
  bool empty() const { return position.empty(); }

  /// Append a sphere of `m`'s density; returns its index. Throws InvalidParameter on bad input.
  template <class Motion = Free>
  Index add(const ParticleSpec& s, const Material& m, Motion = {}) {
    require_positive("ParticleSet", "radius", s.radius);
    for (int k = 0; k < 3; ++k) {
      require_finite("ParticleSet", "position", s.position[k]);
      require_finite("ParticleSet", "velocity", s.velocity[k]);
      require_finite("ParticleSet", "angular_velocity", s.angular_velocity[k]);
    }
    const double vol = 4.0 / 3.0 * pi * s.radius * s.radius * s.radius;
    const double ms = m.density * vol;
    const double inertia = 0.4 * ms * s.radius * s.radius;
    position.push_back(s.position);
    velocity.push_back(s.velocity);
    angular_velocity.push_back(s.angular_velocity);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    external_force.push_back(Vec3::Zero());
    external_torque.push_back(Vec3::Zero());
    radius.push_back(s.radius);
    mass.push_back(ms);
    if constexpr (std::is_same_v<Motion, Fixed>) {
      inverse_mass.push_back(0.0);
      inverse_inertia.push_back(0.0);
    } else {
      inverse_mass.push_back(1.0 / ms);
      inverse_inertia.push_back(1.0 / inertia);
    }
    material.push_back(s.material);
    id.push_back(next_id_++);
    index_of_id_.push_back(size() - 1);
    return size() - 1;
  }

  /// Index of the particle with stable id `id`, or nothing if it was removed or never existed.
  std::optional<Index> find(std::uint64_t particle_id) const {
    if (particle_id >= index_of_id_.size() || index_of_id_[particle_id] < 0) return std::nullopt;
    return index_of_id_[particle_id];
  }

  /// Index of the particle with stable id `id`; InvalidParameter if it is not present.
  Index index_of(std::uint64_t particle_id) const {
    if (auto i = find(particle_id)) return *i;
    throw InvalidParameter("ParticleSet: particle id = " + std::to_string(particle_id) +
                           " is not present (removed, or ids so far are [0, " + std::to_string(next_id_) +
                           "))");
  }

  /// The id the next added particle gets.
  std::uint64_t next_id() const { return next_id_; }

  /// Kinetic energy, translational plus rotational, of the free particles [J].
  double kinetic_energy() const {
    double e = 0;
    for (Index i = 0; i < size(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (inverse_mass[k] == 0.0) continue;
      e += 0.5 * mass[k] * velocity[k].squaredNorm() +
           0.5 / inverse_inertia[k] * angular_velocity[k].squaredNorm();
    }
    return e;
  }

  /// Total linear momentum of the free particles [kg m/s].
  Vec3 momentum() const {
    Vec3 p = Vec3::Zero();
    for (Index i = 0; i < size(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (inverse_mass[k] != 0.0) p += mass[k] * velocity[k];
    }
    return p;
  }

  /// Write every array and the id counter (checkpoints; bitwise).
  void save(io::BinaryOut& out) const {
    out << static_cast<std::uint64_t>(position.size());
    for (const auto* v :
         {&position, &velocity, &angular_velocity, &force, &torque, &external_force, &external_torque})
      out.write_array(v->empty() ? nullptr : v->front().data(), 3 * v->size());
    out << radius << mass << inverse_mass << inverse_inertia << material << id << next_id_;
  }

  /// Read what save() wrote.
  void load(io::BinaryIn& in) {
    std::uint64_t n = 0;
    in >> n;
    if (n > in.remaining() / (7 * 24))
      throw IoError("checkpoint " + in.where() + ": particle count runs past the end");
    resize(static_cast<Index>(n));
    for (auto* v :
         {&position, &velocity, &angular_velocity, &force, &torque, &external_force, &external_torque})
      in.read_array(v->empty() ? nullptr : v->front().data(), 3 * v->size());
    in >> radius >> mass >> inverse_mass >> inverse_inertia >> material >> id >> next_id_;
    for (const auto* v : {&radius, &mass, &inverse_mass, &inverse_inertia})
      if (v->size() != n)
        throw IoError("checkpoint " + in.where() + ": particle arrays of different lengths");
    if (material.size() != n || id.size() != n)
      throw IoError("checkpoint " + in.where() + ": particle arrays of different lengths");
    index_of_id_.assign(static_cast<std::size_t>(next_id_), -1);
    for (std::size_t k = 0; k < n; ++k) {
      if (id[k] >= next_id_)
        throw IoError("checkpoint " + in.where() + ": a particle id beyond the id counter");
      index_of_id_[static_cast<std::size_t>(id[k])] = static_cast<Index>(k);
    }
  }

 private:
  friend struct detail::ParticleSetEditor;

  /// Remove the particles flagged in `remove` (size() entries), keeping the order of the others.
  /// Returns old index -> new index (-1 for removed ones).
  std::vector<Index> compact(const std::vector<char>& remove) {
    std::vector<Index> map(remove.size(), -1);
    Index w = 0;
    for (Index r = 0; r < size(); ++r) {
      const auto k = static_cast<std::size_t>(r);
      if (remove[k]) {
        index_of_id_[static_cast<std::size_t>(id[k])] = -1;
        continue;
      }
      map[k] = w;
      if (w != r) move_entry(r, w);
      index_of_id_[static_cast<std::size_t>(id[static_cast<std::size_t>(w)])] = w;
      ++w;
    }
    resize(w);
    return map;
  }

  /// Reorder: new entry k is old entry order[k] (a permutation of 0..size()-1).
  void permute(const std::vector<Index>& order) {
    auto apply = [&](auto& v) {
      auto copy = v;
      for (std::size_t k = 0; k < order.size(); ++k) v[k] = copy[static_cast<std::size_t>(order[k])];
    };
    apply(position);
    apply(velocity);
    apply(angular_velocity);
    apply(force);
    apply(torque);
    apply(external_force);
    apply(external_torque);
    apply(radius);
    apply(mass);
    apply(inverse_mass);
    apply(inverse_inertia);
    apply(material);
    apply(id);
    for (std::size_t k = 0; k < id.size(); ++k)
      index_of_id_[static_cast<std::size_t>(id[k])] = static_cast<Index>(k);
  }

  void move_entry(Index from, Index to) {
    const auto f = static_cast<std::size_t>(from), t = static_cast<std::size_t>(to);
    position[t] = position[f];
    velocity[t] = velocity[f];
    angular_velocity[t] = angular_velocity[f];
    force[t] = force[f];
    torque[t] = torque[f];
    external_force[t] = external_force[f];
    external_torque[t] = external_torque[f];
    radius[t] = radius[f];
    mass[t] = mass[f];
    inverse_mass[t] = inverse_mass[f];
    inverse_inertia[t] = inverse_inertia[f];
    material[t] = material[f];
    id[t] = id[f];
  }
  void resize(Index n) {
    const auto s = static_cast<std::size_t>(n);
    position.resize(s);
    velocity.resize(s);
    angular_velocity.resize(s);
    force.resize(s);
    torque.resize(s);
    external_force.resize(s);
    external_torque.resize(s);
    radius.resize(s);
    mass.resize(s);
    inverse_mass.resize(s);
    inverse_inertia.resize(s);
    material.resize(s);
    id.resize(s);
  }

  std::uint64_t next_id_ = 0;
  std::vector<Index> index_of_id_;  ///< id -> index, -1 once removed
};

namespace detail {
/// The engine's access to removal and reordering (which must move the contact histories too).
struct ParticleSetEditor {
  static std::vector<Index> compact(ParticleSet& p, const std::vector<char>& remove) {
    return p.compact(remove);
  }
  static void permute(ParticleSet& p, const std::vector<Index>& order) { p.permute(order); }
};
}  // namespace detail

}  // namespace proppant::dem
