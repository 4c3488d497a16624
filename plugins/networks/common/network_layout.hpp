// Which neuron is what: every coded channel of the inputs is a population of afferent
// neurons, repeated once per delay (delay-major blocks), then one population per hypothesis
// channel at delay 0; every channel of the teacher signal is a population of efferent
// neurons. Built once at start from the channels on the bus (and the `codes` overrides).
#pragma once

#include <hebbsim/plugin.hpp>
#include <string>
#include <vector>

#include "network_params.hpp"
#include "population_code.hpp"

namespace hebbsim::networks {

struct Population {
  std::string signal;   // bus signal ("encoders", "task.hypotheses", "teacher.command")
  std::string channel;  // channel name in it
  int channel_index = 0;
  int input = 0;  // index into NetworkParams::inputs (sensor populations)
  PopulationCode code;
  int offset = 0;  // first neuron: inside the delay block (sensors), absolute otherwise
};

struct NetworkLayout {
  NetworkLayout() = default;
  // Throws ConfigError for a `codes` entry naming no input/teacher signal or channel, and
  // std::runtime_error for a channel that cannot be coded or a layout without neurons.
  NetworkLayout(const NetworkParams& params, Context& ctx);

  std::vector<Population> sensors, hypotheses, joints;
  int delays = 0;      // delay blocks
  int block = 0;       // afferent neurons per delay
  int hyp_offset = 0;  // first hypothesis neuron (= block * delays)
  int n_aff = 0, n_eff = 0;
};

}  // namespace hebbsim::networks
