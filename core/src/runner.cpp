#include "runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <hebbsim/signals.hpp>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/bench.hpp"
#include "interrupt.hpp"
#include "plugin_context.hpp"
#include "profile/profiled_world.hpp"
#include "run_logs.hpp"
#include "stats.hpp"

namespace hebbsim {

namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t plugin_seed(std::uint64_t master, const std::string& instance, int attempt) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the name
  for (unsigned char c : instance) h = (h ^ c) * 1099511628211ull;
  const std::uint64_t stream = splitmix64(master ^ h);
  return attempt < 0 ? stream
                     : splitmix64(stream ^ splitmix64(static_cast<std::uint64_t>(attempt)));
}

namespace {

// A signal the protocol publishes for the phase's active task (task.goal, ...): a copy of
// the contributing task's own signal.
struct SharedSignal {
  std::string name;
  std::vector<std::pair<std::string, std::string>> contributors;  // task instance, own signal
  std::vector<double> idle;  // the first contributor's start values: no task active
};

}  // namespace

struct Session::Impl {
  const ExperimentSpec& spec;
  RunOptions options;
  RunState st;
  std::unique_ptr<SimWorld> world;
  std::vector<PluginWiring> wiring;
  std::vector<Live> live;
  std::vector<SharedSignal> shared;
  double start_wall = seconds_now();
  Profile* profile = options.profile;  // parts: see set_up_profile()
  std::unique_ptr<ProfiledWorld> profiled_world{};
  int physics_part = -1, bus_part = -1, logging_part = -1, video_part = -1, scheduler_part = -1;

  void set_up_profile();
  void check_wiring() const;
  void check_variants() const;
  void check_published() const;
  void publish_shared(bool declare);
  void begin_attempt(const PhaseSpec& phase, int phase_index, int index, int number,
                     std::optional<double> takeover_s = std::nullopt);
  void end_attempt();
  // How an attempt went, beyond its verdict (in RunState).
  struct Outcome {
    double duration_s = 0, robot_from_s = -1, stopped_at_s = -1;
  };
  // The attempt under way, tick by tick: simulate() runs it whole; Session::advance() pauses
  // it where the networks of a control tick are due (hebbsim.Env), between the two halves.
  struct Clock {
    const PhaseSpec* phase = nullptr;  // null: no attempt under way
    TrajectoryLog* trajectories = nullptr;
    long long tick = 0, world_tick = 0;
    Outcome out{};
    bool at_networks = false;  // paused before the networks of a control tick
  };
  Clock clock{};
  const long long control_period = std::llround(spec.physics_hz / spec.control_hz);
  const long long record_period = std::llround(spec.physics_hz / spec.record_hz);
  int attempts_begun = 0;  // over the run, by begin_attempt
  void flush();
  bool run_kind(Kind kind, long long at);
  bool tick_to_networks();
  void tick_from_networks();
  Outcome simulate(const PhaseSpec& phase, TrajectoryLog* trajectories);
  Outcome replay(const ReplayDemo& demo);
  void check_replayable(const PhaseSpec& phase, const std::vector<ReplayDemo>& demos) const;
  // The user's stop (Esc in the teach window) or a signal (interrupt.hpp).
  bool stop_requested() const { return (options.stop && options.stop->load()) || interrupted(); }
  static constexpr const char* kEndedByUser = "ended by the user";
  void commit_kind(int kind) {
    ProfileScope scope(profile, bus_part);
    st.bus.commit();
    if (kind == static_cast<int>(Kind::Task) && !shared.empty()) publish_shared(false);
  }
  Overlay overlay() {
    Overlay o;
    for (Live& l : live) l.call(Stage::DrawOverlay, [&] { l.plugin->draw_overlay(o); });
    return o;
  }
  bool control(const char* signal) const {
    const Signal* s = st.bus.find(signal);
    return s && !s->values.empty() && s->values[0] > 0.5;
  }
};

