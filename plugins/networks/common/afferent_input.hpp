// The afferent code of one step: every sensor's population code (Eq. 1) at every delay,
// read from the delay queue (so each sensor is coded once per step, not once per delay),
// then the hypotheses (Eq. 4). The sparse kernel gets the list of active neurons, the dense
// kernel every neuron's activation.
#pragma once

#include <hebbsim/plugin.hpp>
#include <vector>

#include "delay_queue.hpp"
#include "network_layout.hpp"
#include "network_params.hpp"
#include "population_code.hpp"

namespace hebbsim::networks {

class AfferentInput {
 public:
  AfferentInput() = default;
  // `params` and `layout` must outlive this (the network holds all three).
  AfferentInput(const NetworkParams& params, const NetworkLayout& layout);

  void reset();  // at every attempt: no past leaks across attempts
  void encode(const Bus& bus, const AttemptInfo& attempt);

  // Sparse kernel: the active neurons of all delays (delay-major), then the hypotheses.
  const std::vector<Active>& active() const { return active_; }
  // Dense kernel: every afferent neuron's activation.
  const std::vector<Weight>& dense() const { return u_; }
  double norm2() const;  // |u|^2

 private:
  const NetworkParams* params_ = nullptr;
  const NetworkLayout* layout_ = nullptr;
  DelayQueue<std::vector<Active>> sparse_queue_;
  DelayQueue<std::vector<Weight>> dense_queue_;
  std::vector<const Signal*> input_signals_;  // this step's input signals, by inputs index
  std::vector<Active> active_;
  std::vector<Weight> u_;
};

}  // namespace hebbsim::networks
