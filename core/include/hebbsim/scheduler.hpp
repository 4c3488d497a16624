// The scheduler: plugin instances run attempt by attempt, tick by tick. `hebbsim run` drives
// it, and so does the test kit (hebbsim/testing.hpp): a plugin sees the same ticks, random
// streams and rules in a test as in a run.
//
// One tick is one physics step (1 / physics_hz). Inside a tick the phases run in a fixed
// order: actuate, physics, sense, task, teach, learn/predict, arbitrate. A plugin steps on
// the ticks that are multiples of its period; each phase reads the bus as committed by the
// phase before. Physics is advanced lazily (several ticks in one call) up to the moment a
// plugin looks at the world. The scheduler knows no plugin: who acts is the arbiter's
// (control.actor, control.stopped), what a task shares (task.*) is the active task's.
#pragma once

#include <cstdint>
#include <hebbsim/plugin.hpp>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hebbsim {

// A world the scheduler runs: what plugins see, and what only the scheduler does to it.
class HEBBSIM_API SchedulerWorld : public World {
 public:
  ~SchedulerWorld() override;
  // Once every plugin added its objects, before any starts.
  virtual void build() {}
  // An attempt begins: the initial state, time 0; nothing of the previous attempt survives.
  virtual void reset() = 0;
  virtual void step(double dt) = 0;  // advance by dt seconds
  // "" while the state is sound; otherwise what went wrong (NaN, blow-up).
  virtual std::string health() const { return ""; }
};

// One plugin instance as the scheduler runs it.
struct ScheduledPlugin {
  std::string name;    // the instance, e.g. "teacher"
  std::string plugin;  // what it is, e.g. "scripted" (errors name both)
  Kind kind = Kind::Sensor;
  std::shared_ptr<Plugin> object;
  Params params;
  double rate_hz = 20;
  long long period_ticks = 1;  // physics ticks between two steps
  Location where;              // the instance's key in the experiment
};

// One phase of the protocol (`phases:` of an experiment).
struct PhaseSpec {
  std::string name = "test";
  Location where;  // the phase's key in the file
  int attempts = 1;
  bool learn = false;
  double takeover_s = -1;  // < 0: the teacher acts throughout
  bool hypothesis = false;
  double time_limit_s = 30;
  std::vector<std::string> tasks;  // the task instances it runs
  // `variants: {TASK: [names]}`: the variants each named task chooses among in this phase
  // (checked against the task's offer once plugins are configured).
  struct Variants {
    std::string task;
    Location where;                                       // the task's key
    std::vector<std::pair<std::string, Location>> names;  // each name and where it stands
  };
  std::vector<Variants> variants;
};

// How a plugin is wired, as it declared it in configure().
struct PluginWiring {
  const ScheduledPlugin* instance;
  struct Port {
    std::string signal;
    Location where;
    Need need = Need::Required;
    std::vector<Channel> channels;  // the declared layout, if fixed (a read's: it maps by name)
  };
  std::vector<Port> publishes, reads;
  std::vector<std::pair<std::string, std::string>> shares;  // own signal -> task.* signal
  std::vector<std::string> variants;                        // a task's, by name (offers_variants)
  bool uses_world = false;  // looked at or changed the world while setting up
};

// The seed of one plugin's stream: the master seed mixed with the instance name and the
// attempt number over the run (-1: before the first attempt, configure and start). Every
// attempt restarts each plugin's stream, so what an attempt draws does not depend on how much
// earlier attempts drew (a replayed training phase leaves the test phase as it was).
HEBBSIM_API std::uint64_t plugin_seed(std::uint64_t master, const std::string& instance,
                                      int attempt = -1);

