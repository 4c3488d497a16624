// Encodes the afferent input of a step: see afferent_input.hpp.
#include "afferent_input.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hebbsim::networks {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

AfferentInput::AfferentInput(const NetworkParams& params, const NetworkLayout& layout)
    : params_(&params), layout_(&layout) {
  const int max_lag = *std::max_element(params.delay_steps.begin(), params.delay_steps.end());
  sparse_queue_ = DelayQueue<std::vector<Active>>(max_lag);
  dense_queue_ = DelayQueue<std::vector<Weight>>(max_lag);
  u_.assign(params.dense ? layout.n_aff : 0, 0);
}

void AfferentInput::reset() {
  sparse_queue_.reset();
  dense_queue_.reset();
}

double AfferentInput::norm2() const {
  double norm2 = 0;
  if (params_->dense)
    for (Weight u : u_) norm2 += static_cast<double>(u) * u;
  else
    for (const Active& a : active_) norm2 += static_cast<double>(a.value) * a.value;
  return norm2;
}

void AfferentInput::encode(const Bus& bus, const AttemptInfo& attempt) {
  const NetworkParams& p = *params_;
  const NetworkLayout& layout = *layout_;
  input_signals_.clear();
  for (const std::string& name : p.inputs) input_signals_.push_back(&bus.get(name));
  auto value_of = [&](const Population& pop) {
    const Signal& s = *input_signals_[pop.input];
    if (static_cast<std::size_t>(pop.channel_index) >= s.values.size())
      throw std::runtime_error("network: signal '" + pop.signal + "' lost channel " + pop.channel);
    const double v = s.values[pop.channel_index];
    return p.clamp_codes && std::isfinite(v) ? std::clamp(v, pop.code.min(), pop.code.max()) : v;
  };

  // Hypotheses (Eq. 4) only when the protocol gives them; otherwise silent (zero).
  const Signal* hyp = nullptr;
  if (attempt.hypothesis && !layout.hypotheses.empty()) hyp = bus.find(p.hypotheses_signal);
  const double phase = std::cos(2 * kPi * attempt.time_s / p.hyp_tau);
  auto hyp_mu = [&](const Population& pop) {
    const double lambda = pop.channel_index < static_cast<int>(hyp->values.size())
                              ? hyp->values[pop.channel_index]
                              : 0.0;
    return lambda * phase;
  };

  if (p.dense) {
    std::vector<Weight>& slot = dense_queue_.next_slot();
    slot.resize(layout.block);
    for (const Population& pop : layout.sensors)
      pop.code.encode_dense(value_of(pop), slot.data() + pop.offset);
    dense_queue_.push();
    for (std::size_t k = 0; k < p.delay_steps.size(); ++k) {
      const std::vector<Weight>& code = dense_queue_.at(p.delay_steps[k]);
      std::copy(code.begin(), code.end(), u_.begin() + k * layout.block);
    }
    for (const Population& pop : layout.hypotheses) {
      if (hyp)
        pop.code.encode_dense(hyp_mu(pop), u_.data() + pop.offset);
      else
        std::fill(u_.begin() + pop.offset, u_.begin() + pop.offset + pop.code.neurons(), Weight(0));
    }
    return;
  }
  std::vector<Active>& slot = sparse_queue_.next_slot();
  slot.clear();
  for (const Population& pop : layout.sensors)
    pop.code.encode_sparse(value_of(pop), p.cutoff, pop.offset, slot);
  sparse_queue_.push();
  // Sized first and filled by index: push_back of this small struct went through a
  // store-forwarding stall per element.
  std::size_t total = 0;
  for (int lag : p.delay_steps) total += sparse_queue_.at(lag).size();
  active_.resize(total);
  Active* out = active_.data();
  for (std::size_t k = 0; k < p.delay_steps.size(); ++k) {
    const std::int32_t shift = static_cast<std::int32_t>(k) * layout.block;
    for (const Active& a : sparse_queue_.at(p.delay_steps[k])) {
      out->index = a.index + shift;
      out->value = a.value;
      ++out;
    }
  }
  if (hyp)
    for (const Population& pop : layout.hypotheses)
      pop.code.encode_sparse(hyp_mu(pop), p.cutoff, pop.offset, active_);
}

}  // namespace hebbsim::networks
