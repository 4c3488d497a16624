// The plugin contract. A plugin is a class deriving from hebbsim::Plugin, registered with
// HEBBSIM_PLUGIN (one library may register several). The scheduler calls it in the phase
// of its kind, at its rate; it talks to the rest of the experiment through the Context.
#pragma once

#include <hebbsim/bus.hpp>
#include <hebbsim/config.hpp>
#include <hebbsim/export.hpp>
#include <hebbsim/figure.hpp>
#include <hebbsim/overlay.hpp>
#include <hebbsim/params.hpp>
#include <hebbsim/world.hpp>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace hebbsim {

// The kinds, in the order their phases run inside one tick: actuators, (physics), sensors,
// tasks, teachers, networks, arbiters. The kind fixes the phase and what a plugin may change.
enum class Kind { Actuator = 0, Sensor = 1, Task = 2, Teacher = 3, Network = 4, Arbiter = 5 };
inline constexpr int kKinds = 6;
HEBBSIM_API const char* to_string(Kind kind);
HEBBSIM_API const char* phase_of(Kind kind);  // "actuate", "sense", "task", ...

// What the current attempt is, as the protocol declares it. Read-only to plugins; who acts
// and whether the robot stopped are the arbiter's signals (hebbsim/signals.hpp).
struct AttemptInfo {
  std::string phase;  // the protocol phase, e.g. "train", "test_4s"
  int phase_index = 0;
  int index = 0;            // attempt number inside the phase, from 0
  int number = 0;           // attempt number over the whole run, from 0
  bool learn = false;       // the phase learns (only while the teacher acts)
  double takeover_s = -1;   // the robot may act from here on; < 0: the teacher acts throughout
  bool hypothesis = false;  // hypothesis labels are given to the network
  double time_limit_s = 0;
  // The task instances this phase runs. Only they are stepped and may end the attempt;
  // every task still gets begin_attempt, where an inactive one parks its objects out of
  // sight (the world's reset puts them back at their spawn poses).
  std::vector<std::string> tasks;
  bool task_active(const std::string& instance) const {
    for (const auto& t : tasks)
      if (t == instance) return true;
    return false;
  }
  double time_s = 0;  // seconds since the attempt began
  // Per task instance, the variants (targets, tasks) this phase lets it choose among
  // (`phases.P.variants`); a task not named here chooses among all it offers.
  std::map<std::string, std::vector<std::string>> variants;
  const std::vector<std::string>* variants_of(const std::string& instance) const {
    auto it = variants.find(instance);
    return it == variants.end() ? nullptr : &it->second;
  }
};

enum class Need { Required, Optional };

class HEBBSIM_API Context {
 public:
  virtual ~Context();

  // ---- Who and when ----
  virtual const std::string& instance() const = 0;  // the plugin's name in the experiment
  virtual double rate_hz() const = 0;               // how often step() runs
  virtual const AttemptInfo& attempt() const = 0;
  // This plugin's own random stream, derived from the master seed and the instance name.
  virtual std::mt19937_64& rng() = 0;
  virtual const std::string& output_dir() const = 0;  // where the plugin may write files
  virtual void log(const std::string& message) = 0;

  // ---- Wiring, declared in configure() ----
  // A signal this plugin publishes (at most one publisher per signal), with its channels
  // when they are fixed already (publish must then match them). `where` (default: the
  // instance's line) is what errors point at.
  virtual void publishes(const std::string& signal, const Location& where = {},
                         const std::vector<Channel>& channels = {}) = 0;
  // A signal this plugin reads: a required one must have a publisher. With `channels`, the
  // layout it maps by name: the publisher's channels must be these, in this order (checked
  // at load, at the publisher's declaration: a missing, extra or reordered channel).
  virtual void reads(const std::string& signal, const Location& where = {},
                     Need need = Need::Required, const std::vector<Channel>& channels = {}) = 0;
  // Tasks: while this task is active, the protocol publishes `shared` (e.g. task.goal) as
  // a copy of `signal`, one of this task's own. All tasks sharing it have its channels.
  virtual void shares(const std::string& signal, const std::string& shared) = 0;
  // The signals, limited to what was declared (the bus refuses anything else).
  virtual Bus& bus() = 0;

  // ---- The world ----
  virtual bool has_world() const = 0;
  virtual const World& world() const = 0;  // throws when the experiment has no scene
  // The world to change: in configure() (add objects), a task's begin_attempt() (place
  // them) and an actuator's step() (command joints). Anywhere else it throws.
  virtual World& edit_world() = 0;

  // ---- The protocol ----
  // Tasks and arbiters: end the current attempt (after this tick); the first verdict stands.
  virtual void end_attempt(bool success, const std::string& reason) = 0;
  virtual void annotate(const std::string& column, const std::string& value) = 0;  // attempts.csv
  // Write `image` (PNG) as output_dir()/file with `overlay`'s boxes drawn, `scale` x larger.
  virtual void save_image(const std::string& file, const Image& image, const Overlay& overlay,
                          int scale) = 0;
  // Tasks, in configure(): the variants chosen among per attempt, by name (its targets, its
  // tasks). A phase may then restrict the choice to some of them (`variants: {INSTANCE:
  // [names]}`, checked against these at load; hebbsim/task.hpp's allowed_variants()).
  virtual void offers_variants(const std::vector<std::string>& names) = 0;
  // A figure or table for the report (hebbsim/figure.hpp), kept with the run; a later one
  // of the same name replaces it.
  virtual void add_figure(const Figure& figure) = 0;
  virtual void add_table(const ReportTable& table) = 0;
};

class HEBBSIM_API Plugin {
 public:
  virtual ~Plugin();
  // Once, while the world is being built: read parameters, declare signals, add objects.
  virtual void configure(const Params& /*params*/, Context& /*ctx*/) {}
  // Once, after every plugin is configured and the world is built. Plugins start in phase
  // order, with a bus commit after each kind: a network sees every sensor's channels.
  virtual void start(Context& /*ctx*/) {}
  // At every attempt, after the world was reset (tasks place their objects here).
  virtual void begin_attempt(Context& /*ctx*/) {}
  virtual void step(Context& ctx) = 0;
  virtual void end_attempt(bool /*success*/, Context& /*ctx*/) {}
  virtual void end_phase(Context& /*ctx*/) {}
  virtual void finish(Context& /*ctx*/) {}  // end of the run: write outputs
  // What this plugin adds to videos and snapshots; called between steps.
  virtual void draw_overlay(Overlay& /*overlay*/) const {}
};

}  // namespace hebbsim

#include <hebbsim/edge.hpp>
