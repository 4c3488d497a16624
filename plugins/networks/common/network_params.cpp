// The network's parameter list and configure(): see network_params.hpp.
#include "network_params.hpp"

#include <algorithm>
#include <cmath>
#include <hebbsim/signals.hpp>
#include <limits>

#include "format.hpp"

namespace hebbsim::networks {

namespace {

// Steps of `dt` in `seconds`; fails (at `param`) unless it is a whole number of steps.
int whole_steps(const Params& params, const std::string& param, double seconds, double dt) {
  const double steps = seconds / dt;
  const double rounded = std::round(steps);
  if (seconds < 0 || std::abs(steps - rounded) > 1e-6 * std::max(1.0, rounded))
    params.fail(param, number(seconds) + " s is not a non-negative multiple of the step period " +
                           number(dt) + " s (rate " + number(1 / dt) + " Hz)");
  if (rounded > std::numeric_limits<int>::max())
    params.fail(
        param, number(seconds) + " s is more steps than an int holds at " + number(1 / dt) + " Hz");
  return static_cast<int>(rounded);
}

}  // namespace

// Long: one flat list of the parameters, each with its documentation (`hebbsim plugins`).
std::vector<ParamSpec> network_parameters(const LearningRule& rule) {
  return {
      {"inputs", ParamType::Strings, "[encoders, pixels]",
       "bus signals coded as afferent input (each channel one Gaussian population, Eq. 1, "
       "size and range from the channel metadata unless `codes` overrides them)"},
      {"codes", ParamType::Any, "{}",
       "overrides of population size/range: {SIGNAL: {neurons: N, min: A, max: B}} for every "
       "channel of SIGNAL, or {SIGNAL: {CHANNEL: {neurons, min, max}}} per channel; SIGNAL is "
       "an input or the teacher signal"},
      ParamSpec{
          "delays", ParamType::Doubles, "[0, 1.5, 3]",
          "delays (s) at which every sensor feeds the network; each a multiple of the step "
          "period 1/rate. Until a delay has elapsed in an attempt, the attempt's first sample "
          "is used"}
          .in(0, 600),
      {"teacher", ParamType::String, "teacher.command",
       "bus signal with the teacher's joint velocities: its channels (range, neurons) define "
       "the efferent populations (Table II) and the layout of <signals>.command"},
      {"hypotheses", ParamType::String, "task.hypotheses",
       "bus signal of 0/1 hypothesis labels (one population per channel, Eq. 4); '' or a "
       "signal absent at start: no hypothesis neurons"},
      ParamSpec{"hypothesis_neurons", ParamType::Int, "35", "neurons per hypothesis population"}.in(
          1, 10000),
      ParamSpec{
          "hypothesis_tau", ParamType::Double, "60",
          "period tau (s) of the hypothesis pattern mu = lambda*cos(2*pi*t/tau), t = time in the "
          "attempt"}
          .above(0),
      ParamSpec{"eta", ParamType::Double, rule.default_eta(), rule.eta_doc()}.at_least(0),
      {"normalized", ParamType::Bool, "false",
       "divide eta by |u|^2 at every step (normalised LMS: stable for 0 < eta < 2 whatever "
       "the input size)"},
      ParamSpec{
          "sync_period", ParamType::Double, "0",
          "seconds of learning between copies of the learning weights to the prediction network "
          "(a multiple of the step period); 0 = every step (exact LMS). The copy also happens "
          "at the end of every attempt"}
          .in(0, 1e5),
      ParamSpec{"learn_period", ParamType::Double, "0",
                "seconds between learning steps while the teacher acts (a multiple of the step "
                "period); 0 = every step. The prediction still runs every step: the paper "
                "learned at 10-15 Hz and predicted at 30-35 Hz"}
          .in(0, 1e5),
      {"clamp_codes", ParamType::Bool, "false",
       "code a value outside its population's range as the nearest end of the range (an "
       "empty pixel counter activates its lowest neuron); false: such a value fades into "
       "silence, as far outside as it lies"},
      {"decoder", ParamType::String, "wta",
       "command from the efferent activations per joint: wta = centre of the most active "
       "neuron (paper); centroid = centre of mass of the positive activations within "
       "decoder_window neurons of the peak; gaussian = peak of the Gaussian through the peak "
       "and its two neighbours (exact for a clean code; wta where it does not apply)"},
      ParamSpec{"decoder_window", ParamType::Int, "2",
                "half-width (neurons) of the centroid decoder"}
          .in(0, 1000),
      {"stop_threshold", ParamType::Double, "0.1",
       "<signals>.stop is 1 when the mean over joints of the per-joint maximum efferent "
       "activation is below this"},
      ParamSpec{
          "cutoff", ParamType::Double, "1e-6",
          "afferent activations below this are dropped (the sparse code); 0 keeps every neuron "
          "(exact, slower)"}
          .at_least(0)
          .below(1),
      {"kernel", ParamType::String, "sparse",
       "sparse (active neurons only) or dense (reference: every afferent neuron, no cutoff)"},
      {"load_weights", ParamType::Path, "''",
       "a weights .npy (float32, afferent x efferent) to start from; its .json sidecar, if "
       "present, must describe the same layout"},
      ParamSpec{
          "init_sd", ParamType::Double, "0",
          "standard deviation of Gaussian initial weights (0: all zero), drawn from the plugin's "
          "seeded stream"}
          .at_least(0),
      {"save_weights", ParamType::Bool, "true",
       "write weights_<phase>.npy and .json to the output directory at the end of each phase"},
      ParamSpec{
          "log_period", ParamType::Double, "1",
          "seconds between rows of weight_means.csv (a multiple of the step period; 0 = every "
          "step); a row is also written at the end of every attempt"}
          .in(0, 1e5),
      {"figure_joint", ParamType::String, "elbow",
       "the report's weight figures (Fig. 9-10): from each channel of the first input to this "
       "joint's velocity, at the shortest and the longest delay"},
      {"pixel_figure_joint", ParamType::String, "shoulder_roll",
       "Fig. 15 of the report: from the two red pixel counters (an input's channels named red*) "
       "with the strongest weights to this joint's velocity"},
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

NetworkParams read_network_params(const Params& params, Context& ctx) {
  NetworkParams p;
  p.dt = 1.0 / ctx.rate_hz();
  p.inputs = params.get_strings("inputs");
  p.codes = params.node("codes");
  if (!p.codes.is_null() && !p.codes.is_map()) params.fail("codes", "must be a map of signals");
  p.teacher_signal = params.get_string("teacher");
  p.hypotheses_signal = params.get_string("hypotheses");
  p.prefix = params.get_string("signals");
  p.load_path = params.get_path("load_weights");
  p.delays_s = params.get_doubles("delays");
  if (p.delays_s.empty()) params.fail("delays", "needs at least one delay");
  for (double d : p.delays_s) p.delay_steps.push_back(whole_steps(params, "delays", d, p.dt));
  p.eta = params.get_double("eta");
  p.normalized = params.get_bool("normalized");
  p.clamp_codes = params.get_bool("clamp_codes");
  if (p.normalized && p.eta >= 2) params.fail("eta", "normalised LMS needs 0 <= eta < 2");
  p.sync_steps =
      std::max(1, whole_steps(params, "sync_period", params.get_double("sync_period"), p.dt));
  p.learn_steps =
      std::max(1, whole_steps(params, "learn_period", params.get_double("learn_period"), p.dt));
  const std::string decoder = params.get_string("decoder");
  if (decoder == "wta")
    p.decoder = DecoderKind::WinnerTakeAll;
  else if (decoder == "centroid")
    p.decoder = DecoderKind::Centroid;
  else if (decoder == "gaussian")
    p.decoder = DecoderKind::Gaussian;
  else
    params.fail("decoder", "'" + decoder + "' is not one of wta, centroid, gaussian");
  p.decoder_window = static_cast<int>(params.get_int("decoder_window"));
  p.stop_threshold = params.get_double("stop_threshold");
  p.cutoff = params.get_double("cutoff");
  const std::string kernel = params.get_string("kernel");
  if (kernel != "sparse" && kernel != "dense")
    params.fail("kernel", "'" + kernel + "' is not one of sparse, dense");
  p.dense = kernel == "dense";
  p.hyp_neurons = static_cast<int>(params.get_int("hypothesis_neurons"));
  p.hyp_tau = params.get_double("hypothesis_tau");
  p.init_sd = params.get_double("init_sd");
  p.save = params.get_bool("save_weights");
  p.publish_activation = params.get_bool("publish_activation");
  p.figure_joint = params.get_string("figure_joint");
  p.pixel_figure_joint = params.get_string("pixel_figure_joint");
  p.log_steps =
      std::max(1, whole_steps(params, "log_period", params.get_double("log_period"), p.dt));
  p.actor_signal = params.get_string("actor");

  for (std::size_t i = 0; i < p.inputs.size(); ++i)
    ctx.reads(p.inputs[i], params.given("inputs") ? params.node("inputs").items()[i].where()
                                                  : params.where("inputs"));
  ctx.reads(p.teacher_signal, params.where("teacher"));
  if (!p.hypotheses_signal.empty())
    ctx.reads(p.hypotheses_signal, params.where("hypotheses"), Need::Optional);
  ctx.reads(p.actor_signal, params.where("actor"), Need::Optional);
  for (const char* output : {".command", ".stop", ".rmse"})
    ctx.publishes(p.prefix + output, params.where("signals"));
  if (p.publish_activation) ctx.publishes(p.prefix + ".activation", params.where("signals"));
  return p;
}

}  // namespace hebbsim::networks
