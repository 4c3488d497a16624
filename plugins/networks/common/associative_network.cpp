#include "associative_network.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <hebbsim/npy.hpp>
#include <hebbsim/signals.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "kernels.hpp"

namespace hebbsim::networks {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Phase names become file names.
std::string file_safe(const std::string& name) {
  std::string out = name.empty() ? "phase" : name;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  return out;
}

// Steps of `dt` in `seconds`; fails (at `param`) unless it is a whole number of steps.
int whole_steps(const Params& params, const std::string& param, double seconds, double dt) {
  const double steps = seconds / dt;
  const double rounded = std::round(steps);
  if (seconds < 0 || std::abs(steps - rounded) > 1e-6 * std::max(1.0, rounded))
    params.fail(param, number(seconds) + " s is not a non-negative multiple of the step period " +
                           number(dt) + " s (rate " + number(1 / dt) + " Hz)");
  return static_cast<int>(rounded);
}

}  // namespace

std::vector<ParamSpec> AssociativeNetwork::parameters(Rule rule) {
  const bool predictive = rule == Rule::PredictiveHebbian;
  return {
      {"inputs", ParamType::Strings, "[encoders, pixels]",
       "bus signals coded as afferent input (each channel one Gaussian population, Eq. 1, "
       "size and range from the channel metadata unless `codes` overrides them)"},
      {"codes", ParamType::Any, "{}",
       "overrides of population size/range: {SIGNAL: {neurons: N, min: A, max: B}} for every "
       "channel of SIGNAL, or {SIGNAL: {CHANNEL: {neurons, min, max}}} per channel; SIGNAL is "
       "an input or the teacher signal"},
      {"delays", ParamType::Doubles, "[0, 1.5, 3]",
       "delays (s) at which every sensor feeds the network; each a multiple of the step "
       "period 1/rate. Until a delay has elapsed in an attempt, the attempt's first sample "
       "is used"},
      {"teacher", ParamType::String, "teacher.command",
       "bus signal with the teacher's joint velocities: its channels (range, neurons) define "
       "the efferent populations (Table II) and the layout of <signals>.command"},
      {"hypotheses", ParamType::String, "task.hypotheses",
       "bus signal of 0/1 hypothesis labels (one population per channel, Eq. 4); '' or a "
       "signal absent at start: no hypothesis neurons"},
      {"hypothesis_neurons", ParamType::Int, "35", "neurons per hypothesis population"},
      {"hypothesis_tau", ParamType::Double, "60",
       "period tau (s) of the hypothesis pattern mu = lambda*cos(2*pi*t/tau), t = time in the "
       "attempt"},
      {"eta", ParamType::Double, predictive ? "0.002" : "0.0001",
       predictive ? "learning rate of Eq. 3. Each step is LMS: stable for 0 < eta*|u|^2 < 2, "
                    "|u|^2 ~ 1.03 x active populations (~194 at the paper's size, so < 0.0103; "
                    "the default gives eta*|u|^2 ~ 0.4)"
                  : "learning rate of the plain Hebbian rule dw = eta*u*e (weights grow "
                    "without bound; the decoded command is scale-free)"},
      {"normalized", ParamType::Bool, "false",
       "divide eta by |u|^2 at every step (normalised LMS: stable for 0 < eta < 2 whatever "
       "the input size)"},
      {"sync_period", ParamType::Double, "0",
       "seconds of learning between copies of the learning weights to the prediction network "
       "(a multiple of the step period); 0 = every step (exact LMS). The copy also happens "
       "at the end of every attempt"},
      {"decoder", ParamType::String, "wta",
       "command from the efferent activations per joint: wta = centre of the most active "
       "neuron (paper); centroid = centre of mass of the positive activations within "
       "decoder_window neurons of the peak; gaussian = peak of the Gaussian through the peak "
       "and its two neighbours (exact for a clean code; wta where it does not apply)"},
      {"decoder_window", ParamType::Int, "2", "half-width (neurons) of the centroid decoder"},
      {"stop_threshold", ParamType::Double, "0.1",
       "<signals>.stop is 1 when the mean over joints of the per-joint maximum efferent "
       "activation is below this"},
      {"cutoff", ParamType::Double, "1e-6",
       "afferent activations below this are dropped (the sparse code); 0 keeps every neuron "
       "(exact, slower)"},
      {"kernel", ParamType::String, "sparse",
       "sparse (active neurons only) or dense (reference: every afferent neuron, no cutoff)"},
      {"load_weights", ParamType::Path, "''",
       "a weights .npy (float32, afferent x efferent) to start from; its .json sidecar, if "
       "present, must describe the same layout"},
      {"init_sd", ParamType::Double, "0",
       "standard deviation of Gaussian initial weights (0: all zero), drawn from the plugin's "
       "seeded stream"},
      {"save_weights", ParamType::Bool, "true",
       "write weights_<phase>.npy and .json to the output directory at the end of each phase"},
      {"log_period", ParamType::Double, "1",
       "seconds between rows of weight_means.csv (a multiple of the step period; 0 = every "
       "step); a row is also written at the end of every attempt"},
      {"publish_activation", ParamType::Bool, "false",
       "also publish <signals>.activation: the prediction network's activation of every "
       "efferent neuron (Eq. 2), channels jJnK = joint J, neuron K (off by default: it costs "
       "a 234-channel bus copy per step)"},
      {"actor", ParamType::String, signals::kActor,
       "bus signal saying who acts (0 the teacher, 1 the robot): the network learns only while "
       "the teacher acts; without it on the bus, the teacher always acts"},
      {"signals", ParamType::String, "network",
       "prefix of the published signals: <signals>.command, .stop, .rmse, .activation; "
       "with another prefix than 'network' the output files start with '<signals>_' (so "
       "a baseline can run beside the main network)"},
  };
}

