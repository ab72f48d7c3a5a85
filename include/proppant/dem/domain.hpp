#pragma once
/// \file
/// The DEM domain: an axis-aligned box whose axes are each open or periodic.
///
/// Model: on a periodic axis of length L positions wrap into [lo, hi) and pair separations use
/// the minimum image d - L round(d/L); contacts across a periodic face are then identical to
/// interior contacts (dissertation 6.2.1: periodic pairing at the top and bottom of the DEM
/// domain). Open axes only bound the neighbour-search grid; particles may leave them (walls or
/// counters confine or remove them). Units: m.

#include <array>
#include <cmath>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::dem {

/// What a domain axis does at its ends.
enum class Boundary {
  open,     ///< no wrap; walls (if any) confine the particles
  periodic  ///< wrap-around with minimum-image contacts
};

class Domain {
 public:
  Domain(const Vec3& lo, const Vec3& hi,
         std::array<Boundary, 3> boundaries = {Boundary::open, Boundary::open, Boundary::open})
      : lo_(lo), hi_(hi), boundaries_(boundaries) {
    for (int k = 0; k < 3; ++k) {
      require_finite("Domain", "lo", lo[k]);
      require_finite("Domain", "hi", hi[k]);
      require_positive("Domain",
                       k == 0   ? "length x (hi - lo)"
                       : k == 1 ? "length y (hi - lo)"
                                : "length z (hi - lo)",
                       hi[k] - lo[k]);
    }
  }
  const Vec3& lo() const { return lo_; }
  const Vec3& hi() const { return hi_; }
  Vec3 length() const { return hi_ - lo_; }
  bool periodic(int axis) const { return boundaries_[static_cast<std::size_t>(axis)] == Boundary::periodic; }
  /// True when some axis is periodic.
  bool any_periodic() const { return periodic(0) || periodic(1) || periodic(2); }
  const std::array<Boundary, 3>& boundaries() const { return boundaries_; }

  /// Wrap x into [lo, hi) on the periodic axes.
  void wrap(Vec3& x) const {
    for (int k = 0; k < 3; ++k) {
      if (!periodic(k)) continue;
      const double L = hi_[k] - lo_[k];
      double s = x[k] - lo_[k];
      s -= L * std::floor(s / L);
      if (s >= L) s -= L;  // floor round-off
      x[k] = lo_[k] + s;
    }
  }

  /// x wrapped into [lo, hi) on the periodic axes.
  Vec3 wrapped(Vec3 x) const {
    wrap(x);
    return x;
  }

  /// Minimum-image separation vector a - b.
  Vec3 separation(const Vec3& a, const Vec3& b) const {
    Vec3 d = a - b;
    for (int k = 0; k < 3; ++k)
      if (periodic(k)) {
        const double L = hi_[k] - lo_[k];
        d[k] -= L * std::round(d[k] / L);
      }
    return d;
  }

 private:
  Vec3 lo_, hi_;
  std::array<Boundary, 3> boundaries_;
};

}  // namespace proppant::dem
