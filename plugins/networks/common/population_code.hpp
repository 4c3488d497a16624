// Eq. 1 of the paper: a value is coded by a population of neurons with Gaussian tuning
// curves, v_k = exp(-(chi_k - mu)^2 / (2 sigma^2)), sigma = r / (2p), the centres chi_k
// spread evenly over [min, max] (both ends included; one neuron sits at the middle).
#pragma once

#include <cstdint>
#include <vector>

namespace hebbsim::networks {

using Weight = float;  // weights and activations; see README ("Precision")

// One active neuron of a sparse code: its index inside the population's block and value.
struct Active {
  std::int32_t index;
  Weight value;
};

class PopulationCode {
 public:
  PopulationCode() = default;
  PopulationCode(double min, double max, int neurons);  // throws on neurons < 1 or max <= min

  double min() const { return min_; }
  double max() const { return max_; }
  int neurons() const { return neurons_; }
  double sigma() const { return sigma_; }
  double spacing() const { return spacing_; }
  double centre(int k) const { return neurons_ == 1 ? 0.5 * (min_ + max_) : min_ + k * spacing_; }

  // Every neuron's activation, written to out[0 .. neurons).
  void encode_dense(double value, Weight* out) const;
  // The neurons whose activation is >= cutoff (all non-zero ones when cutoff <= 0),
  // appended to `out` in index order with indices shifted by `offset`. Exact: the dropped
  // neurons are exactly those below the cutoff, found by walking out from the nearest
  // centre (activation falls off monotonically on both sides). A NaN or infinite value codes
  // as silence (all zero), in both encoders.
  void encode_sparse(double value, double cutoff, int offset, std::vector<Active>& out) const;

 private:
  // Calls emit(k, activation) for the neurons >= cutoff, computed by a recurrence from the
  // nearest centre (relative error ~1e-15 per neuron against Eq. 1 evaluated directly); stops where
  // an activation underflows to 0.
  template <class Emit>
  void walk(double value, double cutoff, Emit&& emit) const;

  double min_ = 0, max_ = 1;
  int neurons_ = 1;
  double sigma_ = 0.5, spacing_ = 0;
  double inv_two_sigma2_ = 2;
};

}  // namespace hebbsim::networks
