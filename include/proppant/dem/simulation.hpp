#pragma once
/// \file
/// The DEM engine: particles, materials, walls, periodic domain, neighbour lists, contact
/// history, insertion regions, plane counters, time integration and the instability monitor,
/// composed over a `ContactLaw` policy.
///
/// Model: eqs. (2.8)-(2.9) integrated by velocity Verlet (kick-drift-kick, as LAMMPS/LIGGGHTS
/// `fix nve/sphere`, detail/velocity_verlet.hpp) for translation and rotation of spheres;
/// contact forces eq. (2.10) from the ContactLaw on the sphere pairs of a Verlet list
/// (detail/pair_pass.hpp) and on the particle-wall candidates (detail/wall_pass.hpp), with one
/// tangential history per contact kept across list rebuilds, removals and sorting
/// (detail/contact_history.hpp). The history is advanced once per step inside the force
/// evaluation with the half-step slip velocity, i.e. the midpoint rule
/// xi^{n+1} = xi^n + dt v_t^{n+1/2} between the positions x^n and x^{n+1}. Gravity and the
/// per-particle external force/torque hook (fluid coupling) are added to every force
/// evaluation.
/// Time step: dt <= safety_fraction * min(Rayleigh time, Hertz time) (dissertation 2.5.2.1,
/// fraction 0.2), rejected otherwise unless TimeStepCheck::allow_unsafe.
/// Coupling contract (docs/dem.md): external force/torque read at both kicks of the step they
/// are set before; set_time_step between steps; removal by id or predicate with the contact
/// histories carried along; stable ids (index_of); per-wall force and torque; walls translating
/// with a prescribed velocity; save/load of the whole state (bitwise restart).
/// Units: SI.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/rng.hpp"
#include "proppant/core/types.hpp"
#include "proppant/dem/contact/contact_law.hpp"
#include "proppant/dem/detail/checkpoint_io.hpp"
#include "proppant/dem/detail/contact_history.hpp"
#include "proppant/dem/detail/counter_pass.hpp"
#include "proppant/dem/detail/dem_monitor.hpp"
#include "proppant/dem/detail/insertion.hpp"
#include "proppant/dem/detail/pair_pass.hpp"
#include "proppant/dem/detail/simulation_checkpoint.hpp"
#include "proppant/dem/detail/velocity_verlet.hpp"
#include "proppant/dem/detail/wall_pass.hpp"
#include "proppant/dem/domain.hpp"
#include "proppant/dem/insertion_region.hpp"
#include "proppant/dem/material.hpp"
#include "proppant/dem/neighbour_list.hpp"
#include "proppant/dem/particle_set.hpp"
#include "proppant/dem/plane_counter.hpp"
#include "proppant/dem/time_step.hpp"
#include "proppant/dem/wall.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::dem {

/// Memory order of the particle arrays.
enum class ParticleOrdering {
  insertion,    ///< indices stay as added (minus deletions): simplest to inspect
  spatial_sort  ///< reordered by cell every 10th list rebuild for cache locality (use ids)
};

/// Any wall the engine can hold.
using Wall = std::variant<PlaneWall, PolygonWall>;

template <ContactLaw Law>
class Simulation {
 public:
  struct Params {
    double time_step = 1.0e-7;                                ///< dt [s], > 0
    Vec3 gravity = Vec3(0.0, 0.0, -gravity_acceleration);     ///< body acceleration [m/s^2]
    double time_step_safety_fraction = 0.2;                   ///< dt / min(T_R, T_H) allowed (2.5.2.1)
    TimeStepCheck time_step_check = TimeStepCheck::enforce;   ///< reject unsafe steps?
    double max_impact_speed = 1.0;                            ///< v_max of the Hertz time [m/s], > 0
    double skin = 0.0;                                        ///< Verlet skin [m]; 0: 0.5 r_max
    double max_overlap_fraction = 0.1;                        ///< overlap / min radius that aborts a run
    std::uint64_t seed = 1;                                   ///< RNG seed (insertion)
    ParticleOrdering ordering = ParticleOrdering::insertion;  ///< memory order of particles
  };