void AssociativeNetwork::configure(const Params& params, Context& ctx) {
  dt_ = 1.0 / ctx.rate_hz();
  inputs_ = params.get_strings("inputs");
  codes_ = params.node("codes");
  if (!codes_.is_null() && !codes_.is_map()) params.fail("codes", "must be a map of signals");
  teacher_signal_ = params.get_string("teacher");
  hypotheses_signal_ = params.get_string("hypotheses");
  prefix_ = params.get_string("signals");
  load_path_ = params.get_path("load_weights");
  delays_s_ = params.get_doubles("delays");
  if (delays_s_.empty()) params.fail("delays", "needs at least one delay");
  delay_steps_.clear();
  for (double d : delays_s_) delay_steps_.push_back(whole_steps(params, "delays", d, dt_));
  eta_ = params.get_double("eta");
  if (!(eta_ >= 0)) params.fail("eta", "must be >= 0");
  normalized_ = params.get_bool("normalized");
  if (normalized_ && eta_ >= 2) params.fail("eta", "normalised LMS needs 0 <= eta < 2");
  sync_steps_ =
      std::max(1, whole_steps(params, "sync_period", params.get_double("sync_period"), dt_));
  separate_prediction_ = sync_steps_ > 1;
  const std::string decoder = params.get_string("decoder");
  if (decoder == "wta")
    decoder_ = Decoder::WinnerTakeAll;
  else if (decoder == "centroid")
    decoder_ = Decoder::Centroid;
  else if (decoder == "gaussian")
    decoder_ = Decoder::Gaussian;
  else
    params.fail("decoder", "'" + decoder + "' is not one of wta, centroid, gaussian");
  decoder_window_ = static_cast<int>(params.get_int("decoder_window"));
  if (decoder_window_ < 0) params.fail("decoder_window", "must be >= 0");
  stop_threshold_ = params.get_double("stop_threshold");
  cutoff_ = params.get_double("cutoff");
  if (!(cutoff_ >= 0 && cutoff_ < 1)) params.fail("cutoff", "must be in [0, 1)");
  const std::string kernel = params.get_string("kernel");
  if (kernel != "sparse" && kernel != "dense")
    params.fail("kernel", "'" + kernel + "' is not one of sparse, dense");
  dense_ = kernel == "dense";
  hyp_neurons_ = static_cast<int>(params.get_int("hypothesis_neurons"));
  if (hyp_neurons_ < 1) params.fail("hypothesis_neurons", "must be >= 1");
  hyp_tau_ = params.get_double("hypothesis_tau");
  if (!(hyp_tau_ > 0)) params.fail("hypothesis_tau", "must be > 0");
  init_sd_ = params.get_double("init_sd");
  if (!(init_sd_ >= 0)) params.fail("init_sd", "must be >= 0");
  save_ = params.get_bool("save_weights");
  publish_activation_ = params.get_bool("publish_activation");
  log_steps_ = std::max(1, whole_steps(params, "log_period", params.get_double("log_period"), dt_));
  actor_signal_ = params.get_string("actor");

  for (std::size_t i = 0; i < inputs_.size(); ++i)
    ctx.reads(inputs_[i], params.given("inputs") ? params.node("inputs").items()[i].where()
                                                 : params.where("inputs"));
  ctx.reads(teacher_signal_, params.where("teacher"));
  if (!hypotheses_signal_.empty())
    ctx.reads(hypotheses_signal_, params.where("hypotheses"), Need::Optional);
  ctx.reads(actor_signal_, params.where("actor"), Need::Optional);
  for (const char* output : {".command", ".stop", ".rmse"})
    ctx.publishes(prefix_ + output, params.where("signals"));
  if (publish_activation_) ctx.publishes(prefix_ + ".activation", params.where("signals"));
}

