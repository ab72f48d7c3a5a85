#pragma once
/// \file
/// Particle tracking through counter 1 of the branched slot (dissertation 6.3.3, Figure 6.7):
/// the position and velocity of each particle as it passes counter 1 (the plane x = x_c across
/// the main slot just before the branch), joined with its final fate: whether it left through
/// the branch (counter 3) or through the main slot (counter 2).
///
/// The tracker is fed the particles after every coupled step (sample(t, P)). A crossing is a
/// centre moving from x < x_c to x >= x_c between two samples, inside the main slot
/// (y < y_slot); its y, z and velocity are those at the first sample at or past the plane (the
/// step moves a particle ~1e-2 d, so the offset is far below the y resolution Figure 6.7 plots).
/// A particle that disappears from the set was deleted by counter 2 or 3: its fate is the branch
/// if its last seen centre lay beyond the main slot's branch-side wall (y > y_slot), the main
/// slot otherwise. finish() marks the fate of those still present as `unresolved`.
/// subset_ptc(k, beta) is the dissertation's check on Figure 6.7 (6.3.3): the fraction of the
/// first k counter-1 particles (with a known fate) that went into the branch, divided by beta.
/// Units: SI.

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::analysis {

/// Where a particle that passed counter 1 went.
enum class CrossingFate { unresolved = 0, branch = 1, main = 2 };

/// One particle at counter 1.
struct CounterCrossing {
  std::uint64_t id = 0;
  double time = 0;         ///< first sample at or past the plane [s]
  Vec3 position{0, 0, 0};  ///< centre then [m]
  Vec3 velocity{0, 0, 0};  ///< velocity then [m/s]
  CrossingFate fate = CrossingFate::unresolved;
};

/// The fraction of the first k resolved crossings that went into the branch, over beta.
struct SubsetPtc {
  double ptc = 0;           ///< (into the branch / k) / beta [-]
  std::size_t counted = 0;  ///< resolved crossings used (<= k)
  std::size_t branch = 0;   ///< of them into the branch
};

class CounterOneTracker {
 public:
  /// \param counter_x x of counter 1 [m]; \param slot_wall_y y of the main slot's branch-side
  /// wall (W1) [m]: beyond it a particle is in the branch.
  CounterOneTracker(double counter_x, double slot_wall_y) : xc_(counter_x), wall_y_(slot_wall_y) {
    require_finite("CounterOneTracker", "counter_x", counter_x);
    require_finite("CounterOneTracker", "slot_wall_y", slot_wall_y);
  }

  /// Record the crossings and disappearances since the last sample. `P`: a dem::ParticleSet or
  /// anything with the same `id`, `position` and `velocity` arrays.
  template <class Particles>
  void sample(double t, const Particles& P) {
    ++generation_;
    for (std::size_t i = 0; i < P.position.size(); ++i) {
      const Vec3& x = P.position[i];
      auto [it, fresh] = seen_.try_emplace(P.id[i], Seen{x, generation_, npos});
      Seen& s = it->second;
      if (!fresh && s.crossing == npos && s.last[0] < xc_ && x[0] >= xc_ && x[1] < wall_y_) {
        s.crossing = crossings_.size();
        crossings_.push_back({P.id[i], t, x, P.velocity[i], CrossingFate::unresolved});
      }
      s.last = x;
      s.generation = generation_;
    }
    for (auto it = seen_.begin(); it != seen_.end();) {
      if (it->second.generation == generation_) {
        ++it;
        continue;
      }
      if (it->second.crossing != npos)
        crossings_[it->second.crossing].fate =
            it->second.last[1] > wall_y_ ? CrossingFate::branch : CrossingFate::main;
      it = seen_.erase(it);
    }
  }

  /// Every crossing so far, in the order they happened.
  const std::vector<CounterCrossing>& crossings() const { return crossings_; }

  /// (branch count among the first k resolved crossings / their number) / beta.
  SubsetPtc subset_ptc(std::size_t k, double beta) const {
    require_in_range("CounterOneTracker::subset_ptc", "beta", beta, 0.0, 1.0, Bound::open, Bound::closed);
    SubsetPtc r;
    for (const auto& c : crossings_) {
      if (r.counted == k) break;
      if (c.fate == CrossingFate::unresolved) continue;
      ++r.counted;
      if (c.fate == CrossingFate::branch) ++r.branch;
    }
    r.ptc = r.counted ? static_cast<double>(r.branch) / static_cast<double>(r.counted) / beta : 0.0;
    return r;
  }

 private:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  struct Seen {
    Vec3 last;
    std::uint64_t generation;
    std::size_t crossing;
  };
  double xc_, wall_y_;
  std::uint64_t generation_ = 0;
  std::unordered_map<std::uint64_t, Seen> seen_;
  std::vector<CounterCrossing> crossings_;
};

}  // namespace proppant::analysis