// The parts of a profiled run: the scheduler's own (physics, bus, logging, video), one per
// plugin instance (a network's learning steps apart from its predicting ones), and the
// world's queries and renders through the plugins' view of it.
void Session::Impl::set_up_profile() {
  st.view = world.get();
  if (!profile) return;
  scheduler_part = profile->part("scheduler");
  physics_part = profile->part("physics");
  bus_part = profile->part("bus");
  logging_part = profile->part("logging");
  video_part = profile->part("video");
  for (Live& l : live) {
    const bool network = l.kind() == Kind::Network;
    l.part = profile->part("plugin " + l.spec->name + (network ? " predict" : ""));
    l.learn_part = network ? profile->part("plugin " + l.spec->name + " learn") : l.part;
  }
  if (world) {
    profiled_world = std::make_unique<ProfiledWorld>(*world, *profile);
    st.view = profiled_world.get();
  }
}

// Every signal has at most one publisher; every required read has one; shared signals
// have tasks as their only source and one contributor per phase.
void Session::Impl::check_wiring() const {
  std::map<std::string, const PluginWiring::Port*> port_of;
  std::map<std::string, const PluginWiring*> publisher;
  for (const PluginWiring& w : wiring)
    for (const auto& port : w.publishes) {
      if (auto it = publisher.find(port.signal); it != publisher.end())
        throw ConfigError(port.where, "plugin instances '" + it->second->instance->name +
                                          "' and '" + w.instance->name + "' both publish '" +
                                          port.signal + "' (" + port_of[port.signal]->where.str() +
                                          "); rename one of them");
      publisher[port.signal] = &w;
      port_of[port.signal] = &port;
    }
  std::map<std::string, std::vector<std::string>> sharers;  // shared signal -> tasks
  for (const PluginWiring& w : wiring)
    for (const auto& [own, name] : w.shares) {
      if (auto it = publisher.find(name); it != publisher.end())
        throw ConfigError(port_of[name]->where,
                          "plugin instance '" + it->second->instance->name + "' publishes '" +
                              name + "', which tasks share (" + w.instance->name +
                              "): the protocol publishes it for the active task");
      sharers[name].push_back(w.instance->name);
    }
  std::vector<std::string> published;
  for (const auto& [name, w] : publisher) published.push_back(name);
  for (const auto& [name, tasks] : sharers) published.push_back(name);
  for (const PluginWiring& w : wiring)
    for (const auto& port : w.reads) {
      if (port.need == Need::Optional || publisher.count(port.signal) || sharers.count(port.signal))
        continue;
      std::string msg = "plugin instance '" + w.instance->name + "' reads '" + port.signal +
                        "', which no plugin publishes";
      const std::string near = closest_match(port.signal, published);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      std::string all;
      for (const auto& p : published) all += (all.empty() ? "" : ", ") + p;
      msg += " (published: " + (all.empty() ? std::string("none") : all) + ")";
      throw ConfigError(port.where, msg);
    }
  for (const PhaseSpec& phase : spec.phases)
    for (const auto& [name, tasks] : sharers) {
      if (phase.attempts == 0) continue;
      std::vector<std::string> active;
      for (const std::string& t : tasks)
        if (std::find(phase.tasks.begin(), phase.tasks.end(), t) != phase.tasks.end())
          active.push_back(t);
      if (active.size() > 1)
        throw ConfigError(phase.where, "phase '" + phase.name + "' runs tasks '" + active[0] +
                                           "' and '" + active[1] + "', which both share '" + name +
                                           "': run them in different phases");
    }
}