std::optional<PopulationCode> AssociativeNetwork::code_for(const std::string& signal,
                                                           const Channel& channel,
                                                           bool required) const {
  double min = channel.min, max = channel.max;
  int neurons = channel.neurons;
  auto apply = [&](const Node& spec) {
    for (const auto& [key, value] : spec.entries()) {
      if (key == "neurons")
        neurons = static_cast<int>(value.as_int());
      else if (key == "min")
        min = value.as_double();
      else if (key == "max")
        max = value.as_double();
    }
  };
  if (const Node* s = codes_.is_map() ? codes_.find(signal) : nullptr) {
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

void AssociativeNetwork::build_layout(Context& ctx) {
  const Bus& bus = ctx.bus();
  // `codes` may only name signals and channels that exist.
  if (codes_.is_map()) {
    for (const auto& [signal, spec] : codes_.entries()) {
      const bool known = signal == teacher_signal_ ||
                         std::find(inputs_.begin(), inputs_.end(), signal) != inputs_.end();
      if (!known || !spec.is_map())
        throw ConfigError(codes_.key_where(signal),
                          "codes: '" + signal +
                              "' is not an input or the teacher signal, or "
                              "its value is not a map");
      const Signal* s = bus.find(signal);
      for (const auto& [key, value] : spec.entries()) {
        if (key == "neurons" || key == "min" || key == "max") continue;
        const bool channel = s && std::any_of(s->channels.begin(), s->channels.end(),
                                              [&](const Channel& c) { return c.name == key; });
        if (!channel || !value.is_map())
          throw ConfigError(spec.key_where(key), "codes." + signal + ": '" + key +
                                                     "' is neither neurons/min/max nor a "
                                                     "channel of that signal given as a map");
      }
    }
  }

  sensors_.clear();
  block_ = 0;
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    const Signal& s = bus.get(inputs_[i]);
    for (std::size_t c = 0; c < s.channels.size(); ++c) {
      const std::optional<PopulationCode> code = code_for(inputs_[i], s.channels[c], false);
      if (!code) {
        ctx.log("channel " + inputs_[i] + "." + s.channels[c].name +
                " has no neuron count: not coded (use `codes` to code it)");
        continue;
      }
      sensors_.push_back({inputs_[i], s.channels[c].name, static_cast<int>(c), static_cast<int>(i),
                          *code, block_});
      block_ += code->neurons();
    }
  }
  if (sensors_.empty()) throw std::runtime_error("network: no input channel to code");

  hyp_offset_ = block_ * static_cast<int>(delay_steps_.size());
  n_aff_ = hyp_offset_;
  hypotheses_.clear();
  if (!hypotheses_signal_.empty()) {
    if (const Signal* h = bus.find(hypotheses_signal_)) {
      for (std::size_t c = 0; c < h->channels.size(); ++c) {
        hypotheses_.push_back({hypotheses_signal_, h->channels[c].name, static_cast<int>(c), 0,
                               PopulationCode(-1, 1, hyp_neurons_), n_aff_});
        n_aff_ += hyp_neurons_;
      }
    } else {
      ctx.log("no '" + hypotheses_signal_ + "' on the bus: no hypothesis neurons");
    }
  }

  const Signal& teacher = bus.get(teacher_signal_);
  joints_.clear();
  n_eff_ = 0;
  for (std::size_t c = 0; c < teacher.channels.size(); ++c) {
    joints_.push_back({teacher_signal_, teacher.channels[c].name, static_cast<int>(c), 0,
                       *code_for(teacher_signal_, teacher.channels[c], true), n_eff_});
    n_eff_ += joints_.back().code.neurons();
  }
  if (joints_.empty())
    throw std::runtime_error("network: '" + teacher_signal_ + "' has no channels");
}

void AssociativeNetwork::start(Context& ctx) {
  build_layout(ctx);
  stride_ = padded(n_eff_);
  w_learn_.assign(static_cast<std::size_t>(n_aff_) * stride_, 0);
  if (init_sd_ > 0) {
    std::normal_distribution<double> normal(0, init_sd_);
    for (std::size_t j = 0; j < static_cast<std::size_t>(n_aff_); ++j)
      for (int i = 0; i < n_eff_; ++i)
        w_learn_[j * stride_ + i] = static_cast<Weight>(normal(ctx.rng()));
  }
  if (!load_path_.empty()) load_weights(load_path_);
  w_committed_ = w_learn_;
  if (separate_prediction_) w_pred_ = w_learn_;
  deferred_rows_.clear();
  deferred_flag_.assign(n_aff_, 0);
  deferred_scale_.assign(n_aff_, 0);
  touched_attempt_.assign(n_aff_, 0);
  touched_sync_.assign(n_aff_, 0);
  rows_attempt_.clear();
  rows_sync_.clear();

  const int max_lag = *std::max_element(delay_steps_.begin(), delay_steps_.end());
  sparse_queue_ = DelayQueue<std::vector<Active>>(max_lag);
  dense_queue_ = DelayQueue<std::vector<Weight>>(max_lag);
  u_.assign(dense_ ? n_aff_ : 0, 0);
  e_.assign(stride_, 0);
  pred_.assign(stride_, 0);
  err_.assign(stride_, 0);
  command_.assign(joints_.size(), 0);
  recompute_means();

  Bus& bus = ctx.bus();
  const Signal& teacher = bus.get(teacher_signal_);
  bus.publish(prefix_ + ".command", {teacher.channels, command_});
  bus.publish(prefix_ + ".stop", {{{"stop", 0, 1, 0, ""}}, {0.0}});
  bus.publish(prefix_ + ".rmse",
              {{{"rmse", 0, 0, 0, teacher.channels.front().unit}}, {std::nan("")}});
  if (publish_activation_) {
    // Short channel names (jJnK: joint J, neuron K) stay in the strings' inline buffer:
    // the bus copies channel metadata on every set().
    Signal activation;
    for (std::size_t j = 0; j < joints_.size(); ++j)
      for (int k = 0; k < joints_[j].code.neurons(); ++k)
        activation.channels.push_back(
            {"j" + std::to_string(j) + "n" + std::to_string(k), 0, 1, 0, ""});
    activation.values.assign(n_eff_, 0.0);
    bus.publish(prefix_ + ".activation", std::move(activation));
  }

  const std::filesystem::path dir(ctx.output_dir());
  std::filesystem::create_directories(dir);
  rmse_csv_.open(dir / (file_prefix() + "prediction_rmse.csv"));
  rmse_csv_ << "phase,attempt,number,success,teacher_steps,learn_steps,learning,rmse\n";
  means_csv_.open(dir / (file_prefix() + "weight_means.csv"));
  means_csv_ << "time_s,learn_time_s,phase,attempt";
  for (double d : delays_s_) means_csv_ << ",delay_" << number(d);
  if (!hypotheses_.empty()) means_csv_ << ",hypotheses";
  means_csv_ << "\n";

  std::ostringstream msg;
  msg << (rule_ == Rule::PredictiveHebbian ? "predictive Hebbian" : "Hebbian")
      << " network: " << n_aff_ << " afferent neurons (" << sensors_.size() << " sensor channels x "
      << delay_steps_.size() << " delays + " << hypotheses_.size() << " hypotheses), " << n_eff_
      << " efferent neurons, " << (dense_ ? "dense" : "sparse") << " kernel";
  ctx.log(msg.str());
}

void AssociativeNetwork::begin_attempt(Context&) {
  sparse_queue_.reset();
  dense_queue_.reset();
  sq_error_sum_ = 0;
  teacher_steps_ = 0;
  learn_steps_attempt_ = 0;
}

void AssociativeNetwork::encode_afferent(Context& ctx) {
  const Bus& bus = ctx.bus();
  input_signals_.clear();
  for (const std::string& name : inputs_) input_signals_.push_back(&bus.get(name));
  auto value_of = [&](const Population& p) {
    const Signal& s = *input_signals_[p.input];
    if (static_cast<std::size_t>(p.channel_index) >= s.values.size())
      throw std::runtime_error("network: signal '" + p.signal + "' lost channel " + p.channel);
    return s.values[p.channel_index];
  };

  // Hypotheses (Eq. 4) only when the protocol gives them; otherwise silent (zero).
  const AttemptInfo& attempt = ctx.attempt();
  const Signal* hyp = nullptr;
  if (attempt.hypothesis && !hypotheses_.empty()) hyp = bus.find(hypotheses_signal_);
  const double phase = std::cos(2 * kPi * attempt.time_s / hyp_tau_);
  auto hyp_mu = [&](const Population& p) {
    const double lambda =
        p.channel_index < static_cast<int>(hyp->values.size()) ? hyp->values[p.channel_index] : 0.0;
    return lambda * phase;
  };

  if (dense_) {
    std::vector<Weight>& slot = dense_queue_.next_slot();
    slot.resize(block_);
    for (const Population& p : sensors_) p.code.encode_dense(value_of(p), slot.data() + p.offset);
    dense_queue_.push();
    for (std::size_t k = 0; k < delay_steps_.size(); ++k) {
      const std::vector<Weight>& code = dense_queue_.at(delay_steps_[k]);
      std::copy(code.begin(), code.end(), u_.begin() + k * block_);
    }
    for (const Population& p : hypotheses_) {
      if (hyp)
        p.code.encode_dense(hyp_mu(p), u_.data() + p.offset);
      else
        std::fill(u_.begin() + p.offset, u_.begin() + p.offset + p.code.neurons(), Weight(0));
    }
    return;
  }
  std::vector<Active>& slot = sparse_queue_.next_slot();
  slot.clear();
  for (const Population& p : sensors_) p.code.encode_sparse(value_of(p), cutoff_, p.offset, slot);
  sparse_queue_.push();
  // Sized first and filled by index: push_back of this small struct went through a
  // store-forwarding stall per element.
  std::size_t total = 0;
  for (int lag : delay_steps_) total += sparse_queue_.at(lag).size();
  active_.resize(total);
  Active* out = active_.data();
  for (std::size_t k = 0; k < delay_steps_.size(); ++k) {
    const std::int32_t shift = static_cast<std::int32_t>(k) * block_;
    for (const Active& a : sparse_queue_.at(delay_steps_[k])) {
      out->index = a.index + shift;
      out->value = a.value;
      ++out;
    }
  }
  if (hyp)
    for (const Population& p : hypotheses_)
      p.code.encode_sparse(hyp_mu(p), cutoff_, p.offset, active_);
}

// Eq. 2: e_pred_i = sum_j w_ij u_j, accumulated row by row (each efferent sum in the
// same order in both kernels, so the dense kernel differs only by the dropped terms).
void AssociativeNetwork::predict() {
  WeightBuffer& w = prediction_weights();
  std::fill(pred_.begin(), pred_.end(), Weight(0));
  if (dense_) {
    accumulate_dense(pred_.data(), w.data(), stride_, u_.data(), n_aff_);
    return;
  }
  if (deferred_rows_.empty()) {
    accumulate_rows(pred_.data(), w.data(), stride_, active_.data(), active_.size());
    return;
  }
  // Runs of active rows with and without a pending update, in the active order.
  for (std::size_t begin = 0; begin < active_.size();) {
    const bool pending = deferred_flag_[active_[begin].index];
    std::size_t end = begin + 1;
    while (end < active_.size() && deferred_flag_[active_[end].index] == pending) ++end;
    if (pending) {
      update_and_accumulate_rows(pred_.data(), w.data(), stride_, active_.data() + begin,
                                 end - begin, deferred_scale_.data(), deferred_err_.data());
      for (std::size_t a = begin; a < end; ++a) deferred_flag_[active_[a].index] = 0;
    } else {
      accumulate_rows(pred_.data(), w.data(), stride_, active_.data() + begin, end - begin);
    }
    begin = end;
  }
  flush_deferred();  // rows that were active at the last step but are not now
}

void AssociativeNetwork::flush_deferred() {
  for (int j : deferred_rows_) {
    if (!deferred_flag_[j]) continue;
    add_scaled(w_learn_.data() + static_cast<std::size_t>(j) * stride_, stride_, deferred_scale_[j],
               deferred_err_.data());
    deferred_flag_[j] = 0;
  }
  deferred_rows_.clear();
}

void AssociativeNetwork::decode() {
  double max_sum = 0;
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const Population& p = joints_[j];
    const Weight* a = pred_.data() + p.offset;
    const int n = p.code.neurons();
    const int peak = static_cast<int>(std::max_element(a, a + n) - a);
    max_sum += a[peak];
    double value = p.code.centre(peak);
    if (decoder_ == Decoder::Centroid) {
      double mass = 0, moment = 0;
      for (int k = std::max(0, peak - decoder_window_);
           k <= std::min(n - 1, peak + decoder_window_); ++k) {
        if (a[k] <= 0) continue;
        mass += a[k];
        moment += a[k] * p.code.centre(k);
      }
      if (mass > 0) value = moment / mass;
    } else if (decoder_ == Decoder::Gaussian && peak > 0 && peak < n - 1 && a[peak - 1] > 0 &&
               a[peak + 1] > 0) {
      // log of a Gaussian is a parabola: its vertex through three neighbouring neurons.
      const double l0 = std::log(static_cast<double>(a[peak - 1]));
      const double l1 = std::log(static_cast<double>(a[peak]));
      const double l2 = std::log(static_cast<double>(a[peak + 1]));
      const double curvature = l0 - 2 * l1 + l2;
      if (curvature < 0)
        value += std::clamp(0.5 * (l0 - l2) / curvature, -0.5, 0.5) * p.code.spacing();
    }
    command_[j] = value;
  }
  stop_ = max_sum / static_cast<double>(joints_.size()) < stop_threshold_ ? 1.0 : 0.0;
}

