#pragma once
/// \file
/// Deterministic, seedable random number generator used wherever randomness appears.
///
/// xoshiro256** (Blackman & Vigna 2018) seeded through SplitMix64. Unlike the standard
/// <random> distributions, whose algorithms are implementation-defined, every variate here is
/// computed by our own code, so the same seed gives bitwise identical streams on every
/// standard library and platform.

#include <cmath>
#include <cstdint>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant {

class Rng {
 public:
  using result_type = std::uint64_t;

  /// Seed the generator; the same seed always gives the same stream.
  explicit Rng(std::uint64_t seed = 0x5eed5eedULL) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& s : state_) s = splitmix64(x);
    has_spare_normal_ = false;
  }

  /// The whole generator state (for checkpoints): restoring it continues the same stream.
  struct State {
    std::uint64_t words[4];
    double spare_normal;
    bool has_spare_normal;
  };
  State state() const {
    return {{state_[0], state_[1], state_[2], state_[3]}, spare_normal_, has_spare_normal_};
  }
  void set_state(const State& s) {
    for (int k = 0; k < 4; ++k) state_[k] = s.words[k];
    spare_normal_ = s.spare_normal;
    has_spare_normal_ = s.has_spare_normal;
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  /// Next raw 64-bit value.
  result_type operator()() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// Uniform variate in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

  /// Uniform variate in [lo, hi).
  double uniform(double lo, double hi) {
    if (!(hi >= lo)) throw_invalid("Rng", "uniform upper bound - lower bound", hi - lo, "[0, inf)");
    return lo + (hi - lo) * uniform();
  }

  /// Uniform integer in [0, n), n > 0 (Lemire's nearly divisionless method without bias).
  std::uint64_t uniform_index(std::uint64_t n) {
    if (n == 0) throw_invalid("Rng", "uniform_index n", 0.0, "[1, 2^64)");
    const std::uint64_t threshold = (0 - n) % n;
    for (;;) {
      const std::uint64_t r = (*this)();
      if (r >= threshold) return r % n;
    }
  }

  /// Standard normal variate (Marsaglia polar method).
  double normal() {
    if (has_spare_normal_) {
      has_spare_normal_ = false;
      return spare_normal_;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_normal_ = v * f;
    has_spare_normal_ = true;
    return u * f;
  }

  /// Normal variate with mean and standard deviation.
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  /// Uniform point in the axis-aligned box [lo, hi).
  Vec3 uniform_in_box(const Vec3& lo, const Vec3& hi) {
    return {uniform(lo.x(), hi.x()), uniform(lo.y(), hi.y()), uniform(lo.z(), hi.z())};
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  std::uint64_t state_[4]{};
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
};

}  // namespace proppant