  Simulation(const Domain& domain, std::vector<Material> materials, Params params, Law law = Law{})
      : domain_(domain),
        materials_(std::move(materials)),
        params_(params),
        law_(std::move(law)),
        rng_(params.seed) {
    constexpr const char* who = "Simulation";
    if (materials_.empty()) throw_invalid(who, "number of materials", 0.0, "[1, inf)");
    for (const auto& m : materials_) m.validate("Simulation material");
    require_positive(who, "time_step", params_.time_step);
    require_in_range(who, "time_step_safety_fraction", params_.time_step_safety_fraction, 0.0, 1.0,
                     Bound::open);
    require_positive(who, "max_impact_speed", params_.max_impact_speed);
    require_non_negative(who, "skin", params_.skin);
    require_positive(who, "max_overlap_fraction", params_.max_overlap_fraction);
    for (int k = 0; k < 3; ++k) require_finite(who, "gravity", params_.gravity[k]);
    const std::size_t nm = materials_.size();
    pair_.resize(nm * nm);
    for (std::size_t a = 0; a < nm; ++a)
      for (std::size_t b = 0; b < nm; ++b) pair_[a * nm + b] = pair_material(materials_[a], materials_[b]);
    for (std::size_t a = 0; a < nm; ++a) rigid_pair_.push_back(pair_material(materials_[a], std::nullopt));
  }

  // ---- set-up -------------------------------------------------------------------------------
  template <class Motion = Free>
  Index add_particle(const ParticleSpec& s, Motion motion = {}) {
    check_material(s.material);
    const Index i = particles_.add(s, materials_[static_cast<std::size_t>(s.material)], motion);
    const auto k = static_cast<std::size_t>(i);
    particles_.force[k] = particles_.mass[k] * params_.gravity;  // body force until the next evaluation
    dirty_ = true;
    return i;
  }

  /// Add a wall; `material` empty = rigid wall (restitution and friction of the particle);
  /// `velocity`: the wall translates at that velocity [m/s]. Returns its index.
  Index add_wall(Wall w, std::optional<Index> material = std::nullopt, const Vec3& velocity = Vec3::Zero()) {
    if (material) check_material(*material);
    for (int k = 0; k < 3; ++k) require_finite("Simulation", "wall velocity", velocity[k]);
    walls_.add(std::move(w), material, velocity);
    dirty_ = true;
    return static_cast<Index>(walls_.size()) - 1;
  }

  /// Add a counter; returns its index for counter().
  Index add_counter(PlaneCounter c) {
    counters_.push_back(std::move(c));
    return static_cast<Index>(counters_.size()) - 1;
  }

  Index add_insertion_region(const InsertionParams& p) {
    constexpr const char* who = "InsertionRegion";
    require_non_negative(who, "mass_rate", p.mass_rate);
    require_positive(who, "radius", p.radius);
    require_positive(who, "max_attempts_per_particle", p.max_attempts_per_particle);
    check_material(p.material);
    for (int k = 0; k < 3; ++k)
      if (!(p.hi[k] - p.lo[k] >= 2.0 * p.radius))
        throw_invalid(who, "region size / diameter", (p.hi[k] - p.lo[k]) / (2.0 * p.radius),
                      "[1, inf) (the region is too small for one particle)");
    inserters_.push_back({p, {}, 0.0});
    return static_cast<Index>(inserters_.size()) - 1;
  }

  // ---- the coupling contract (docs/dem.md) -------------------------------------------------
  /// Change dt between steps; checked against the stable step as at construction.
  void set_time_step(double dt) {
    require_positive("Simulation", "time_step", dt);
    const double old = params_.time_step;
    params_.time_step = dt;
    try {
      check_time_step();
    } catch (...) {
      params_.time_step = old;
      throw;
    }
  }