void AssociativeNetwork::touch(int row) {
  if (!touched_attempt_[row]) {
    touched_attempt_[row] = 1;
    rows_attempt_.push_back(row);
  }
  if (separate_prediction_ && !touched_sync_[row]) {
    touched_sync_[row] = 1;
    rows_sync_.push_back(row);
  }
}

// Eq. 3 (or the plain Hebbian rule) on the learning weights; e_pred is the prediction
// network's output of this step.
void AssociativeNetwork::learn(Context& ctx) {
  for (const Population& p : joints_)
    p.code.encode_dense(teacher_values_[p.channel_index], e_.data() + p.offset);
  double error_sum = 0;
  for (int i = 0; i < n_eff_; ++i) {
    err_[i] = rule_ == Rule::PredictiveHebbian ? e_[i] - pred_[i] : e_[i];
    error_sum += err_[i];
  }
  double norm2 = 0;
  if (dense_)
    for (Weight u : u_) norm2 += static_cast<double>(u) * u;
  else
    for (const Active& a : active_) norm2 += static_cast<double>(a.value) * a.value;
  if (norm2 <= 0) return;
  double eta = eta_;
  if (normalized_) eta /= norm2;
  if (rule_ == Rule::PredictiveHebbian && !normalized_ && eta_ * norm2 >= 2 && !warned_unstable_) {
    warned_unstable_ = true;
    ctx.log("warning: eta*|u|^2 = " + number(eta_ * norm2) +
            " >= 2: the learning rule diverges (lower eta or set normalized: true)");
  }
  const bool defer = !dense_ && !separate_prediction_;
  if (defer) deferred_err_ = err_;
  auto update_row = [&](int j, Weight u) {
    const Weight scale = static_cast<Weight>(eta * u);
    if (defer) {
      deferred_flag_[j] = 1;
      deferred_scale_[j] = scale;
      deferred_rows_.push_back(j);
    } else {
      add_scaled(w_learn_.data() + static_cast<std::size_t>(j) * stride_, stride_, scale,
                 err_.data());
    }
    touch(j);
    const std::size_t block = j < hyp_offset_ ? j / block_ : delay_steps_.size();
    block_sums_[block] += static_cast<double>(scale) * error_sum;
  };
  if (dense_) {
    for (int j = 0; j < n_aff_; ++j)
      if (u_[j] != 0) update_row(j, u_[j]);
  } else {
    for (const Active& a : active_) update_row(a.index, a.value);
  }
}