// Every variant a phase names is one its task offers.
void Session::Impl::check_variants() const {
  for (const PhaseSpec& phase : spec.phases)
    for (const PhaseSpec::Variants& v : phase.variants) {
      const PluginWiring& w = *std::find_if(
          wiring.begin(), wiring.end(), [&](const auto& x) { return x.instance->name == v.task; });
      if (w.variants.empty())
        throw ConfigError(v.where, "phase '" + phase.name + "' chooses variants of '" + v.task +
                                       "' (" + w.instance->type.name +
                                       "), which offers none to choose among");
      for (const auto& [name, where] : v.names) {
        if (std::find(w.variants.begin(), w.variants.end(), name) != w.variants.end()) continue;
        std::string msg = "task '" + v.task + "' has no variant '" + name + "'";
        const std::string near = closest_match(name, w.variants);
        if (!near.empty()) msg += "; did you mean '" + near + "'?";
        std::string all;
        for (const auto& n : w.variants) all += (all.empty() ? "" : ", ") + n;
        throw ConfigError(where, msg + " (it offers: " + all + ")");
      }
    }
}

// After start: every declared signal is on the bus, with its declared channels.
void Session::Impl::check_published() const {
  for (const PluginWiring& w : wiring)
    for (const auto& port : w.publishes) {
      const Signal* s = st.bus.find(port.signal);
      if (!s)
        throw ConfigError(port.where, "plugin instance '" + w.instance->name + "' declared '" +
                                          port.signal + "' but did not publish it in start()");
      if (port.channels.empty()) continue;
      bool same = s->channels.size() == port.channels.size();
      for (size_t i = 0; same && i < port.channels.size(); ++i)
        same = s->channels[i].name == port.channels[i].name;
      if (!same)
        throw ConfigError(port.where, "plugin instance '" + w.instance->name + "' published '" +
                                          port.signal + "' with other channels than it declared");
    }
}

// The protocol's copy of the active task's shared signals. `declare`: at start, publish
// them with the first contributor's channels (all contributors must have the same).
void Session::Impl::publish_shared(bool declare) {
  for (SharedSignal& s : shared) {
    if (declare) {
      const Signal& first = st.bus.get(s.contributors.front().second);
      for (const auto& [task, own] : s.contributors) {
        const Signal& other = st.bus.get(own);
        bool same = other.channels.size() == first.channels.size();
        for (size_t i = 0; same && i < first.channels.size(); ++i)
          same = other.channels[i].name == first.channels[i].name;
        if (!same) {
          const PluginInstance* inst = nullptr;
          for (const PluginInstance& p : spec.plugins)
            if (p.name == task) inst = &p;
          throw ConfigError(inst->where, "tasks '" + s.contributors.front().first + "' and '" +
                                             task + "' share '" + s.name +
                                             "' with different channels (" + own + " has " +
                                             std::to_string(other.channels.size()) + ", " +
                                             s.contributors.front().second + " " +
                                             std::to_string(first.channels.size()) + ")");
        }
      }
      s.idle = first.values;
      st.bus.publish(s.name, first);
      continue;
    }
    const std::vector<double>* values = &s.idle;
    for (const auto& [task, own] : s.contributors)
      if (st.attempt.task_active(task)) values = &st.bus.get(own).values;
    st.bus.set(s.name, *values);
  }
  st.bus.commit();
}