  /// Remove every particle for which pred(particles(), index) is true, between steps; the
  /// contact histories of the others stay with their pairs. Returns how many were removed.
  template <class Pred>
  Index remove_if(Pred&& pred) {
    const std::size_t n = particles_.position.size();
    std::vector<char> flag(n, 0);
    Index count = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (pred(std::as_const(particles_), static_cast<Index>(i))) {
        flag[i] = 1;
        ++count;
      }
    if (count > 0) remove_flagged(flag);
    return count;
  }

  /// Remove the particle with stable id `id` (InvalidParameter if it is not present).
  void remove_particle(std::uint64_t id) {
    const Index k = particles_.index_of(id);
    remove_if([k](const ParticleSet&, Index i) { return i == k; });
  }

  /// Current index of the particle with stable id `id` (indices change under removal and
  /// spatial sorting; ids do not). InvalidParameter if it is not present.
  Index index_of(std::uint64_t id) const { return particles_.index_of(id); }

  /// Prescribe the velocity of wall k from the next step on [m/s].
  void set_wall_velocity(Index k, const Vec3& v) {
    for (int a = 0; a < 3; ++a) require_finite("Simulation", "wall velocity", v[a]);
    walls_.velocity.at(static_cast<std::size_t>(k)) = v;
  }
  const Vec3& wall_velocity(Index k) const { return walls_.velocity.at(static_cast<std::size_t>(k)); }
  const Wall& wall(Index k) const { return walls_.walls.at(static_cast<std::size_t>(k)); }
  Index wall_count() const { return static_cast<Index>(walls_.size()); }
  /// Force of the particles on wall k in the last force evaluation [N].
  const Vec3& wall_force(Index k) const { return walls_.force.at(static_cast<std::size_t>(k)); }
  /// Torque of the particles on wall k about `point` in the last force evaluation [N m].
  Vec3 wall_torque(Index k, const Vec3& point = Vec3::Zero()) const {
    return walls_.torque.at(static_cast<std::size_t>(k)) - point.cross(wall_force(k));
  }

  // ---- access -------------------------------------------------------------------------------
  ParticleSet& particles() { return particles_; }
  const ParticleSet& particles() const { return particles_; }
  const Domain& domain() const { return domain_; }
  const std::vector<Material>& materials() const { return materials_; }
  const Params& params() const { return params_; }
  const Law& contact_law() const { return law_; }
  const PlaneCounter& counter(Index k) const { return counters_.at(static_cast<std::size_t>(k)); }
  const InsertionReport& insertion_report(Index k) const {
    return inserters_.at(static_cast<std::size_t>(k)).report;
  }
  double time() const { return time_; }
  long long step_count() const { return steps_; }
  const NeighbourList& neighbour_list() const { return history_.list; }
  long long rebuild_count() const { return rebuilds_; }
  double skin() const { return params_.skin > 0 ? params_.skin : 0.5 * max_radius(); }

  /// Number of particle-particle and particle-wall contacts in the last force evaluation.
  long long contact_count() const { return pair_contacts_ + wall_contacts_; }
  /// Particle-particle contacts in the last force evaluation.
  long long pair_contact_count() const { return pair_contacts_; }
  /// Particle-wall contacts in the last force evaluation.
  long long wall_contact_count() const { return wall_contacts_; }

  /// The largest step allowed by the Rayleigh and Hertz criteria for the current particles.
  double stable_time_step() const {
    std::vector<double> rmin(materials_.size(), 1e300);
    for (std::size_t i = 0; i < particles_.position.size(); ++i) {
      const auto k = static_cast<std::size_t>(particles_.material[i]);
      rmin[k] = std::min(rmin[k], particles_.radius[i]);
    }
    return detail::stable_time_step(materials_, pair_, rmin, walls_.material, params_.max_impact_speed,
                                    params_.time_step_safety_fraction);
  }

