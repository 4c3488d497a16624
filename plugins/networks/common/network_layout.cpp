// Builds the network's layout from the bus: see network_layout.hpp.
#include "network_layout.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace hebbsim::networks {

namespace {

// The code of a channel (metadata + `codes` overrides); none for an uncoded input.
std::optional<PopulationCode> code_for(const Node& codes, const std::string& signal,
                                       const Channel& channel, bool required) {
  double min = channel.min, max = channel.max;
  int neurons = channel.neurons;
  auto apply = [&](const Node& spec) {
    for (const auto& [key, value] : spec.entries()) {
      if (key == "neurons")
        neurons = static_cast<int>(value.as_int(0, 10000));
      else if (key == "min")
        min = value.as_double();
      else if (key == "max")
        max = value.as_double();
    }
  };
  if (const Node* s = codes.is_map() ? codes.find(signal) : nullptr) {
    apply(*s);
    if (const Node* c = s->find(channel.name)) apply(*c);
  }
  if (neurons == 0 && !required) return std::nullopt;
  try {
    return PopulationCode(min, max, neurons);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("network: channel '" + channel.name + "' of '" + signal +
                             "' cannot be coded: " + e.what() +
                             " (set its size/range with the `codes` parameter)");
  }
}

}  // namespace

NetworkLayout::NetworkLayout(const NetworkParams& p, Context& ctx)
    : delays(static_cast<int>(p.delay_steps.size())) {
  const Bus& bus = ctx.bus();
  // `codes` may only name signals and channels that exist.
  if (p.codes.is_map()) {
    for (const auto& [signal, spec] : p.codes.entries()) {
      const bool known = signal == p.teacher_signal ||
                         std::find(p.inputs.begin(), p.inputs.end(), signal) != p.inputs.end();
      if (!known || !spec.is_map())
        throw ConfigError(p.codes.key_where(signal),
                          "codes: '" + signal +
                              "' is not an input or the teacher signal, or "
                              "its value is not a map");
      const Signal* s = bus.find(signal);
      for (const auto& [key, value] : spec.entries()) {
        if (key == "neurons" || key == "min" || key == "max") continue;
        const bool channel = s && std::any_of(s->channels.begin(), s->channels.end(),
                                              [&k = key](const Channel& c) { return c.name == k; });
        if (!channel || !value.is_map())
          throw ConfigError(spec.key_where(key), "codes." + signal + ": '" + key +
                                                     "' is neither neurons/min/max nor a "
                                                     "channel of that signal given as a map");
      }
    }
  }

  for (std::size_t i = 0; i < p.inputs.size(); ++i) {
    const Signal& s = bus.get(p.inputs[i]);
    for (std::size_t c = 0; c < s.channels.size(); ++c) {
      const std::optional<PopulationCode> code =
          code_for(p.codes, p.inputs[i], s.channels[c], false);
      if (!code) {
        ctx.log("channel " + p.inputs[i] + "." + s.channels[c].name +
                " has no neuron count: not coded (use `codes` to code it)");
        continue;
      }
      sensors.push_back({p.inputs[i], s.channels[c].name, static_cast<int>(c), static_cast<int>(i),
                         *code, block});
      block += code->neurons();
    }
  }
  if (sensors.empty()) throw std::runtime_error("network: no input channel to code");

  hyp_offset = block * delays;
  n_aff = hyp_offset;
  if (!p.hypotheses_signal.empty()) {
    if (const Signal* h = bus.find(p.hypotheses_signal)) {
      for (std::size_t c = 0; c < h->channels.size(); ++c) {
        hypotheses.push_back({p.hypotheses_signal, h->channels[c].name, static_cast<int>(c), 0,
                              PopulationCode(-1, 1, p.hyp_neurons), n_aff});
        n_aff += p.hyp_neurons;
      }
    } else {
      ctx.log("no '" + p.hypotheses_signal + "' on the bus: no hypothesis neurons");
    }
  }

  const Signal& teacher = bus.get(p.teacher_signal);
  for (std::size_t c = 0; c < teacher.channels.size(); ++c) {
    joints.push_back({p.teacher_signal, teacher.channels[c].name, static_cast<int>(c), 0,
                      *code_for(p.codes, p.teacher_signal, teacher.channels[c], true), n_eff});
    n_eff += joints.back().code.neurons();
  }
  if (joints.empty())
    throw std::runtime_error("network: '" + p.teacher_signal + "' has no channels");
}

}  // namespace hebbsim::networks