class HEBBSIM_API Scheduler {
 public:
  // What the scheduler leaves to whoever runs it: where plugins' lines and images go, and
  // what it adds to every tick (videos, datasets, trajectories).
  class Host {
   public:
    virtual ~Host() = default;
    virtual void log(const ScheduledPlugin& plugin, const std::string& message) = 0;
    // `file` is a plain name (checked) in the output directory.
    virtual void save_image(const ScheduledPlugin& plugin, const std::string& file,
                            const Image& image, const Overlay& overlay, int scale) = 0;
    // A plugin's contribution to the report (hebbsim/figure.hpp); its name is checked.
    virtual void add_figure(const ScheduledPlugin& plugin, const Figure& figure) = 0;
    virtual void add_table(const ScheduledPlugin& plugin, const ReportTable& table) = 0;
    virtual void before_networks() {}                // every tick: the bus as the networks read it
    virtual void after_tick() {}                     // every tick, after arbitration
    virtual bool stop_requested() { return false; }  // ends the attempt (kEndedByUser)
  };
  // Where the CPU time goes (hebbsim bench): the parts the scheduler enters and leaves.
  class Meter {
   public:
    virtual ~Meter() = default;
    virtual void enter(int part) = 0;
    virtual void leave() = 0;
  };
  struct Parts {
    int physics = -1, bus = -1;
    std::vector<int> step, learn;  // per plugin: stepping, and a network stepping to learn
  };
  struct Settings {
    std::uint64_t seed = 1;
    double physics_hz = 1000, control_hz = 20;
    std::string output_dir = ".";
  };
  // How an attempt went beyond its verdict.
  struct Outcome {
    double duration_s = 0, robot_from_s = -1, stopped_at_s = -1;  // < 0: never
  };
  static constexpr const char* kEndedByUser = "ended by the user";

  // Creates every plugin's context; nothing is called yet. `world` may be null (no scene).
  Scheduler(Settings settings, SchedulerWorld* world, std::vector<ScheduledPlugin> plugins,
            const std::vector<PhaseSpec>& phases, Host& host);
  ~Scheduler();
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  void set_meter(Meter* meter, Parts parts, World* view);  // view: the world as plugins see it

  // Every plugin's configure(), then the wiring and the phases' variants checked.
  void configure();
  // The world built, every plugin's start() kind by kind, what was declared checked.
  void start();

  // A fresh attempt: its description, the world's reset, every plugin's stream restarted and
  // its begin_attempt() kind by kind. `takeover_s`, when given, replaces the phase's.
  void begin_attempt(const PhaseSpec& phase, int phase_index, int index, int number,
                     std::optional<double> takeover_s = std::nullopt);
  // One tick of the attempt under way; false once it has ended (a verdict, the time limit,
  // a physics failure, the host's stop).
  bool tick(const PhaseSpec& phase);
  // The same in two halves, for a host that acts where the networks are due (a policy of
  // its own): actuate, physics (lazily), sense, task, teach and the host's before_networks
  // (true at a control tick); then networks, arbiters, the host's after_tick and the limits.
  bool tick_to_networks();
  void tick_from_networks(const PhaseSpec& phase);
  // Ticks until the attempt ends; the world brought up to its end.
  Outcome simulate(const PhaseSpec& phase);
  // The attempt from recorded inputs: per sample, the bus set from them and the networks
  // stepped; nothing else steps (the plugins' choices stay those of the recorded run).
  Outcome replay(
      const std::vector<double>& times,
      const std::vector<std::pair<std::string, std::vector<std::vector<double>>>>& signals,
      bool success, const std::string& reason, Outcome recorded);
  // The attempt under way ends now, as the time limit ends it (the first verdict stands):
  // the test kit standing in for a task's verdict.
  void decide(bool success, const std::string& reason);
  // Every plugin's end_attempt() (tasks only where active), then a commit.
  void end_attempt();
  void end_phase();
  void finish();

  // ---- State ----
  Bus& bus();  // the host's: unrestricted
  const AttemptInfo& attempt() const;
  long long ticks() const;  // physics ticks into the attempt
  bool ended() const;
  bool success() const;
  const std::string& reason() const;
  const std::vector<std::pair<std::string, std::string>>& annotations() const;
  Outcome outcome() const;  // of the attempt so far
  const std::vector<PluginWiring>& wiring() const;
  const std::vector<ScheduledPlugin>& plugins() const;
  Overlay overlay();  // what every plugin draws now
  void sync_world();  // the physics brought up to this tick

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hebbsim