Session::Session(const ExperimentSpec& spec, RunOptions options)
    : impl_(new Impl{spec, std::move(options), {}, {}, {}, {}, {}}) {
  Impl& im = *impl_;
  RunState& st = im.st;
  st.out_dir = im.options.out_dir;
  st.quiet = !im.options.progress;
  if (!spec.scene.empty()) im.world = make_world(spec.scene);
  if (im.world && im.options.blank_images) im.world->blank_images();
  st.world = im.world.get();
  im.wiring.reserve(spec.plugins.size());
  for (const PluginInstance& p : spec.plugins) {
    im.wiring.push_back({&p, {}, {}, {}, {}, false});
    std::shared_ptr<Plugin> plugin;
    try {
      plugin = p.type.create();
    } catch (const PluginError& e) {
      throw ConfigError(p.where, e.what());
    }
    im.live.push_back(
        {&p, std::move(plugin),
         std::make_unique<PluginContext>(st, p, plugin_seed(spec.seed, p.name), im.wiring.back())});
  }
  im.set_up_profile();
  for (Live& l : im.live)
    l.call(Stage::Configure, [&] { l.plugin->configure(l.spec->params, *l.ctx); });
  im.check_wiring();
  im.check_variants();
  for (const PluginWiring& w : im.wiring)
    for (const auto& [own, name] : w.shares) {
      auto it = std::find_if(im.shared.begin(), im.shared.end(),
                             [&n = name](const SharedSignal& s) { return s.name == n; });
      if (it == im.shared.end()) it = im.shared.insert(im.shared.end(), SharedSignal{name, {}, {}});
      it->contributors.emplace_back(w.instance->name, own);
    }
  if (im.options.prepare_output) im.options.prepare_output();
  if (st.world) im.world->build();
  for (int k = 0; k < kKinds; ++k) {
    for (Live& l : im.live)
      if (static_cast<int>(l.kind()) == k) l.call(Stage::Start, [&] { l.plugin->start(*l.ctx); });
    st.bus.commit();
    if (k == static_cast<int>(Kind::Task) && !im.shared.empty()) im.publish_shared(true);
  }
  im.check_published();
}

Session::~Session() = default;

SimWorld* Session::world() { return impl_->world.get(); }
const Bus& Session::bus() const { return impl_->st.bus; }
const std::vector<PluginWiring>& Session::wiring() const { return impl_->wiring; }

// The world advanced over the ticks that passed since it was last stepped.
void Session::Impl::flush() {
  if (!world || clock.world_tick == clock.tick) return;
  ProfileScope scope(profile, physics_part);
  world->step(static_cast<double>(clock.tick - clock.world_tick) * (1.0 / spec.physics_hz));
  clock.world_tick = clock.tick;
  std::string bad = world->health();
  if (!bad.empty() && !st.ended) {
    st.ended = true;
    st.success = false;
    st.reason = "physics: " + bad;
  }
}

// Steps every plugin of `kind` due at `at`; true when one ran.
bool Session::Impl::run_kind(Kind kind, long long at) {
  bool any = false;
  for (Live& l : live) {
    if (l.kind() != kind || at % l.spec->period_ticks != 0) continue;
    if (kind == Kind::Task && !st.attempt.task_active(l.spec->name)) continue;
    if (!any) flush();
    any = true;
    const bool learning = profile && st.attempt.learn && !control(signals::kActor);
    ProfileScope scope(profile, learning ? l.learn_part : l.part);
    l.call(Stage::Step, [&] { l.plugin->step(*l.ctx); });
  }
  if (any) commit_kind(static_cast<int>(kind));
  return any;
}

// The first half of a tick: actuate, physics (lazily), sense, task, teach, and at a control
// tick the observers' view of what the networks will read. True at a control tick.
bool Session::Impl::tick_to_networks() {
  const double dt = 1.0 / spec.physics_hz;
  st.tick = clock.tick;
  st.attempt.time_s = static_cast<double>(clock.tick) * dt;
  run_kind(Kind::Actuator, clock.tick);
  st.tick = ++clock.tick;  // physics: advanced lazily by flush()
  st.attempt.time_s = static_cast<double>(clock.tick) * dt;
  run_kind(Kind::Sensor, clock.tick);
  run_kind(Kind::Task, clock.tick);
  run_kind(Kind::Teacher, clock.tick);
  const bool control_tick = clock.tick % control_period == 0;
  if (!options.observers.empty() && control_tick) {
    const Overlay none;
    TickView view{st.attempt, st.bus, world.get(), none};
    for (RunObserver* o : options.observers) o->on_network_inputs(view);
  }
  return control_tick;
}

