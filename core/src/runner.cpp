#include "runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <hebbsim/signals.hpp>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/bench.hpp"
#include "interrupt.hpp"
#include "profile/profiled_world.hpp"
#include "render/video.hpp"
#include "report/contribution.hpp"
#include "run_logs.hpp"
#include "stats.hpp"

namespace hebbsim {

struct Session::Impl : Scheduler::Host {
  const ExperimentSpec& spec;
  RunOptions options;
  std::unique_ptr<SimWorld> world;
  std::unique_ptr<Scheduler> scheduler;
  TrajectoryLog* trajectories = nullptr;  // while run() writes them
  double start_wall = seconds_now();
  Profile* profile = nullptr;  // parts: see set_up_profile()
  std::unique_ptr<ProfiledWorld> profiled_world{};
  int logging_part = -1, video_part = -1, scheduler_part = -1;
  // Step by step (Session::advance): the attempt under way, if any, and where it paused.
  const PhaseSpec* under_way = nullptr;
  bool at_networks = false;  // paused before the networks of a control tick
  int attempts_begun = 0;    // over the run, by Session::begin_attempt
  Scheduler::Outcome ended{};

  Impl(const ExperimentSpec& s, RunOptions o)
      : spec(s), options(std::move(o)), profile(options.profile) {}
  void set_up_profile();
  // Every control a person sends (RunOptions::controls) is read by some plugin.
  void check_controls() const {
    for (const std::string& c : options.controls) {
      bool read = false;
      for (const PluginWiring& w : scheduler->wiring())
        for (const auto& port : w.reads) read = read || port.signal == c;
      if (read) continue;
      Location where = spec.config.where();
      for (const PluginInstance& p : spec.plugins)
        if (p.type.kind == Kind::Arbiter) where = p.where;
      throw ConfigError(where, "the person's '" + c +
                                   "' (hand over, take back) reaches no plugin: the arbiter must "
                                   "read it (a rule such as share_control)");
    }
  }
  bool control(const char* signal) const {
    const Signal* s = scheduler->bus().find(signal);
    return s && !s->values.empty() && s->values[0] > 0.5;
  }
  long long period(double hz) const { return std::llround(spec.physics_hz / hz); }

