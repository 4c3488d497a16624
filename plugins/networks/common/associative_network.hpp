// The network plugin: the two networks of the paper (learning and prediction) over one
// afferent code, with the learning rule as the only difference between the predictive
// Hebbian plugin and its plain Hebbian baseline. This class is the glue; the pieces:
//  - network_params:  the parameters, read and checked, and the declared wiring;
//  - network_layout:  which signal/channel is which neurons, at which delay; hypotheses;
//  - afferent_input:  the afferent code of a step (population codes, delay queue, Eq. 4);
//  - weight_store:    the weights (learning, committed, prediction), Eq. 2 and the update,
//                     commit/rollback, sync, the deferred update, per-delay sums;
//  - learning_rule:   the error term of Eq. 3 (or the plain Hebbian rule);
//  - decoder:         command and stop from the efferent activations;
//  - weight_files, network_log: the output files.
#pragma once

#include <cmath>
#include <hebbsim/plugin.hpp>
#include <memory>
#include <string>
#include <vector>

#include "afferent_input.hpp"
#include "decoder.hpp"
#include "learning_rule.hpp"
#include "network_layout.hpp"
#include "network_log.hpp"
#include "network_params.hpp"
#include "weight_figures.hpp"
#include "weight_files.hpp"
#include "weight_store.hpp"

namespace hebbsim::networks {

class AssociativeNetwork : public Plugin {
 public:
  // The learning rule by name (make_learning_rule).
  explicit AssociativeNetwork(const std::string& rule) : rule_(make_learning_rule(rule)) {}
  static std::vector<ParamSpec> parameters(const std::string& rule) {
    return network_parameters(*make_learning_rule(rule));
  }
  // Not copied or moved: its pieces point at params_ and layout_.
  AssociativeNetwork(const AssociativeNetwork&) = delete;
  AssociativeNetwork& operator=(const AssociativeNetwork&) = delete;

  void configure(const Params& params, Context& ctx) override;
  void start(Context& ctx) override;
  void begin_attempt(Context& ctx) override;
  void step(Context& ctx) override;
  void end_attempt(bool success, Context& ctx) override;
  void end_phase(Context& ctx) override;
  void finish(Context& ctx) override;
  void draw_overlay(Overlay& overlay) const override;

 private:
  void publish_signals(Context& ctx);
  void learn(Context& ctx);
  void log_means(Context& ctx, bool force);
  // Seconds of teacher actuation learned from (each learning step stands for learn_period).
  double learn_seconds() const {
    return static_cast<double>(learn_steps_total_) * params_.learn_steps * params_.dt;
  }

  std::unique_ptr<const LearningRule> rule_;
  NetworkParams params_;
  NetworkLayout layout_;
  AfferentInput input_;
  WeightStore weights_;
  Decoder decoder_;
  WeightFiles files_;
  NpyMatrix loaded_;  // load_weights, read in configure
  NetworkLog log_;

  // Per-step state.
  WeightBuffer e_, pred_, err_;  // target code, prediction, error term: stride long (padding 0)
  std::vector<double> command_, teacher_values_;
  double stop_ = 0, rmse_ = std::nan("");
  bool warned_unstable_ = false, drawn_weights_ = false;

  // Statistics.
  double sq_error_sum_ = 0;
  long teacher_steps_ = 0, learn_steps_attempt_ = 0, steps_attempt_ = 0;
  long steps_total_ = 0, learn_steps_total_ = 0, attempts_committed_ = 0;
};

}  // namespace hebbsim::networks