// The second half: networks, arbiters, the observers, trajectories, the time limit.
void Session::Impl::tick_from_networks() {
  const long long tick = clock.tick;
  Outcome& out = clock.out;
  run_kind(Kind::Network, tick);
  if (run_kind(Kind::Arbiter, tick)) {
    // The control state as the arbiter left it, for attempts.csv.
    if (out.robot_from_s < 0 && control(signals::kActor)) out.robot_from_s = st.attempt.time_s;
    if (out.stopped_at_s < 0 && control(signals::kStopped)) out.stopped_at_s = st.attempt.time_s;
  }
  if (!options.observers.empty() && tick % control_period == 0) {
    flush();
    ProfileScope scope(profile, video_part);
    const Overlay now = overlay();
    TickView view{st.attempt, st.bus, world.get(), now};
    for (RunObserver* o : options.observers) o->on_control_tick(view);
  }
  if (clock.trajectories && tick % record_period == 0) {
    flush();
    ProfileScope scope(profile, logging_part);
    clock.trajectories->write(st.attempt, control(signals::kActor), *world);
  }
  if (!st.ended && tick >= std::llround(clock.phase->time_limit_s * spec.physics_hz)) {
    st.ended = true;
    st.reason = "time limit";
  }
  if (!st.ended && stop_requested()) {
    st.ended = true;
    st.reason = kEndedByUser;
  }
}

// One attempt tick by tick (the attempt has begun): until a verdict, the time limit, a
// physics failure or the user's stop.
Session::Impl::Outcome Session::Impl::simulate(const PhaseSpec& phase,
                                               TrajectoryLog* trajectories) {
  clock = Clock{&phase, trajectories};
  while (!st.ended) {
    tick_to_networks();
    tick_from_networks();
  }
  flush();
  clock.out.duration_s = st.attempt.time_s;
  clock.phase = nullptr;
  return clock.out;
}

// A recorded phase replays only onto a bus it fits: every signal recorded has the channels
// the experiment's has, and every signal a network reads was recorded.
void Session::Impl::check_replayable(const PhaseSpec& phase,
                                     const std::vector<ReplayDemo>& demos) const {
  for (size_t i = 0; i < demos.size(); ++i) {
    const ReplayDemo& d = demos[i];
    for (const auto& [name, rows] : d.signals) {
      const Signal* s = st.bus.find(name);
      if (s && !rows.empty() && rows[0].size() != s->channels.size())
        throw ConfigError(phase.where,
                          fmt::format("demonstration {} of phase '{}' holds signal '{}' with {} "
                                      "channels, this experiment's has {}",
                                      i, phase.name, name, rows[0].size(), s->channels.size()));
    }
    for (const PluginWiring& w : wiring) {
      if (w.instance->type.kind != Kind::Network) continue;
      for (const PluginWiring::Port& port : w.reads) {
        const bool recorded = std::any_of(d.signals.begin(), d.signals.end(), [&](const auto& sig) {
          return sig.first == port.signal;
        });
        if (!recorded && st.bus.find(port.signal))
          throw ConfigError(port.where,
                            fmt::format("network '{}' reads '{}', which demonstration {} of phase "
                                        "'{}' did not record",
                                        w.instance->name, port.signal, i, phase.name));
      }
    }
  }
}

// One attempt from a recorded demonstration (the attempt has begun: every plugin's
// begin_attempt ran, so their streams and choices stay those of the recorded run): the
// networks step on the inputs they read then, nothing else does.
Session::Impl::Outcome Session::Impl::replay(const ReplayDemo& demo) {
  for (size_t i = 0; i < demo.times.size(); ++i) {
    st.attempt.time_s = demo.times[i];
    const long long tick = std::llround(demo.times[i] * spec.physics_hz);
    st.tick = tick;
    for (const auto& [name, rows] : demo.signals)
      if (st.bus.find(name)) st.bus.set(name, rows[i]);  // layouts: check_replayable
    st.bus.commit();
    for (Live& l : live)
      if (l.kind() == Kind::Network && tick % l.spec->period_ticks == 0)
        l.call(Stage::Step, [&] { l.plugin->step(*l.ctx); });
    st.bus.commit();
  }
  st.ended = true;
  st.success = demo.success;
  st.reason = stop_requested() ? kEndedByUser : "replayed: " + demo.reason;
  return {demo.times.empty() ? 0.0 : demo.times.back(), demo.robot_from_s, demo.stopped_at_s};
}