  // ---- Scheduler::Host ----
  void log(const ScheduledPlugin& plugin, const std::string& message) override {
    if (options.progress) std::cerr << "  " << plugin.name << ": " << message << "\n";
  }
  void save_image(const ScheduledPlugin&, const std::string& file, const Image& image,
                  const Overlay& overlay, int scale) override {
    write_image((std::filesystem::path(options.out_dir) / file).string(),
                draw_overlay_boxes(image, overlay, "", scale));
  }
  void add_figure(const ScheduledPlugin&, const Figure& figure) override {
    save_contribution(options.out_dir, figure);
  }
  void add_table(const ScheduledPlugin&, const ReportTable& table) override {
    save_contribution(options.out_dir, table);
  }
  void before_networks() override {
    if (options.observers.empty() || scheduler->ticks() % period(spec.control_hz) != 0) return;
    const Overlay none;
    TickView view{scheduler->attempt(), scheduler->bus(), world.get(), none};
    for (RunObserver* o : options.observers) o->on_network_inputs(view);
  }
  void after_tick() override {
    const long long tick = scheduler->ticks();
    if (!options.observers.empty() && tick % period(spec.control_hz) == 0) {
      scheduler->sync_world();
      ProfileScope scope(profile, video_part);
      const Overlay now = scheduler->overlay();
      TickView view{scheduler->attempt(), scheduler->bus(), world.get(), now};
      for (RunObserver* o : options.observers) o->on_control_tick(view);
    }
    if (trajectories && tick % period(spec.record_hz) == 0) {
      scheduler->sync_world();
      ProfileScope scope(profile, logging_part);
      trajectories->write(scheduler->attempt(), control(signals::kActor), *world);
    }
  }
  // The user's stop (Esc in the teach window) or a signal (interrupt.hpp).
  bool stop_requested() override { return (options.stop && options.stop->load()) || interrupted(); }
  void check_replayable(const PhaseSpec& phase, const std::vector<ReplayDemo>& demos) const;
};

// A recorded phase replays only onto a bus it fits: every signal recorded has the channels
// the experiment's has, and every signal a network reads was recorded.
void Session::Impl::check_replayable(const PhaseSpec& phase,
                                     const std::vector<ReplayDemo>& demos) const {
  for (size_t i = 0; i < demos.size(); ++i) {
    const ReplayDemo& d = demos[i];
    for (const auto& [name, rows] : d.signals) {
      const Signal* s = scheduler->bus().find(name);
      if (s && !rows.empty() && rows[0].size() != s->channels.size())
        throw ConfigError(phase.where,
                          fmt::format("demonstration {} of phase '{}' holds signal '{}' with {} "
                                      "channels, this experiment's has {}",
                                      i, phase.name, name, rows[0].size(), s->channels.size()));
    }
    for (const PluginWiring& w : scheduler->wiring()) {
      if (w.instance->kind != Kind::Network) continue;
      for (const PluginWiring::Port& port : w.reads) {
        const bool recorded = std::any_of(d.signals.begin(), d.signals.end(), [&](const auto& sig) {
          return sig.first == port.signal;
        });
        if (!recorded && scheduler->bus().find(port.signal))
          throw ConfigError(port.where,
                            fmt::format("network '{}' reads '{}', which demonstration {} of phase "
                                        "'{}' did not record",
                                        w.instance->name, port.signal, i, phase.name));
      }
    }
  }
}

// The parts of a profiled run: the scheduler's own (physics, bus, logging, video), one per
// plugin instance (a network's learning steps apart from its predicting ones), and the
// world's queries and renders through the plugins' view of it.
void Session::Impl::set_up_profile() {
  if (!profile) return;
  scheduler_part = profile->part("scheduler");
  Scheduler::Parts parts;
  parts.physics = profile->part("physics");
  parts.bus = profile->part("bus");
  logging_part = profile->part("logging");
  video_part = profile->part("video");
  for (const ScheduledPlugin& p : scheduler->plugins()) {
    const bool network = p.kind == Kind::Network;
    parts.step.push_back(profile->part("plugin " + p.name + (network ? " predict" : "")));
    parts.learn.push_back(network ? profile->part("plugin " + p.name + " learn")
                                  : parts.step.back());
  }
  if (world) profiled_world = std::make_unique<ProfiledWorld>(*world, *profile);
  scheduler->set_meter(profile, std::move(parts), profiled_world.get());
}

Session::Session(const ExperimentSpec& spec, RunOptions options)
    : impl_(std::make_unique<Impl>(spec, std::move(options))) {
  Impl& im = *impl_;
  if (!spec.scene.empty()) im.world = make_world(spec.scene);
  if (im.world && im.options.blank_images) im.world->blank_images();
  std::vector<ScheduledPlugin> plugins;
  for (const PluginInstance& p : spec.plugins) {
    ScheduledPlugin s{p.name,   p.type.name, p.type.kind,    nullptr,
                      p.params, p.rate_hz,   p.period_ticks, p.where};
    try {
      s.object = p.type.create();
    } catch (const PluginError& e) {
      throw ConfigError(p.where, e.what());
    }
    plugins.push_back(std::move(s));
  }
  im.scheduler = std::make_unique<Scheduler>(
      Scheduler::Settings{spec.seed, spec.physics_hz, spec.control_hz, im.options.out_dir},
      im.world.get(), std::move(plugins), spec.phases, im);
  im.set_up_profile();
  im.scheduler->configure();
  im.check_controls();
  if (im.options.prepare_output) im.options.prepare_output();
  im.scheduler->start();
}

Session::~Session() = default;

SimWorld* Session::world() { return impl_->world.get(); }
const Bus& Session::bus() const { return impl_->scheduler->bus(); }
const std::vector<PluginWiring>& Session::wiring() const { return impl_->scheduler->wiring(); }

// summary.json (each phase's count, with its Wilson interval) and timing.json; sets the wall
// time.
static void write_summary(const ExperimentSpec& spec, const std::string& out_dir, double start_wall,
                          RunResult& result) {
  nlohmann::ordered_json summary;
  summary["experiment"] = spec.name;
  summary["seed"] = spec.seed;
  summary["phases"] = nlohmann::ordered_json::array();
  for (const PhaseResult& p : result.phases) {
    auto [lo, hi] = wilson_interval(p.successes, p.attempts);
    summary["phases"].push_back(
        {{"name", p.name},
         {"attempts", p.attempts},
         {"successes", p.successes},
         {"success_rate", p.attempts ? double(p.successes) / p.attempts : 0.0},
         {"wilson95", {lo, hi}}});
  }
  summary["simulated_s"] = result.simulated_s;
  if (!result.stopped_early.empty()) summary["stopped_early"] = result.stopped_early;
  result.wall_s = seconds_now() - start_wall;
  // Wall-clock figures vary run to run: they go to timing.json, so that every other output
  // of a run is byte-identical for the same seed.
  nlohmann::ordered_json timing{
      {"wall_s", result.wall_s},
      {"simulated_s", result.simulated_s},
      {"real_time_factor", result.wall_s > 0 ? result.simulated_s / result.wall_s : 0.0}};
  write_file_atomically(out_dir + "/timing.json", timing.dump(2) + "\n");
  write_file_atomically(out_dir + "/summary.json", summary.dump(2) + "\n");
}

RunResult Session::run() {
  Impl& im = *impl_;
  const ExperimentSpec& spec = im.spec;
  const RunOptions& options = im.options;
  Scheduler& run = *im.scheduler;
  ProfileScope run_scope(im.profile, im.scheduler_part);

  AttemptLog attempts(options.out_dir + "/attempts.csv");
  std::unique_ptr<TrajectoryLog> trajectories;
  if (im.world)
    trajectories =
        std::make_unique<TrajectoryLog>(options.out_dir + "/trajectories.csv", *im.world);
  im.trajectories = trajectories.get();

  RunResult result;
  int number = 0;
  for (size_t pi = 0; pi < spec.phases.size() && !im.stop_requested(); ++pi) {
    const PhaseSpec& phase = spec.phases[pi];
    const std::vector<ReplayDemo>* demos =
        phase.learn && options.replay ? options.replay->demos(phase.name) : nullptr;
    // The dataset holds this phase whole (check_demos_for); its signals fit the bus.
    if (demos) im.check_replayable(phase, *demos);
    PhaseResult pr{phase.name, 0, 0};
    for (int i = 0; i < phase.attempts; ++i) {
      run.begin_attempt(phase, static_cast<int>(pi), i, number++);
      Scheduler::Outcome out;
      if (demos) {
        const ReplayDemo& d = (*demos)[i];
        out = run.replay(d.times, d.signals, d.success, d.reason,
                         {0, d.robot_from_s, d.stopped_at_s});
      } else {
        out = run.simulate(phase);
      }
      const bool cut_short = run.reason() == Scheduler::kEndedByUser;
      run.end_attempt();
      if (cut_short) {  // not an outcome: neither counted nor logged (a network dropped it)
        result.stopped_early =
            interrupted() ? fmt::format("interrupted by {} in attempt {}",
                                        signal_name(interrupt_signal()), run.attempt().number)
                          : fmt::format("ended by the user in attempt {}", run.attempt().number);
        break;
      }
      {
        ProfileScope scope(im.profile, im.logging_part);
        attempts.write(run.attempt(), run.success(), run.reason(), out.duration_s, out.robot_from_s,
                       out.stopped_at_s, run.annotations());
        if (trajectories) trajectories->flush();
      }
      if (!options.observers.empty()) {
        ProfileScope scope(im.profile, im.video_part);
        const Overlay overlay = run.overlay();
        AttemptResult ar{run.attempt(),    run.success(),    run.reason(), out.duration_s,
                         out.robot_from_s, out.stopped_at_s, overlay};
        for (RunObserver* o : options.observers) o->on_attempt_end(ar, im.world.get());
      }
      result.simulated_s += demos ? 0.0 : out.duration_s;
      ++pr.attempts;
      pr.successes += run.success() ? 1 : 0;
      if (options.progress)
        std::cerr << fmt::format("[{} {}/{}] {} ({}, {:.1f} s)  {}/{} so far\n", phase.name, i + 1,
                                 phase.attempts, run.success() ? "success" : "failure",
                                 run.reason(), out.duration_s, pr.successes, pr.attempts);
    }
    run.end_phase();
    result.phases.push_back(pr);
  }
  run.finish();
  im.trajectories = nullptr;

  write_summary(spec, options.out_dir, im.start_wall, result);
  return result;
}

void Session::begin_attempt(int phase, int index, std::optional<double> takeover_s) {
  Impl& im = *impl_;
  Scheduler& run = *im.scheduler;
  const auto& phases = im.spec.phases;
  if (phase < 0 || phase >= static_cast<int>(phases.size()) || index < 0 ||
      index >= phases[phase].attempts)
    throw std::out_of_range(fmt::format("no attempt {} of phase {}", index, phase));
  int number = index;
  for (int p = 0; p < phase; ++p) number += phases[p].attempts;
  if (number < im.attempts_begun)
    throw std::logic_error(fmt::format("attempt {} of the run has begun already", number));
  if (im.under_way) {  // given up: a failure no one counts
    run.decide(false, "given up");
    run.end_attempt();
    im.under_way = nullptr;
  }
  // The attempts before it begin, nothing stepped, as in preview(): a plugin's choices that
  // carry over (a balanced order of targets) are those of a run.
  for (int p = 0, n = 0; n < number; ++p)
    for (int i = 0; i < phases[p].attempts && n < number; ++i, ++n)
      if (n >= im.attempts_begun) run.begin_attempt(phases[p], p, i, n);
  run.begin_attempt(phases[phase], phase, index, number, takeover_s);
  im.attempts_begun = number + 1;
  im.under_way = &phases[phase];
  im.at_networks = false;
}

bool Session::advance() {
  Impl& im = *impl_;
  Scheduler& run = *im.scheduler;
  if (!im.under_way) throw std::logic_error("no attempt under way (begin_attempt)");
  if (im.at_networks) {
    im.at_networks = false;
    run.tick_from_networks(*im.under_way);
  }
  while (!run.ended()) {
    if (run.tick_to_networks()) {  // also when the attempt has just ended: its last inputs
      im.at_networks = true;
      return true;
    }
    run.tick_from_networks(*im.under_way);
  }
  run.sync_world();
  im.ended = run.outcome();
  run.end_attempt();
  im.under_way = nullptr;
  return false;
}

AttemptEnd Session::attempt_end() const {
  const Scheduler& run = *impl_->scheduler;
  const Scheduler::Outcome& o = impl_->ended;
  return {run.success(),  run.reason(),   o.duration_s,
          o.robot_from_s, o.stopped_at_s, run.annotations()};
}

const AttemptInfo& Session::attempt() const { return impl_->scheduler->attempt(); }
bool Session::attempt_ending() const { return impl_->scheduler->ended(); }

void Session::preview(int number) {
  if (impl_->spec.phases.empty()) return;
  for (int i = 0; i <= number; ++i) impl_->scheduler->begin_attempt(impl_->spec.phases[0], 0, i, i);
}

}  // namespace hebbsim
