#include <algorithm>
#include <cmath>
#include <hebbsim/scheduler.hpp>
#include <hebbsim/signals.hpp>
#include <map>
#include <stdexcept>

#include "plugin_context.hpp"

namespace hebbsim {

SchedulerWorld::~SchedulerWorld() = default;

namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// A part of the run's CPU time for the scope's duration; nothing without a meter.
class Metered {
 public:
  Metered(Scheduler::Meter* meter, int part) : meter_(part >= 0 ? meter : nullptr) {
    if (meter_) meter_->enter(part);
  }
  ~Metered() {
    if (meter_) meter_->leave();
  }
  Metered(const Metered&) = delete;
  Metered& operator=(const Metered&) = delete;

 private:
  Scheduler::Meter* meter_;
};

// A signal the protocol publishes for the phase's active task (task.goal, ...): a copy of
// the contributing task's own signal.
struct SharedSignal {
  std::string name;
  std::vector<std::pair<std::string, std::string>> contributors;  // task instance, own signal
  std::vector<double> idle;  // the first contributor's start values: no task active
};

bool same_names(const std::vector<Channel>& a, const std::vector<Channel>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name) return false;
  return true;
}

std::string names(const std::vector<Channel>& channels) {
  std::string out;
  for (const Channel& c : channels) out += (out.empty() ? "" : ", ") + c.name;
  return "[" + out + "]";
}

// How `got` differs from what a reader maps by name (`want`); "" when it does not.
std::string layout_difference(const std::vector<Channel>& got, const std::vector<Channel>& want) {
  if (same_names(got, want)) return "";
  auto has = [](const std::vector<Channel>& in, const std::string& name) {
    return std::any_of(in.begin(), in.end(), [&](const Channel& c) { return c.name == name; });
  };
  std::string missing, extra;
  for (const Channel& c : want)
    if (!has(got, c.name)) missing += (missing.empty() ? "" : ", ") + c.name;
  for (const Channel& c : got)
    if (!has(want, c.name)) extra += (extra.empty() ? "" : ", ") + c.name;
  if (missing.empty() && extra.empty()) return "reordered";
  std::string what;
  if (!missing.empty()) what = "missing " + missing;
  if (!extra.empty()) what += (what.empty() ? "" : "; ") + ("extra " + extra);
  return what;
}

}  // namespace

std::uint64_t plugin_seed(std::uint64_t master, const std::string& instance, int attempt) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the name
  for (unsigned char c : instance) h = (h ^ c) * 1099511628211ull;
  const std::uint64_t stream = splitmix64(master ^ h);
  return attempt < 0 ? stream
                     : splitmix64(stream ^ splitmix64(static_cast<std::uint64_t>(attempt)));
}

struct Scheduler::Impl {
  Settings settings;
  const std::vector<PhaseSpec>& phases;
  Host& host;
  RunState st;
  std::vector<ScheduledPlugin> plugins;
  std::vector<PluginWiring> wiring;
  std::vector<Live> live;
  std::vector<SharedSignal> shared;
  Meter* meter = nullptr;
  Parts parts;
  long long world_tick = 0;  // the physics is up to here
  Outcome outcome;

  Impl(Settings s, const std::vector<PhaseSpec>& p, Host& h)
      : settings(std::move(s)), phases(p), host(h) {}

  void check_wiring() const;
  void check_variants() const;
  void check_published() const;
  // A read that maps channels by name against its publisher's layout (declared or, after
  // start, published): refused at the publisher's declaration, naming the reader.
  void check_layout(const PluginWiring& reader, const PluginWiring::Port& read,
                    const std::vector<Channel>* published) const;
  void publish_shared(bool declare);
  void commit_kind(int kind) {
    Metered scope(meter, parts.bus);
    st.bus.commit();
    if (kind == static_cast<int>(Kind::Task) && !shared.empty()) publish_shared(false);
  }
  bool control(const char* signal) const {
    const Signal* s = st.bus.find(signal);
    return s && !s->values.empty() && s->values[0] > 0.5;
  }
  int part(const std::vector<int>& of, size_t i) const { return i < of.size() ? of[i] : -1; }
  void flush();
  bool run_kind(Kind kind, long long at);
};

