#include "population_code.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hebbsim::networks {

PopulationCode::PopulationCode(double min, double max, int neurons)
    : min_(min), max_(max), neurons_(neurons) {
  if (neurons < 1) throw std::invalid_argument("a population needs at least 1 neuron");
  if (!(max > min))
    throw std::invalid_argument("a population needs max > min (got [" + std::to_string(min) +
                                ", " + std::to_string(max) + "])");
  sigma_ = (max - min) / (2.0 * neurons);
  spacing_ = neurons > 1 ? (max - min) / (neurons - 1) : 0.0;
  inv_two_sigma2_ = 1.0 / (2.0 * sigma_ * sigma_);
}

double PopulationCode::activation(double value, int k) const {
  const double d = centre(k) - value;
  return std::exp(-d * d * inv_two_sigma2_);
}

void PopulationCode::encode_dense(double value, Weight* out) const {
  for (int k = 0; k < neurons_; ++k)
    out[k] = !std::isfinite(value) ? Weight(0) : static_cast<Weight>(activation(value, k));
}

void PopulationCode::encode_sparse(double value, double cutoff, int offset,
                                   std::vector<Active>& out) const {
  if (!std::isfinite(value)) return;
  if (cutoff <= 0) {
    for (int k = 0; k < neurons_; ++k)
      out.push_back({offset + k, static_cast<Weight>(activation(value, k))});
    return;
  }
  const int nearest =
      neurons_ == 1
          ? 0
          : static_cast<int>(std::lround(std::clamp((value - min_) / spacing_, 0.0, neurons_ - 1.0)));
  if (activation(value, nearest) < cutoff) return;
  int lo = nearest, hi = nearest;
  while (lo > 0 && activation(value, lo - 1) >= cutoff) --lo;
  while (hi < neurons_ - 1 && activation(value, hi + 1) >= cutoff) ++hi;
  for (int k = lo; k <= hi; ++k) out.push_back({offset + k, static_cast<Weight>(activation(value, k))});
}

}  // namespace hebbsim::networks