RunResult Session::run() {
  Impl& im = *impl_;
  const ExperimentSpec& spec = im.spec;
  const RunOptions& options = im.options;
  RunState& st = im.st;
  auto& live = im.live;
  ProfileScope run_scope(im.profile, im.scheduler_part);

  AttemptLog attempts(options.out_dir + "/attempts.csv");
  std::unique_ptr<TrajectoryLog> trajectories;
  if (im.world)
    trajectories =
        std::make_unique<TrajectoryLog>(options.out_dir + "/trajectories.csv", *im.world);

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
      im.begin_attempt(phase, static_cast<int>(pi), i, number++);
      const Impl::Outcome out =
          demos ? im.replay((*demos)[i]) : im.simulate(phase, trajectories.get());
      const bool cut_short = st.reason == Impl::kEndedByUser;
      im.end_attempt();
      if (cut_short) {  // not an outcome: neither counted nor logged (a network dropped it)
        result.stopped_early =
            interrupted() ? fmt::format("interrupted by {} in attempt {}",
                                        signal_name(interrupt_signal()), st.attempt.number)
                          : fmt::format("ended by the user in attempt {}", st.attempt.number);
        break;
      }
      {
        ProfileScope scope(im.profile, im.logging_part);
        attempts.write(st.attempt, st.success, st.reason, out.duration_s, out.robot_from_s,
                       out.stopped_at_s, st.annotations);
        if (trajectories) trajectories->flush();
      }
      if (!options.observers.empty()) {
        ProfileScope scope(im.profile, im.video_part);
        const Overlay overlay = im.overlay();
        AttemptResult ar{st.attempt,       st.success,       st.reason, out.duration_s,
                         out.robot_from_s, out.stopped_at_s, overlay};
        for (RunObserver* o : options.observers) o->on_attempt_end(ar, im.world.get());
      }
      result.simulated_s += demos ? 0.0 : out.duration_s;
      ++pr.attempts;
      pr.successes += st.success ? 1 : 0;
      if (options.progress)
        std::cerr << fmt::format("[{} {}/{}] {} ({}, {:.1f} s)  {}/{} so far\n", phase.name, i + 1,
                                 phase.attempts, st.success ? "success" : "failure", st.reason,
                                 out.duration_s, pr.successes, pr.attempts);
    }
    for (Live& l : live) l.call(Stage::EndPhase, [&] { l.plugin->end_phase(*l.ctx); });
    result.phases.push_back(pr);
  }
  for (Live& l : live) l.call(Stage::Finish, [&] { l.plugin->finish(*l.ctx); });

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
  result.wall_s = seconds_now() - im.start_wall;
  // Wall-clock figures vary run to run: they go to timing.json, so that every other output
  // of a run is byte-identical for the same seed.
  nlohmann::ordered_json timing{
      {"wall_s", result.wall_s},
      {"simulated_s", result.simulated_s},
      {"real_time_factor", result.wall_s > 0 ? result.simulated_s / result.wall_s : 0.0}};
  write_file_atomically(options.out_dir + "/timing.json", timing.dump(2) + "\n");
  write_file_atomically(options.out_dir + "/summary.json", summary.dump(2) + "\n");
  return result;
}

