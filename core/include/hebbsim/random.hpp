// Draws from a plugin's stream (Context::rng) that are the same on every standard library:
// std::uniform_real_distribution and friends are not specified bit for bit.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace hebbsim {

// Uniform in [lo, hi) from the top 53 bits.
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// An index in [0, n), unbiased.
inline int uniform_index(std::mt19937_64& rng, int n) {
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
  std::uint64_t r;
  do r = rng();
  while (r >= limit);
  return static_cast<int>(r % range);
}

// A standard normal draw (Box-Muller on the uniforms above).
inline double gaussian(std::mt19937_64& rng) {
  const double u1 = 1 - uniform(rng, 0, 1), u2 = uniform(rng, 0, 1);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

}  // namespace hebbsim
