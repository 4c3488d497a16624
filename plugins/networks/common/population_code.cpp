#include "population_code.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hebbsim::networks {

namespace {

// Written field by field in place: push_back of a braced temporary went through a
// store-forwarding stall per element (two 4-byte stores read back as one 8-byte load).
inline void append(std::vector<Active>& out, int index, double value) {
  Active& a = out.emplace_back();
  a.index = index;
  a.value = static_cast<Weight>(value);
}

}  // namespace

PopulationCode::PopulationCode(double min, double max, int neurons)
    : min_(min), max_(max), neurons_(neurons) {
  if (neurons < 1) throw std::invalid_argument("a population needs at least 1 neuron");
  if (!(max > min))
    throw std::invalid_argument("a population needs max > min (got [" + std::to_string(min) + ", " +
                                std::to_string(max) + "])");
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
    for (int k = 0; k < neurons_; ++k) append(out, offset + k, activation(value, k));
    return;
  }
  const int nearest = neurons_ == 1 ? 0
                                    : static_cast<int>(std::lround(std::clamp(
                                          (value - min_) / spacing_, 0.0, neurons_ - 1.0)));
  // Walk out from the nearest centre with the Gaussian's ratio recurrence: with
  // d = chi_k - mu and spacing h, a_(k+1) / a_k = exp(-(2 d h + h^2) / (2 sigma^2)), and
  // that ratio itself shrinks by q = exp(-h^2 / sigma^2) per neuron: 3 exp per population.
  const double d0 = centre(nearest) - value;
  const double a0 = std::exp(-d0 * d0 * inv_two_sigma2_);
  if (a0 < cutoff) return;
  const double h = spacing_;
  const double q = std::exp(-2 * h * h * inv_two_sigma2_);
  const std::size_t first = out.size();  // left neighbours, walked outwards, then reversed
  double a = a0, ratio = std::exp((2 * d0 * h - h * h) * inv_two_sigma2_);
  for (int k = nearest - 1; k >= 0; --k) {
    a *= ratio;
    ratio *= q;
    if (a < cutoff) break;
    append(out, offset + k, a);
  }
  std::reverse(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  append(out, offset + nearest, a0);
  a = a0;
  ratio = std::exp(-(2 * d0 * h + h * h) * inv_two_sigma2_);
  for (int k = nearest + 1; k < neurons_; ++k) {
    a *= ratio;
    ratio *= q;
    if (a < cutoff) break;
    append(out, offset + k, a);
  }
}

}  // namespace hebbsim::networks