// A fresh attempt: its description, the world's reset, every plugin's begin_attempt.
void Session::Impl::begin_attempt(const PhaseSpec& phase, int phase_index, int index, int number,
                                  std::optional<double> takeover_s) {
  st.attempt = AttemptInfo{};
  st.attempt.phase = phase.name;
  st.attempt.phase_index = phase_index;
  st.attempt.index = index;
  st.attempt.number = number;
  st.attempt.learn = phase.learn;
  st.attempt.takeover_s = takeover_s ? *takeover_s : phase.takeover_s;
  st.attempt.hypothesis = phase.hypothesis;
  st.attempt.time_limit_s = phase.time_limit_s;
  st.attempt.tasks = phase.tasks;
  for (const PhaseSpec::Variants& v : phase.variants)
    for (const auto& [name, where] : v.names) st.attempt.variants[v.task].push_back(name);
  st.ended = false;
  st.success = false;
  st.reason.clear();
  st.annotations.clear();
  st.tick = 0;
  if (world) {
    ProfileScope scope(profile, physics_part);
    world->reset();
  }
  for (Live& l : live) l.ctx->rng().seed(plugin_seed(spec.seed, l.spec->name, number));
  for (int k = 0; k < kKinds; ++k) {
    for (Live& l : live)
      if (static_cast<int>(l.kind()) == k) {
        ProfileScope scope(profile, l.part);
        l.call(Stage::BeginAttempt, [&] { l.plugin->begin_attempt(*l.ctx); });
      }
    commit_kind(k);
  }
}

// Every plugin's end_attempt, with the verdict in RunState (an inactive task's is skipped).
void Session::Impl::end_attempt() {
  for (Live& l : live)
    if (l.kind() != Kind::Task || st.attempt.task_active(l.spec->name)) {
      ProfileScope scope(profile, l.part);
      l.call(Stage::EndAttempt, [&] { l.plugin->end_attempt(st.success, *l.ctx); });
    }
  st.bus.commit();
}

void Session::begin_attempt(int phase, int index, std::optional<double> takeover_s) {
  Impl& im = *impl_;
  const auto& phases = im.spec.phases;
  if (phase < 0 || phase >= static_cast<int>(phases.size()) || index < 0 ||
      index >= phases[phase].attempts)
    throw std::out_of_range(fmt::format("no attempt {} of phase {}", index, phase));
  int number = index;
  for (int p = 0; p < phase; ++p) number += phases[p].attempts;
  if (number < im.attempts_begun)
    throw std::logic_error(fmt::format("attempt {} of the run has begun already", number));
  if (im.clock.phase) {  // one under way: given up, a failure no one counts
    im.st.success = false;
    im.end_attempt();
    im.clock.phase = nullptr;
  }
  // The attempts before it begin, nothing stepped, as in preview(): a plugin's choices that
  // carry over (a balanced order of targets) are those of a run.
  for (int p = 0, n = 0; n < number; ++p)
    for (int i = 0; i < phases[p].attempts && n < number; ++i, ++n)
      if (n >= im.attempts_begun) im.begin_attempt(phases[p], p, i, n);
  im.begin_attempt(phases[phase], phase, index, number, takeover_s);
  im.attempts_begun = number + 1;
  im.clock = Impl::Clock{&phases[phase], nullptr};
}

bool Session::advance() {
  Impl& im = *impl_;
  if (!im.clock.phase) throw std::logic_error("no attempt under way (begin_attempt)");
  if (im.clock.at_networks) {
    im.clock.at_networks = false;
    im.tick_from_networks();
  }
  while (!im.st.ended) {
    if (im.tick_to_networks()) {  // also when the attempt has just ended: its last inputs
      im.clock.at_networks = true;
      return true;
    }
    im.tick_from_networks();
  }
  im.flush();
  im.clock.out.duration_s = im.st.attempt.time_s;
  im.end_attempt();
  im.clock.phase = nullptr;
  return false;
}

AttemptEnd Session::attempt_end() const {
  const Impl& im = *impl_;
  return {im.st.success,
          im.st.reason,
          im.clock.out.duration_s,
          im.clock.out.robot_from_s,
          im.clock.out.stopped_at_s,
          im.st.annotations};
}

const AttemptInfo& Session::attempt() const { return impl_->st.attempt; }
bool Session::attempt_ending() const { return impl_->st.ended; }

void Session::preview(int number) {
  if (impl_->spec.phases.empty()) return;
  for (int i = 0; i <= number; ++i) impl_->begin_attempt(impl_->spec.phases[0], 0, i, i);
}

}  // namespace hebbsim
