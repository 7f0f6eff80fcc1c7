#include "refinery/rng.h"

#include <cmath>

namespace refinery {

std::uint64_t mixSeed(std::uint64_t value) {
  value += 0x9e3779b97f4a7c15ULL;
  value = (value ^ (value >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  value = (value ^ (value >> 27U)) * 0x94d049bb133111ebULL;
  return value ^ (value >> 31U);
}

Rng::Rng(std::uint64_t seed) : seed_(seed), engine_(mixSeed(seed)) {}

double Rng::uniform01() {
  // 53 high bits -> a double in [0, 1) with every value equally likely.
  return static_cast<double>(engine_() >> 11U) * 0x1.0p-53;
}

std::uint64_t Rng::index(std::uint64_t n) {
  if (n <= 1) return 0;
  // Rejection sampling removes the modulo bias.
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t value = engine_();
  while (value >= limit) value = engine_();
  return value % n;
}

double Rng::normal() {
  double u1 = uniform01();
  while (u1 <= 0.0) u1 = uniform01();
  const double u2 = uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

Rng Rng::fork(std::uint64_t stream) const {
  return Rng(mixSeed(seed_ ^ mixSeed(stream + 0x632be59bd9b4e019ULL)));
}

Rng Rng::fork(std::string_view stream) const {
  // FNV-1a: a stable hash (std::hash is not guaranteed stable across implementations).
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : stream) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return fork(hash);
}

}  // namespace refinery