  // ---- time stepping ------------------------------------------------------------------------
  /// Advance by `n` steps.
  void run(long long n) {
    for (long long s = 0; s < n; ++s) step();
  }

  // ---- checkpoint --------------------------------------------------------------------------
  /// The kind a checkpoint of this engine names (the reader refuses another).
  static std::string checkpoint_kind() {
    return "proppant::dem::Simulation<" + std::string(Law::name()) + ">";
  }
  /// Hash of the configuration (domain, materials, Params except time_step and seed, the law's
  /// Params where they are plain bytes) a checkpoint must have been written with.
  std::uint64_t configuration_digest() const { return detail::SimulationCheckpoint::digest(*this); }
  /// Append the whole state to a checkpoint section (the resolved solver concatenates engines).
  void save(io::BinaryOut& out) const { detail::SimulationCheckpoint::save(*this, out); }
  /// Replace the whole state (particles, histories, walls, counters, inserters, RNG, time) by
  /// what save() wrote; the configuration must be the one it was written with.
  void load(io::BinaryIn& in) { detail::SimulationCheckpoint::load(*this, in); }
  /// Write the state to `file` (checkpoint kind and digest in the header, section "dem";
  /// written to file.tmp and renamed, so a killed run leaves the last good file).
  void save(const std::filesystem::path& file) const {
    io::CheckpointWriter w(file, checkpoint_kind(), configuration_digest());
    w.section("dem", [&](io::BinaryOut& s) { save(s); });
    w.commit();
  }
  /// Resume from `file`: the next step() is bitwise the step the saved run would have taken.
  void load(const std::filesystem::path& file) {
    io::CheckpointReader r(file, checkpoint_kind(), configuration_digest());
    r.section("dem", [&](io::BinaryIn& s) { load(s); });
  }

  /// One velocity-Verlet step: kick and drift (counters see each particle's segment), removal
  /// of what deleting counters caught, insertion, list rebuild if needed, forces, kick, monitor.
  void step() {
    if (dirty_) prepare();
    const double dt = params_.time_step;
    auto& P = particles_;
    const std::size_t n = P.position.size();
    bool removed = false;
    detail::kick_and_drift(P, dt, [&](std::size_t i, const Vec3& x0) {
      if (!counters_.empty())
        removed |=
            detail::count_crossings(counters_, i, n, x0, P.position[i], P.mass[i], time_ + dt, remove_);
    });
    if (walls_.move(dt, 0.5 * skin())) force_rebuild_ = true;
    time_ += dt;
    ++steps_;
    if (removed) {
      remove_flagged(remove_);
      remove_.clear();
    }
    for (auto& ins : inserters_)
      if (detail::insert(
              ins, P, materials_[static_cast<std::size_t>(ins.params.material)], domain_, rng_,
              params_.gravity, [&] { return max_radius(); }, dt))
        force_rebuild_ = true;
    if (force_rebuild_ || history_.list.needs_rebuild(P.position)) rebuild();
    compute_forces();
    const bool finite = detail::final_kick(P, dt);
    monitor_.check(P, params_.max_overlap_fraction, finite, time_, steps_);
  }

  /// Check the time step, build the lists and evaluate the initial forces (step() does this
  /// itself when particles or walls were added).
  void initialise() {
    if (dirty_) prepare();
  }

 private:
  friend struct detail::SimulationCheckpoint;
  using WallType = Wall;

  void check_material(Index m) const {
    if (m < 0 || m >= static_cast<Index>(materials_.size()))
      throw_invalid("Simulation", "material index", static_cast<double>(m),
                    "[0, " + std::to_string(materials_.size() - 1) + "]");
  }

  double max_radius() const {
    double r = 0;
    for (double ri : particles_.radius) r = std::max(r, ri);
    return r;
  }

