#pragma once
/// @file
/// The seeded random number generator. One seed reproduces a whole run: every component
/// that draws random numbers receives an Rng (or a child stream made with fork()), never
/// a global or time-based source. The distributions are computed here from the raw
/// 64-bit engine output, so results do not depend on the standard library's
/// implementation of <random> distributions.

#include <cstdint>
#include <random>
#include <string_view>

namespace refinery {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  std::uint64_t seed() const { return seed_; }
  /// Raw 64 random bits.
  std::uint64_t next() { return engine_(); }
  /// Uniform in [0, 1).
  double uniform01();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [0, n) (n > 0), without modulo bias.
  std::uint64_t index(std::uint64_t n);
  /// Standard normal (Box-Muller; no cached second value, so the stream is simple to reason about).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  bool bernoulli(double p) { return uniform01() < p; }

  /// An independent child stream identified by `stream`. The child's sequence depends only
  /// on this generator's seed and `stream`, not on how many numbers were drawn before.
  Rng fork(std::uint64_t stream) const;
  Rng fork(std::string_view stream) const;

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
};

/// splitmix64 finaliser: mixes a 64-bit value; used to derive seeds.
std::uint64_t mixSeed(std::uint64_t value);

}  // namespace refinery
