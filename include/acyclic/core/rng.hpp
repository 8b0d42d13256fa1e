#pragma once
/// @file
/// Seeded pseudo-random numbers. Every random choice in acyclic draws from an Rng seeded
/// from the problem's `seed`, so the same problem and seed give the same plan. The
/// generator (xoshiro256**, seeded through splitmix64) and the floating-point mapping are
/// written here rather than taken from <random>, whose distributions differ between
/// standard libraries: results are identical on every platform.
#include <cstdint>

#include "acyclic/core/types.hpp"

namespace acyclic {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  void reseed(std::uint64_t seed);

  /// Next raw 64-bit value.
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n); n > 0.
  std::uint64_t index(std::uint64_t n);
  /// Standard normal (Box-Muller, no cached second value so the stream is simple to reason about).
  double normal();
  /// Uniformly distributed unit quaternion (Shoemake's method).
  Quat quaternion();
  /// An independent generator for sub-task `k` (e.g. attempt k of a parallel run): same
  /// parent seed and k give the same stream, whatever else was drawn from the parent.
  Rng split(std::uint64_t k) const;

  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_ = 0;
  std::uint64_t s_[4] = {0, 0, 0, 0};
};

}  // namespace acyclic
