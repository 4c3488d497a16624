// The network plugin's glue: see associative_network.hpp.
#include "associative_network.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <hebbsim/signals.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

#include "format.hpp"

namespace hebbsim::networks {

namespace {
constexpr const char* kDiverged =
    ": the learning rule diverged (lower eta, or set normalized: true)";
}  // namespace

void AssociativeNetwork::configure(const Params& params, Context& ctx) {
  params_ = read_network_params(params, ctx);
  // Read now: a file that is not weights is refused before any output is touched (its
  // layout is checked in start, once every sensor's channels are known).
  if (!params_.load_path.empty()) loaded_ = read_npy(params_.load_path);
}

void AssociativeNetwork::start(Context& ctx) {
  layout_ = NetworkLayout(params_, ctx);
  weights_ = WeightStore(layout_.n_aff, layout_.n_eff, layout_.block, layout_.delays,
                         params_.sync_steps, !params_.dense);
  if (params_.init_sd > 0) {
    std::normal_distribution<double> normal(0, params_.init_sd);
    for (int j = 0; j < layout_.n_aff; ++j) {
      Weight* row = weights_.learning_row(j);
      for (int i = 0; i < layout_.n_eff; ++i) row[i] = static_cast<Weight>(normal(ctx.rng()));
    }
  }
  files_ = WeightFiles(params_, layout_, rule_->name());
  if (!params_.load_path.empty()) files_.load(loaded_, params_.load_path, weights_);
  loaded_ = {};
  weights_.start();
  input_ = AfferentInput(params_, layout_);
  decoder_ = Decoder(params_, layout_);
  const int stride = weights_.stride();
  e_.assign(stride, 0);
  pred_.assign(stride, 0);
  err_.assign(stride, 0);
  command_.assign(layout_.joints.size(), 0);
  publish_signals(ctx);
  log_.open(ctx.output_dir(), params_, layout_);

  std::ostringstream msg;
  msg << rule_->title() << " network: " << layout_.n_aff << " afferent neurons ("
      << layout_.sensors.size() << " sensor channels x " << layout_.delays << " delays + "
      << layout_.hypotheses.size() << " hypotheses), " << layout_.n_eff << " efferent neurons, "
      << (params_.dense ? "dense" : "sparse") << " kernel";
  ctx.log(msg.str());
}

void AssociativeNetwork::publish_signals(Context& ctx) {
  Bus& bus = ctx.bus();
  const std::string& prefix = params_.prefix;
  const Signal& teacher = bus.get(params_.teacher_signal);
  bus.publish(prefix + ".command", {teacher.channels, command_});
  bus.publish(prefix + ".stop", {{{"stop", 0, 1, 0, ""}}, {0.0}});
  bus.publish(prefix + ".rmse",
              {{{"rmse", 0, 0, 0, teacher.channels.front().unit}}, {std::nan("")}});
  if (!params_.publish_activation) return;
  // Short channel names (jJnK: joint J, neuron K) stay in the strings' inline buffer:
  // the bus copies channel metadata on every set().
  Signal activation;
  for (std::size_t j = 0; j < layout_.joints.size(); ++j)
    for (int k = 0; k < layout_.joints[j].code.neurons(); ++k)
      activation.channels.push_back(
          {"j" + std::to_string(j) + "n" + std::to_string(k), 0, 1, 0, ""});
  activation.values.assign(layout_.n_eff, 0.0);
  bus.publish(prefix + ".activation", std::move(activation));
}

void AssociativeNetwork::begin_attempt(Context&) {
  input_.reset();
  sq_error_sum_ = 0;
  teacher_steps_ = 0;
  learn_steps_attempt_ = 0;
  steps_attempt_ = 0;
}

// The learning rule on the learning weights; e_pred is the prediction network's output of
// this step.
void AssociativeNetwork::learn(Context& ctx) {
  for (const Population& p : layout_.joints)
    p.code.encode_dense(teacher_values_[p.channel_index], e_.data() + p.offset);
  rule_->error_term(e_.data(), pred_.data(), err_.data(), layout_.n_eff);
  const double norm2 = input_.norm2();
  if (norm2 <= 0) return;
  const double eta0 = params_.eta;
  double eta = eta0;
  if (params_.normalized) eta /= norm2;
  if (rule_->is_lms() && !params_.normalized && eta0 * norm2 >= 2 && !warned_unstable_) {
    warned_unstable_ = true;
    ctx.log("warning: eta*|u|^2 = " + number(eta0 * norm2) +
            " >= 2: the learning rule diverges (lower eta or set normalized: true)");
  }
  if (params_.dense)
    weights_.learn(input_.dense(), eta, err_);
  else
    weights_.learn(input_.active(), eta, err_);
}

void AssociativeNetwork::step(Context& ctx) {
  const AttemptInfo& attempt = ctx.attempt();
  Bus& bus = ctx.bus();
  input_.encode(bus, attempt);
  if (params_.dense)
    weights_.predict(pred_, input_.dense());
  else
    weights_.predict(pred_, input_.active());
  // A diverged rule gives NaN or inf predictions, which every decoder would turn into
  // some finite command: stop here instead of acting on them.
  for (int i = 0; i < layout_.n_eff; ++i)
    if (!std::isfinite(pred_[i]))
      throw std::runtime_error("the prediction of efferent neuron " + std::to_string(i) + " is " +
                               number(pred_[i]) + kDiverged);
  stop_ = decoder_.decode(pred_.data(), command_);

  const Signal* teacher = bus.find(params_.teacher_signal);
  const Signal* actor = bus.find(params_.actor_signal);
  const bool teacher_acts = teacher != nullptr && (!actor || actor->values[0] == signals::kTeacher);
  rmse_ = std::nan("");
  const std::size_t joints = layout_.joints.size();
  if (teacher_acts) {
    teacher_values_ = teacher->values;
    if (teacher_values_.size() != joints)
      throw std::runtime_error("network: '" + params_.teacher_signal +
                               "' changed its channel count");
    double sq = 0;
    for (std::size_t j = 0; j < joints; ++j) {
      const double d = command_[j] - teacher_values_[j];
      sq += d * d;
    }
    sq_error_sum_ += sq;
    ++teacher_steps_;
    rmse_ = std::sqrt(sq / static_cast<double>(joints));
  }
  if (attempt.learn && teacher_acts && steps_attempt_ % params_.learn_steps == 0) {
    learn(ctx);
    ++learn_steps_attempt_;
    ++learn_steps_total_;
    weights_.end_learning_step();
  }
  ++steps_total_;
  ++steps_attempt_;

  const std::string& prefix = params_.prefix;
  bus.set(prefix + ".command", command_);
  bus.set(prefix + ".stop", {stop_});
  bus.set(prefix + ".rmse", {rmse_});
  if (params_.publish_activation)
    bus.set(prefix + ".activation",
            std::vector<double>(pred_.begin(), pred_.begin() + layout_.n_eff));
  log_means(ctx, false);
}

void AssociativeNetwork::end_attempt(bool success, Context& ctx) {
  const AttemptInfo& attempt = ctx.attempt();
  const bool learned = weights_.end_attempt(success);
  for (const Weight w : weights_.committed())
    if (!std::isfinite(w))
      throw std::runtime_error(std::string("a weight is not finite") + kDiverged);
  if (learned && success) ++attempts_committed_;
  if (!success) learn_steps_total_ -= learn_steps_attempt_;  // time of kept learning only
  const double rmse = teacher_steps_ > 0
                          ? std::sqrt(sq_error_sum_ / (teacher_steps_ * layout_.joints.size()))
                          : std::nan("");
  log_.attempt_row(attempt, success, teacher_steps_, learn_steps_attempt_,
                   learned ? (success ? "committed" : "dropped") : "none", rmse);
  ctx.annotate(params_.prefix + "_rmse", number(rmse));
  log_means(ctx, true);
}

// Mean weight per delay of the learning network, every log period of network time and at
// the end of every attempt.
void AssociativeNetwork::log_means(Context& ctx, bool force) {
  if (!force && steps_total_ % params_.log_steps != 0) return;
  log_.means_row(steps_total_ * params_.dt, learn_seconds(), ctx.attempt(), weights_.block_sums(),
                 force);
}

void AssociativeNetwork::end_phase(Context& ctx) {
  weights_.flush();
  // The report's weight figures: the weights as the first phase that learned left them.
  if (learn_steps_total_ > 0 && !drawn_weights_) {
    drawn_weights_ = true;
    for (const Figure& f :
         weight_figures(layout_, params_, weights_.committed(), weights_.stride()))
      ctx.add_figure(f);
  }
  if (!params_.save) return;
  const std::string phase = ctx.attempt().phase;
  const std::filesystem::path path =
      std::filesystem::path(ctx.output_dir()) /
      (params_.file_prefix() + "weights_" + file_safe(phase) + ".npy");
  files_.save(path.string(), weights_, phase, attempts_committed_, learn_seconds());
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

void AssociativeNetwork::finish(Context& ctx) {
  log_.close();
  ctx.add_figure(mean_weight_figure(params_, log_.means()));
  ReportTable t;
  t.name = params_.file_prefix() + "network_rmse";
  t.caption =
      "The network's prediction per phase: attempts, attempts whose learning was "
      "kept, and the RMSE of its command against the teacher's while the teacher acted";
  t.header = {"phase", "attempts", "learning kept", "mean RMSE (deg/s)"};
  for (const NetworkLog::PhaseRows& p : log_.phases()) {
    double sum = 0;
    for (double r : p.rmse) sum += r;
    char mean[32];
    std::snprintf(mean, sizeof mean, "%.2f", p.rmse.empty() ? NAN : sum / p.rmse.size());
    t.rows.push_back({p.phase, std::to_string(p.attempts), std::to_string(p.committed),
                      p.rmse.empty() ? "-" : mean});
  }
  ctx.add_table(t);
}

}  // namespace hebbsim::networks
