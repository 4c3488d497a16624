// The network's parameters: their list (names, defaults, doc strings) and their values as
// read and checked in configure(), which also declares the signals the network reads and
// publishes.
#pragma once

#include <hebbsim/plugin.hpp>
#include <string>
#include <vector>

#include "learning_rule.hpp"

namespace hebbsim::networks {

enum class DecoderKind { WinnerTakeAll, Centroid, Gaussian };

struct NetworkParams {
  std::vector<std::string> inputs;
  std::string teacher_signal, hypotheses_signal, actor_signal, prefix, load_path;
  std::string figure_joint, pixel_figure_joint;  // the joints the report's weight figures show
  Node codes;
  std::vector<double> delays_s;
  std::vector<int> delay_steps;  // delays_s in steps of dt
  double eta = 0, stop_threshold = 0.1, cutoff = 0, hyp_tau = 60, init_sd = 0;
  bool normalized = false, dense = false, save = true, publish_activation = false;
  bool clamp_codes = false;  // values outside a population's range code as its nearest end
  int sync_steps = 1, learn_steps = 1, hyp_neurons = 35, decoder_window = 2, log_steps = 1;
  DecoderKind decoder = DecoderKind::WinnerTakeAll;
  double dt = 0.05;  // the step period (s)

  // The prediction network has its own weights (sync_period longer than a step).
  bool separate_prediction() const { return sync_steps > 1; }
  // Output files of a network publishing under another prefix than "network" start with
  // that prefix, so two networks can share an output directory.
  std::string file_prefix() const { return prefix == "network" ? "" : prefix + "_"; }
};

std::vector<ParamSpec> network_parameters(const LearningRule& rule);

// Reads and checks `params` (Params::fail at the offending one) and declares the wiring.
NetworkParams read_network_params(const Params& params, Context& ctx);

}  // namespace hebbsim::networks