void AssociativeNetwork::sync_prediction() {
  steps_since_sync_ = 0;
  if (!separate_prediction_) return;
  const std::size_t n = stride_;
  for (int row : rows_sync_) {
    std::copy_n(w_learn_.begin() + row * n, n, w_pred_.begin() + row * n);
    touched_sync_[row] = 0;
  }
  rows_sync_.clear();
}

void AssociativeNetwork::step(Context& ctx) {
  const AttemptInfo& attempt = ctx.attempt();
  Bus& bus = ctx.bus();
  encode_afferent(ctx);
  predict();
  decode();

  const Signal* teacher = bus.find(teacher_signal_);
  const Signal* actor = bus.find(actor_signal_);
  const bool teacher_acts = teacher != nullptr && (!actor || actor->values[0] == signals::kTeacher);
  rmse_ = std::nan("");
  if (teacher_acts) {
    teacher_values_ = teacher->values;
    if (teacher_values_.size() != joints_.size())
      throw std::runtime_error("network: '" + teacher_signal_ + "' changed its channel count");
    double sq = 0;
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      const double d = command_[j] - teacher_values_[j];
      sq += d * d;
    }
    sq_error_sum_ += sq;
    ++teacher_steps_;
    rmse_ = std::sqrt(sq / static_cast<double>(joints_.size()));
  }
  if (attempt.learn && teacher_acts) {
    learn(ctx);
    ++learn_steps_attempt_;
    ++learn_steps_total_;
    if (++steps_since_sync_ >= sync_steps_) sync_prediction();
  }
  ++steps_total_;

  bus.set(prefix_ + ".command", command_);
  bus.set(prefix_ + ".stop", {stop_});
  bus.set(prefix_ + ".rmse", {rmse_});
  if (publish_activation_)
    bus.set(prefix_ + ".activation", std::vector<double>(pred_.begin(), pred_.begin() + n_eff_));
  log_means(ctx, false);
}

