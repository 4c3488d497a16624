// Small statistics the reports need.
#pragma once

#include <cmath>
#include <utility>

namespace hebbsim {

// Wilson score interval for k successes in n trials (z = 1.96 for 95 %).
inline std::pair<double, double> wilson_interval(int k, int n, double z = 1.959963984540054) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(k) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace hebbsim
