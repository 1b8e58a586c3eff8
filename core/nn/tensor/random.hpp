#pragma once
// Deterministic random numbers: the same seed gives the same weights and dropout masks on every
// machine and thread count (no std::*_distribution, whose output is implementation-defined).
#include <cmath>
#include <cstdint>

namespace e2e::nn {

// SplitMix64's finaliser: a bijective mix of 64 bits.
inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline std::uint64_t hash_pair(std::uint64_t a, std::uint64_t b) {
  return mix64(mix64(a) ^ b);
}

// [0, 1) from the top 53 bits.
inline double unit_interval(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() { return mix64(state_++); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit_interval(next()); }
  // Box-Muller; one normal per call keeps the sequence simple to reproduce.
  double normal() {
    const double u1 = 1.0 - unit_interval(next());
    const double u2 = unit_interval(next());
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace e2e::nn