// Every signal has at most one publisher; every required read has one; shared signals
// have tasks as their only source and one contributor per phase.
void Scheduler::Impl::check_wiring() const {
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
  for (const PluginWiring& w : wiring)
    for (const auto& port : w.reads) check_layout(w, port, nullptr);
  for (const PhaseSpec& phase : phases)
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

void Scheduler::Impl::check_layout(const PluginWiring& reader, const PluginWiring::Port& read,
                                   const std::vector<Channel>* published) const {
  if (read.channels.empty()) return;
  for (const PluginWiring& w : wiring)
    for (const auto& port : w.publishes) {
      if (port.signal != read.signal) continue;
      const std::vector<Channel>* got = published ? published : &port.channels;
      if (!published && got->empty()) return;  // laid out in start(): checked then
      const std::string difference = layout_difference(*got, read.channels);
      if (difference.empty()) return;
      throw ConfigError(port.where, "plugin instance '" + w.instance->name + "' (" +
                                        w.instance->plugin + ") publishes '" + port.signal +
                                        "' as " + names(*got) + ", but '" + reader.instance->name +
                                        "' (" + reader.instance->plugin + ", " + read.where.str() +
                                        ") maps it by name as " + names(read.channels) + ": " +
                                        difference);
    }
}

// Every variant a phase names is one its task offers.
void Scheduler::Impl::check_variants() const {
  for (const PhaseSpec& phase : phases)
    for (const PhaseSpec::Variants& v : phase.variants) {
      const PluginWiring& w = *std::find_if(
          wiring.begin(), wiring.end(), [&](const auto& x) { return x.instance->name == v.task; });
      if (w.variants.empty())
        throw ConfigError(v.where, "phase '" + phase.name + "' chooses variants of '" + v.task +
                                       "' (" + w.instance->plugin +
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
void Scheduler::Impl::check_published() const {
  for (const PluginWiring& w : wiring)
    for (const auto& port : w.publishes) {
      const Signal* s = st.bus.find(port.signal);
      if (!s)
        throw ConfigError(port.where, "plugin instance '" + w.instance->name + "' declared '" +
                                          port.signal + "' but did not publish it in start()");
      if (!port.channels.empty() && !same_names(s->channels, port.channels))
        throw ConfigError(port.where, "plugin instance '" + w.instance->name + "' published '" +
                                          port.signal + "' with other channels than it declared");
    }
  for (const PluginWiring& w : wiring)
    for (const auto& port : w.reads)
      if (const Signal* s = st.bus.find(port.signal)) check_layout(w, port, &s->channels);
}

// The protocol's copy of the active task's shared signals. `declare`: at start, publish
// them with the first contributor's channels (all contributors must have the same).
void Scheduler::Impl::publish_shared(bool declare) {
  for (SharedSignal& s : shared) {
    if (declare) {
      const Signal& first = st.bus.get(s.contributors.front().second);
      for (const auto& [task, own] : s.contributors) {
        const Signal& other = st.bus.get(own);
        if (!same_names(other.channels, first.channels)) {
          const ScheduledPlugin* inst = nullptr;
          for (const ScheduledPlugin& p : plugins)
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

void Scheduler::Impl::flush() {
  if (!st.world || world_tick == st.tick) return;
  Metered scope(meter, parts.physics);
  st.world->step(static_cast<double>(st.tick - world_tick) * (1.0 / settings.physics_hz));
  world_tick = st.tick;
  std::string bad = st.world->health();
  if (!bad.empty() && !st.ended) {
    st.ended = true;
    st.success = false;
    st.reason = "physics: " + bad;
  }
}

// Steps every plugin of `kind` due at `at`; true when one ran.
bool Scheduler::Impl::run_kind(Kind kind, long long at) {
  bool any = false;
  for (size_t i = 0; i < live.size(); ++i) {
    Live& l = live[i];
    if (l.kind() != kind || at % l.spec->period_ticks != 0) continue;
    if (kind == Kind::Task && !st.attempt.task_active(l.spec->name)) continue;
    if (!any) flush();
    any = true;
    const bool learning = meter && st.attempt.learn && !control(signals::kActor);
    Metered scope(meter, part(learning ? parts.learn : parts.step, i));
    l.call(Stage::Step, [&] { l.plugin->step(*l.ctx); });
  }
  if (any) commit_kind(static_cast<int>(kind));
  return any;
}

Scheduler::Scheduler(Settings settings, SchedulerWorld* world, std::vector<ScheduledPlugin> plugins,
                     const std::vector<PhaseSpec>& phases, Host& host)
    : impl_(std::make_unique<Impl>(std::move(settings), phases, host)) {
  Impl& im = *impl_;
  im.st.world = world;
  im.st.view = world;
  im.st.out_dir = im.settings.output_dir;
  im.st.host = &host;
  im.plugins = std::move(plugins);
  im.wiring.reserve(im.plugins.size());
  for (const ScheduledPlugin& p : im.plugins) {
    im.wiring.push_back({&p, {}, {}, {}, {}, false});
    im.live.push_back({&p, p.object,
                       std::make_unique<PluginContext>(
                           im.st, p, plugin_seed(im.settings.seed, p.name), im.wiring.back())});
  }
}

Scheduler::~Scheduler() = default;

void Scheduler::set_meter(Meter* meter, Parts parts, World* view) {
  impl_->meter = meter;
  impl_->parts = std::move(parts);
  impl_->st.view = view ? view : impl_->st.world;
}

void Scheduler::configure() {
  Impl& im = *impl_;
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
}

void Scheduler::start() {
  Impl& im = *impl_;
  if (im.st.world) im.st.world->build();
  for (int k = 0; k < kKinds; ++k) {
    for (Live& l : im.live)
      if (static_cast<int>(l.kind()) == k) l.call(Stage::Start, [&] { l.plugin->start(*l.ctx); });
    im.st.bus.commit();
    if (k == static_cast<int>(Kind::Task) && !im.shared.empty()) im.publish_shared(true);
  }
  im.check_published();
}

void Scheduler::begin_attempt(const PhaseSpec& phase, int phase_index, int index, int number,
                              std::optional<double> takeover_s) {
  Impl& im = *impl_;
  RunState& st = im.st;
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
  im.world_tick = 0;
  im.outcome = Outcome{};
  if (st.world) {
    Metered scope(im.meter, im.parts.physics);
    st.world->reset();
  }
  for (Live& l : im.live) l.ctx->rng().seed(plugin_seed(im.settings.seed, l.spec->name, number));
  for (int k = 0; k < kKinds; ++k) {
    for (size_t i = 0; i < im.live.size(); ++i) {
      Live& l = im.live[i];
      if (static_cast<int>(l.kind()) != k) continue;
      Metered scope(im.meter, im.part(im.parts.step, i));
      l.call(Stage::BeginAttempt, [&] { l.plugin->begin_attempt(*l.ctx); });
    }
    im.commit_kind(k);
  }
}

bool Scheduler::tick(const PhaseSpec& phase) {
  if (impl_->st.ended) return false;
  tick_to_networks();
  tick_from_networks(phase);
  return !impl_->st.ended;
}

bool Scheduler::tick_to_networks() {
  Impl& im = *impl_;
  RunState& st = im.st;
  const double dt = 1.0 / im.settings.physics_hz;
  long long& tick = st.tick;
  st.attempt.time_s = static_cast<double>(tick) * dt;
  im.run_kind(Kind::Actuator, tick);
  ++tick;  // physics: advanced lazily by flush()
  st.attempt.time_s = static_cast<double>(tick) * dt;
  im.run_kind(Kind::Sensor, tick);
  im.run_kind(Kind::Task, tick);
  im.run_kind(Kind::Teacher, tick);
  im.host.before_networks();
  return tick % std::llround(im.settings.physics_hz / im.settings.control_hz) == 0;
}

void Scheduler::tick_from_networks(const PhaseSpec& phase) {
  Impl& im = *impl_;
  RunState& st = im.st;
  const long long tick = st.tick;
  im.run_kind(Kind::Network, tick);
  if (im.run_kind(Kind::Arbiter, tick)) {
    // The control state as the arbiter left it, for attempts.csv.
    Outcome& out = im.outcome;
    if (out.robot_from_s < 0 && im.control(signals::kActor)) out.robot_from_s = st.attempt.time_s;
    if (out.stopped_at_s < 0 && im.control(signals::kStopped)) out.stopped_at_s = st.attempt.time_s;
  }
  im.host.after_tick();
  if (!st.ended && tick >= std::llround(phase.time_limit_s * im.settings.physics_hz)) {
    st.ended = true;
    st.reason = "time limit";
  }
  if (!st.ended && im.host.stop_requested()) {
    st.ended = true;
    st.reason = kEndedByUser;
  }
}

Scheduler::Outcome Scheduler::simulate(const PhaseSpec& phase) {
  while (tick(phase)) {
  }
  impl_->flush();
  impl_->outcome.duration_s = impl_->st.attempt.time_s;
  return impl_->outcome;
}

Scheduler::Outcome Scheduler::replay(
    const std::vector<double>& times,
    const std::vector<std::pair<std::string, std::vector<std::vector<double>>>>& signals,
    bool success, const std::string& reason, Outcome recorded) {
  Impl& im = *impl_;
  RunState& st = im.st;
  for (size_t i = 0; i < times.size(); ++i) {
    st.attempt.time_s = times[i];
    const long long tick = std::llround(times[i] * im.settings.physics_hz);
    st.tick = tick;
    for (const auto& [name, rows] : signals)
      if (st.bus.find(name)) st.bus.set(name, rows[i]);  // layouts: the host checked them
    st.bus.commit();
    for (Live& l : im.live)
      if (l.kind() == Kind::Network && tick % l.spec->period_ticks == 0)
        l.call(Stage::Step, [&] { l.plugin->step(*l.ctx); });
    st.bus.commit();
  }
  st.ended = true;
  st.success = success;
  st.reason = im.host.stop_requested() ? kEndedByUser : "replayed: " + reason;
  recorded.duration_s = times.empty() ? 0.0 : times.back();
  im.outcome = recorded;
  return recorded;
}

void Scheduler::decide(bool success, const std::string& reason) {
  RunState& st = impl_->st;
  if (st.ended) return;
  st.ended = true;
  st.success = success;
  st.reason = reason;
}

void Scheduler::end_attempt() {
  Impl& im = *impl_;
  RunState& st = im.st;
  for (size_t i = 0; i < im.live.size(); ++i) {
    Live& l = im.live[i];
    if (l.kind() == Kind::Task && !st.attempt.task_active(l.spec->name)) continue;
    Metered scope(im.meter, im.part(im.parts.step, i));
    l.call(Stage::EndAttempt, [&] { l.plugin->end_attempt(st.success, *l.ctx); });
  }
  st.bus.commit();
}

void Scheduler::end_phase() {
  for (Live& l : impl_->live) l.call(Stage::EndPhase, [&] { l.plugin->end_phase(*l.ctx); });
}

void Scheduler::finish() {
  for (Live& l : impl_->live) l.call(Stage::Finish, [&] { l.plugin->finish(*l.ctx); });
}

Bus& Scheduler::bus() { return impl_->st.bus; }
const AttemptInfo& Scheduler::attempt() const { return impl_->st.attempt; }
long long Scheduler::ticks() const { return impl_->st.tick; }
bool Scheduler::ended() const { return impl_->st.ended; }
bool Scheduler::success() const { return impl_->st.success; }
const std::string& Scheduler::reason() const { return impl_->st.reason; }
const std::vector<std::pair<std::string, std::string>>& Scheduler::annotations() const {
  return impl_->st.annotations;
}
Scheduler::Outcome Scheduler::outcome() const {
  Outcome o = impl_->outcome;
  o.duration_s = impl_->st.attempt.time_s;
  return o;
}
const std::vector<PluginWiring>& Scheduler::wiring() const { return impl_->wiring; }
const std::vector<ScheduledPlugin>& Scheduler::plugins() const { return impl_->plugins; }

Overlay Scheduler::overlay() {
  Overlay o;
  for (Live& l : impl_->live) l.call(Stage::DrawOverlay, [&] { l.plugin->draw_overlay(o); });
  return o;
}

void Scheduler::sync_world() { impl_->flush(); }

}  // namespace hebbsim
