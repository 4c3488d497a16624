// Eq. 1, dense and sparse, by the ratio recurrence: see population_code.hpp.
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
  ratio_decay_ = std::exp(-2 * spacing_ * spacing_ * inv_two_sigma2_);
}

template <class Emit>
void PopulationCode::walk(double value, double cutoff, Emit&& emit) const {
  if (!std::isfinite(value)) return;
  const int nearest = neurons_ == 1 ? 0
                                    : static_cast<int>(std::lround(std::clamp(
                                          (value - min_) / spacing_, 0.0, neurons_ - 1.0)));
  // Walk out from the nearest centre with the Gaussian's ratio recurrence: with
  // d = chi_k - mu and spacing h, a_(k+1) / a_k = exp(-(2 d h + h^2) / (2 sigma^2)); that
  // ratio shrinks by q = exp(-h^2 / sigma^2) per neuron (precomputed), and the first ratio to
  // the right is q over the first to the left: 2 exp per population, whatever its size.
  // Activation falls off monotonically on both sides, so stopping at the cutoff is exact.
  const double d0 = centre(nearest) - value;
  const double a0 = std::exp(-d0 * d0 * inv_two_sigma2_);
  if (a0 < cutoff || a0 == 0) return;
  const double h = spacing_;
  const double q = ratio_decay_;
  const double left_ratio = std::exp((2 * d0 * h - h * h) * inv_two_sigma2_);
  double a = a0, ratio = left_ratio;
  for (int k = nearest - 1; k >= 0; --k) {
    a *= ratio;
    ratio *= q;
    if (a < cutoff || a == 0) break;
    emit(k, a);
  }
  emit(nearest, a0);
  a = a0;
  // The first ratios on both sides multiply to q (the exponents add to -2 h^2 / (2 sigma^2)).
  ratio = left_ratio > 0 ? q / left_ratio : std::exp(-(2 * d0 * h + h * h) * inv_two_sigma2_);
  for (int k = nearest + 1; k < neurons_; ++k) {
    a *= ratio;
    ratio *= q;
    if (a < cutoff || a == 0) break;
    emit(k, a);
  }
}

void PopulationCode::encode_dense(double value, Weight* out) const {
  std::fill(out, out + neurons_, Weight(0));
  walk(value, 0.0, [&](int k, double a) { out[k] = static_cast<Weight>(a); });
}

void PopulationCode::encode_sparse(double value, double cutoff, int offset,
                                   std::vector<Active>& out) const {
  const std::size_t first = out.size();
  walk(value, cutoff, [&](int k, double a) { append(out, offset + k, a); });
  // The walk emits the left neighbours outwards first: put the few neurons in index order.
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
            [](const Active& x, const Active& y) { return x.index < y.index; });
}

}  // namespace hebbsim::networks
