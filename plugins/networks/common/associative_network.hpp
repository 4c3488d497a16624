// The two networks of the paper (learning and prediction) in one plugin, sharing the
// afferent coding and the delay queue, with the learning rule as the only difference
// between the predictive Hebbian plugin and its plain Hebbian baseline.
//
// Weights live in three buffers of the same layout W[afferent j][efferent i]:
//  - learning: the learning network's weights, updated at every learning step of an
//    attempt (tentative until the attempt ends);
//  - committed: the weights as of the end of the last successful attempt;
//  - prediction: what the prediction network propagates (Eq. 2). It receives the learning
//    weights every sync_period of learning and at the end of every attempt. With the
//    default sync_period 0 it is the learning buffer itself (synchronised every step).
// end_attempt(success) commits the attempt's changes or rolls them back (rows touched
// during the attempt are tracked, so neither costs a full copy).
#pragma once

#include <cmath>
#include <fstream>
#include <hebbsim/plugin.hpp>
#include <optional>
#include <string>
#include <vector>

#include "delay_queue.hpp"
#include "kernels.hpp"
#include "population_code.hpp"

namespace hebbsim::networks {

enum class Rule {
  PredictiveHebbian,  // Eq. 3: dw_ij = eta * u_j * (e_i - e_pred_i)
  Hebbian,            // earlier work: dw_ij = eta * u_j * e_i
};

enum class Decoder { WinnerTakeAll, Centroid, Gaussian };

class AssociativeNetwork : public Plugin {
 public:
  explicit AssociativeNetwork(Rule rule) : rule_(rule) {}
  static std::vector<ParamSpec> parameters(Rule rule);

  void configure(const Params& params, Context& ctx) override;
  void start(Context& ctx) override;
  void begin_attempt(Context& ctx) override;
  void step(Context& ctx) override;
  void end_attempt(bool success, Context& ctx) override;
  void end_phase(Context& ctx) override;
  void finish(Context& ctx) override;
  void draw_overlay(Overlay& overlay) const override;

 private:
  struct Population {
    std::string signal;   // bus signal ("encoders", "task.hypotheses", "teacher.command")
    std::string channel;  // channel name in it
    int channel_index = 0;
    int input = 0;  // index into inputs_ (sensor populations)
    PopulationCode code;
    int offset = 0;  // first neuron: inside the delay block (sensors), absolute otherwise
  };

  void build_layout(Context& ctx);
  // The code of a channel (metadata + `codes` overrides); none for an uncoded input.
  std::optional<PopulationCode> code_for(const std::string& signal, const Channel& channel,
                                         bool required) const;
  void encode_afferent(Context& ctx);
  void predict();
  void decode();
  void learn(Context& ctx);
  void sync_prediction();
  void flush_deferred();
  WeightBuffer& prediction_weights() { return separate_prediction_ ? w_pred_ : w_learn_; }
  void touch(int row);
  void recompute_means();
  void log_means(Context& ctx, bool force);
  void save_weights(const std::string& path, const std::string& phase) const;
  void load_weights(const std::string& path);
  std::string sidecar_json(const std::string& phase) const;
  // Output files of a network publishing under another prefix than "network" start with
  // that prefix, so two networks can share an output directory.
  std::string file_prefix() const { return prefix_ == "network" ? "" : prefix_ + "_"; }

  Rule rule_;
  // Parameters.
  std::vector<std::string> inputs_;
  std::string teacher_signal_, hypotheses_signal_, actor_signal_, prefix_, load_path_;
  Node codes_;
  std::vector<double> delays_s_;
  std::vector<int> delay_steps_;
  double eta_ = 0, stop_threshold_ = 0.1, cutoff_ = 0, hyp_tau_ = 60, init_sd_ = 0;
  bool normalized_ = false, dense_ = false, save_ = true, publish_activation_ = false;
  int sync_steps_ = 1, hyp_neurons_ = 35, decoder_window_ = 2, log_steps_ = 1;
  Decoder decoder_ = Decoder::WinnerTakeAll;
  double dt_ = 0.05;

  // Layout.
  std::vector<Population> sensors_, hypotheses_, joints_;
  int block_ = 0;       // afferent neurons per delay
  int hyp_offset_ = 0;  // first hypothesis neuron
  int n_aff_ = 0, n_eff_ = 0;
  int stride_ = 0;  // floats per row of W: n_eff_ padded to a cache line

  // Weights and their bookkeeping.
  WeightBuffer w_learn_, w_committed_, w_pred_;  // n_aff_ rows of stride_ (padding: 0)
  bool separate_prediction_ = false;
  std::vector<char> touched_attempt_, touched_sync_;
  std::vector<int> rows_attempt_, rows_sync_;
  int steps_since_sync_ = 0;
  // A learning step's update waits for the next prediction, which applies it while it
  // reads the same rows (one pass over memory instead of two); only when the prediction
  // network reads the learning buffer (sync every step) with the sparse kernel.
  std::vector<int> deferred_rows_;
  std::vector<char> deferred_flag_;
  std::vector<Weight> deferred_scale_;
  WeightBuffer deferred_err_;
  std::vector<double> block_sums_;  // sum of the learning weights per delay (+ hypotheses)

  // Per-step state.
  DelayQueue<std::vector<Active>> sparse_queue_;
  DelayQueue<std::vector<Weight>> dense_queue_;
  std::vector<const Signal*> input_signals_;  // this step's input signals, by inputs_ index
  std::vector<Active> active_;                // sparse afferent code, all delays + hypotheses
  std::vector<Weight> u_;                     // dense afferent code (dense kernel)
  WeightBuffer e_, pred_, err_;               // stride_ long (padding: 0)
  std::vector<double> command_, teacher_values_;
  double stop_ = 0, rmse_ = std::nan("");
  bool warned_unstable_ = false;

  // Statistics and outputs.
  double sq_error_sum_ = 0;
  long teacher_steps_ = 0, learn_steps_attempt_ = 0;
  long steps_total_ = 0, learn_steps_total_ = 0, attempts_committed_ = 0;
  std::ofstream rmse_csv_, means_csv_;
};

}  // namespace hebbsim::networks