void AssociativeNetwork::end_attempt(bool success, Context& ctx) {
  flush_deferred();
  const AttemptInfo& attempt = ctx.attempt();
  const std::size_t n = stride_;
  const bool learned = !rows_attempt_.empty();
  for (int row : rows_attempt_) {
    auto learn_row = w_learn_.begin() + row * n;
    auto committed_row = w_committed_.begin() + row * n;
    if (success)
      std::copy_n(learn_row, n, committed_row);
    else
      std::copy_n(committed_row, n, learn_row);
    if (separate_prediction_) std::copy_n(learn_row, n, w_pred_.begin() + row * n);
    touched_attempt_[row] = 0;
    touched_sync_[row] = 0;
  }
  rows_attempt_.clear();
  rows_sync_.clear();
  steps_since_sync_ = 0;
  if (learned && success) ++attempts_committed_;
  if (!success) learn_steps_total_ -= learn_steps_attempt_;  // time of kept learning only
  recompute_means();

  const double rmse = teacher_steps_ > 0
                          ? std::sqrt(sq_error_sum_ / (teacher_steps_ * joints_.size()))
                          : std::nan("");
  rmse_csv_ << attempt.phase << "," << attempt.index << "," << attempt.number << ","
            << (success ? 1 : 0) << "," << teacher_steps_ << "," << learn_steps_attempt_ << ","
            << (learned ? (success ? "committed" : "dropped") : "none") << "," << number(rmse)
            << "\n";
  rmse_csv_.flush();
  ctx.annotate(prefix_ + "_rmse", number(rmse));
  log_means(ctx, true);
}

