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
  double activation(double value, int k) const;

  // Every neuron's activation, written to out[0 .. neurons).
  void encode_dense(double value, Weight* out) const;
  // The neurons whose activation is >= cutoff (all when cutoff <= 0), appended to `out`
  // with indices shifted by `offset`. Exact: the dropped neurons are exactly those below
  // the cutoff, found by walking out from the nearest centre (activation falls off
  // monotonically on both sides). A NaN or infinite value codes
  // as silence (all zero), in both encoders.
  void encode_sparse(double value, double cutoff, int offset, std::vector<Active>& out) const;

 private:
  double min_ = 0, max_ = 1;
  int neurons_ = 1;
  double sigma_ = 0.5, spacing_ = 0;
  double inv_two_sigma2_ = 2;
};

}  // namespace hebbsim::networks
