#pragma once
// The random numbers of trials, the same on every standard library (std::*_distribution's
// algorithms are not fixed by the standard): SplitMix64 for seeding streams, uniform doubles from
// a generator's top 53 bits, and standard normals by Box–Muller.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace ringtoss {

// SplitMix64's output function (Steele, Lea & Flood 2014): nearby inputs give unrelated outputs.
inline std::uint64_t SplitMix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A double in [0, 1).
inline double UnitDraw(std::mt19937_64& generator) {
  return static_cast<double>(generator() >> 11) * 0x1.0p-53;
}

// A standard normal (Box–Muller, the cosine branch: two uniform draws per normal).
inline double NormalDraw(std::mt19937_64& generator) {
  const double u1 = UnitDraw(generator);
  const double u2 = UnitDraw(generator);
  return std::sqrt(-2.0 * std::log1p(-u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace ringtoss