void AssociativeNetwork::end_phase(Context& ctx) {
  flush_deferred();
  if (!save_) return;
  const std::string phase = ctx.attempt().phase;
  const std::filesystem::path path = std::filesystem::path(ctx.output_dir()) /
                                     (file_prefix() + "weights_" + file_safe(phase) + ".npy");
  save_weights(path.string(), phase);
}

void AssociativeNetwork::draw_overlay(Overlay& overlay) const {
  constexpr double kFullScale = 10.0;  // deg/s at the end of the bar
  if (!std::isfinite(rmse_)) {
    overlay.gauges.push_back({"RMSE -", -1, {1, 1, 1, 1}});
    return;
  }
  const double fraction = std::clamp(rmse_ / kFullScale, 0.0, 1.0);
  const Rgba colour = fraction < 0.3   ? Rgba{60 / 255.f, 200 / 255.f, 80 / 255.f, 1}
                      : fraction < 0.6 ? Rgba{230 / 255.f, 200 / 255.f, 40 / 255.f, 1}
                                       : Rgba{230 / 255.f, 60 / 255.f, 60 / 255.f, 1};
  char text[48];
  std::snprintf(text, sizeof text, "RMSE %.2f deg/s", rmse_);
  overlay.gauges.push_back({text, fraction, colour});
}

void AssociativeNetwork::finish(Context&) {
  rmse_csv_.close();
  means_csv_.close();
}

void AssociativeNetwork::recompute_means() {
  block_sums_.assign(delay_steps_.size() + 1, 0.0);
  const std::size_t n = stride_;
  for (int j = 0; j < n_aff_; ++j) {
    double sum = 0;
    for (int i = 0; i < n_eff_; ++i) sum += w_learn_[j * n + i];
    block_sums_[j < hyp_offset_ ? j / block_ : delay_steps_.size()] += sum;
  }
}

// Mean weight per delay (paper Fig. 11-12) of the learning network, every log period of
// network time and at the end of every attempt.
void AssociativeNetwork::log_means(Context& ctx, bool force) {
  if (!force && steps_total_ % log_steps_ != 0) return;
  const AttemptInfo& attempt = ctx.attempt();
  means_csv_ << number(steps_total_ * dt_) << "," << number(learn_steps_total_ * dt_) << ","
             << attempt.phase << "," << attempt.index;
  const double per_delay = static_cast<double>(block_) * n_eff_;
  for (std::size_t k = 0; k < delay_steps_.size(); ++k)
    means_csv_ << "," << number(block_sums_[k] / per_delay);
  if (!hypotheses_.empty())
    means_csv_ << ","
               << number(block_sums_.back() / (static_cast<double>(n_aff_ - hyp_offset_) * n_eff_));
  means_csv_ << "\n";
  if (force) means_csv_.flush();
}