  void check_time_step() const {
    if (params_.time_step_check == TimeStepCheck::enforce && !particles_.empty()) {
      const double dt_max = stable_time_step();
      if (params_.time_step > dt_max)
        throw InvalidParameter(
            "Simulation: time_step = " + proppant::detail::format_value(params_.time_step) +
            " s is outside (0, " + proppant::detail::format_value(dt_max) + "] s (" +
            proppant::detail::format_value(params_.time_step_safety_fraction) +
            " x min(Rayleigh, Hertz time)); use TimeStepCheck::allow_unsafe to override");
    }
  }

  void prepare() {
    check_time_step();
    dirty_ = false;
    if (!initialised_) {
      initialised_ = true;
      rebuild();
      compute_forces();
    } else {
      // Added mid-run: the next step rebuilds the lists; evaluating the forces here would
      // advance the tangential histories twice in one step.
      force_rebuild_ = true;
    }
  }

  void remove_flagged(const std::vector<char>& flag) {
    const auto map = detail::ParticleSetEditor::compact(particles_, flag);
    history_.remap(map);
    force_rebuild_ = true;
  }

  /// Wrap positions, sort every 10th time if asked, rebuild the lists and wall candidates.
  void rebuild() {
    auto& P = particles_;
    for (auto& x : P.position) domain_.wrap(x);
    if (params_.ordering == ParticleOrdering::spatial_sort && rebuilds_ % 10 == 0)
      detail::spatial_sort(P, domain_, max_radius(), skin(), history_);
    history_.rebuild(P, domain_, skin(), walls_.size(),
                     [&](std::size_t i, std::size_t w) { return walls_.distance(w, P.position[i]); });
    for (auto& s : walls_.shift) s.setZero();
    force_rebuild_ = false;
    ++rebuilds_;
  }

  /// Body forces and hooks, then the pair and wall passes (the histories advance here).
  void compute_forces() {
    auto& P = particles_;
    const std::size_t n = P.position.size();
    const Vec3 g = params_.gravity;
    for (std::size_t i = 0; i < n; ++i) {
      P.force[i] = P.mass[i] * g;
      P.torque[i].setZero();
    }
    monitor_.reset();
    const detail::PairPassData d{P.position.data(),
                                 P.velocity.data(),
                                 P.angular_velocity.data(),
                                 P.radius.data(),
                                 P.inverse_mass.data(),
                                 P.material.data(),
                                 P.force.data(),
                                 P.torque.data(),
                                 &history_.list,
                                 history_.pair.data(),
                                 pair_.data(),
                                 materials_.size(),
                                 domain_.periodic(0) || domain_.periodic(1) || domain_.periodic(2),
                                 params_.time_step,
                                 params_.max_overlap_fraction};
    const std::size_t nc = detail::find_touching(d, n, touch_);
    pair_contacts_ = detail::pair_forces(law_, d, n, touch_.data(), nc, monitor_);
    const detail::WallPassData wd{&pair_, &rigid_pair_, params_.time_step, params_.max_overlap_fraction};
    wall_contacts_ = detail::wall_forces(law_, P, history_.walls, walls_, wd, monitor_);
  }

  Domain domain_;
  std::vector<Material> materials_;
  Params params_;
  Law law_;
  Rng rng_;
  std::vector<PairMaterial> pair_;
  std::vector<PairMaterial> rigid_pair_;
  ParticleSet particles_;
  detail::WallSet<Wall> walls_;
  std::vector<PlaneCounter> counters_;
  std::vector<detail::Inserter> inserters_;
  detail::ContactHistory history_;
  std::vector<detail::TouchEntry> touch_;
  std::vector<char> remove_;
  detail::DemMonitor monitor_;
  double time_ = 0;
  long long steps_ = 0;
  long long rebuilds_ = 0;
  long long pair_contacts_ = 0;
  long long wall_contacts_ = 0;
  bool dirty_ = true;
  bool initialised_ = false;
  bool force_rebuild_ = false;
};

}  // namespace proppant::dem
