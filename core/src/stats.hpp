// Small statistics the reports need.
//
// The seed is the unit of replication: each seed trains its own network, so the attempts of
// one seed are not independent draws; intervals over seeds (Student's t on the per-seed
// values) stand beside the per-attempt Wilson interval, which treats them as independent.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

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

// Mean of per-seed values with its 95 % t interval (seeds - 1 degrees of freedom). With one
// seed the interval is undefined (NaN).
struct OverSeeds {
  double mean = 0, lo = NAN, hi = NAN;
  double sd = NAN;  // between-seed standard deviation
  int seeds = 0;
};
OverSeeds over_seeds(const std::vector<double>& per_seed);

// The ratio mean(y) / mean(x) of paired per-seed values (the cluster ratio estimator, its
// variance linearised), with its 95 % t interval.
OverSeeds ratio_over_seeds(const std::vector<double>& x, const std::vector<double>& y);

// Two-sided exact McNemar test: b pairs where only the first succeeded, c only the second.
double mcnemar_exact(int b, int c);

// Seeds needed to detect a difference `delta` (two-sided 5 %, power 80 %, t on per-seed
// differences) when those differences have standard deviation `sd`.
int seeds_to_detect(double delta, double sd);

}  // namespace hebbsim