std::string AssociativeNetwork::sidecar_json(const std::string& phase) const {
  using nlohmann::json;
  json rows = json::array(), columns = json::array(), codes = json::array();
  for (std::size_t k = 0; k < delay_steps_.size(); ++k)
    for (const Population& p : sensors_)
      for (int n = 0; n < p.code.neurons(); ++n)
        rows.push_back({{"kind", "sensor"},
                        {"signal", p.signal},
                        {"channel", p.channel},
                        {"neuron", n},
                        {"centre", p.code.centre(n)},
                        {"delay_s", delays_s_[k]}});
  for (const Population& p : hypotheses_)
    for (int n = 0; n < p.code.neurons(); ++n)
      rows.push_back({{"kind", "hypothesis"},
                      {"signal", p.signal},
                      {"channel", p.channel},
                      {"neuron", n},
                      {"centre", p.code.centre(n)},
                      {"delay_s", 0.0}});
  for (const Population& p : joints_)
    for (int n = 0; n < p.code.neurons(); ++n)
      columns.push_back({{"joint", p.channel}, {"neuron", n}, {"centre", p.code.centre(n)}});
  for (const auto* group : {&sensors_, &hypotheses_, &joints_})
    for (const Population& p : *group)
      codes.push_back({{"signal", p.signal},
                       {"channel", p.channel},
                       {"min", p.code.min()},
                       {"max", p.code.max()},
                       {"neurons", p.code.neurons()},
                       {"sigma", p.code.sigma()}});
  json doc = {
      {"format", "hebbsim.network_weights/1"},
      {"rule", rule_ == Rule::PredictiveHebbian ? "predictive_hebbian" : "hebbian"},
      {"phase", phase},
      {"dtype", "float32"},
      {"shape", {n_aff_, n_eff_}},
      {"layout",
       "W[row = afferent neuron j, column = efferent neuron i]; "
       "e_pred[i] = sum_j W[j][i] * u[j]"},
      {"delays_s", delays_s_},
      {"rate_hz", 1.0 / dt_},
      {"attempts_committed", attempts_committed_},
      {"learn_time_s", learn_steps_total_ * dt_},
      {"codes", codes},
      {"rows", rows},
      {"columns", columns},
  };
  return doc.dump(1);
}

void AssociativeNetwork::save_weights(const std::string& path, const std::string& phase) const {
  std::vector<float> unpadded(static_cast<std::size_t>(n_aff_) * n_eff_);
  for (std::size_t j = 0; j < static_cast<std::size_t>(n_aff_); ++j)
    std::copy_n(w_committed_.begin() + j * stride_, n_eff_, unpadded.begin() + j * n_eff_);
  write_npy(path, n_aff_, n_eff_, unpadded.data());
  const std::string sidecar = std::filesystem::path(path).replace_extension(".json").string();
  std::ofstream out(sidecar);
  out << sidecar_json(phase) << "\n";
  if (!out) throw std::runtime_error("cannot write " + sidecar);
}

void AssociativeNetwork::load_weights(const std::string& path) {
  NpyMatrix m = read_npy(path);
  if (m.rows != static_cast<std::size_t>(n_aff_) || m.cols != static_cast<std::size_t>(n_eff_))
    throw std::runtime_error("load_weights: " + path + " is " + std::to_string(m.rows) + " x " +
                             std::to_string(m.cols) + ", the network is " + std::to_string(n_aff_) +
                             " x " + std::to_string(n_eff_) + " (afferent x efferent)");
  const std::string sidecar = std::filesystem::path(path).replace_extension(".json").string();
  if (std::filesystem::exists(sidecar)) {
    std::ifstream in(sidecar);
    const nlohmann::json theirs = nlohmann::json::parse(in);
    const nlohmann::json ours = nlohmann::json::parse(sidecar_json(""));
    for (const char* key : {"rows", "columns"}) {
      const auto& a = theirs.at(key);
      const auto& b = ours.at(key);
      for (std::size_t r = 0; r < a.size(); ++r)
        if (a[r] != b[r])
          throw std::runtime_error("load_weights: " + sidecar + ": " + key + "[" +
                                   std::to_string(r) + "] is " + a[r].dump() +
                                   ", this network has " + b[r].dump());
    }
  }
  for (std::size_t j = 0; j < m.rows; ++j)
    std::copy_n(m.data.begin() + j * m.cols, m.cols, w_learn_.begin() + j * stride_);
}

}  // namespace hebbsim::networks
