// The plugin contract. A plugin is one class deriving from hebbsim::Plugin, registered
// with HEBBSIM_PLUGIN in one shared library. The scheduler calls it in the phase of its
// kind, at its rate; it talks to the rest of the experiment through the Context.
#pragma once

#include <boost/dll/alias.hpp>
#include <cstddef>
#include <hebbsim/bus.hpp>
#include <hebbsim/params.hpp>
#include <hebbsim/world.hpp>
#include <random>
#include <string>
#include <vector>

namespace hebbsim {

// Bumped whenever Plugin, Context or anything they expose changes layout or meaning.
inline constexpr int kApiVersion = 1;

// The kinds, in the order their phases run inside one control tick (after the
// actuators and physics): sensor, task, teacher, network; then the core arbitrates.
enum class Kind { Actuator = 0, Sensor = 1, Task = 2, Teacher = 3, Network = 4 };
const char* to_string(Kind kind);

enum class Actor { Teacher, Robot };

// What the current attempt is, as the protocol declares it.
struct AttemptInfo {
  std::string phase;  // the protocol phase, e.g. "train", "test_4s"
  int phase_index = 0;
  int index = 0;            // attempt number inside the phase, from 0
  int number = 0;           // attempt number over the whole run, from 0
  bool learn = false;       // the phase learns (only while the teacher acts)
  double takeover_s = -1;   // robot acts from here on; < 0: the teacher acts throughout
  bool hypothesis = false;  // hypothesis labels are given to the network
  double time_limit_s = 0;
  Actor actor = Actor::Teacher;  // who acts now
  bool stopped = false;          // the robot was told to stop (network stop signal)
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
};

class Context {
 public:
  virtual ~Context() = default;

  virtual Bus& bus() = 0;
  virtual bool has_world() const = 0;
  virtual World& world() = 0;  // throws when the experiment has no scene
  // This plugin's own random stream, derived from the master seed and the instance name.
  virtual std::mt19937_64& rng() = 0;
  virtual const AttemptInfo& attempt() const = 0;
  virtual const std::string& instance() const = 0;    // the plugin's name in the experiment
  virtual double rate_hz() const = 0;                 // how often step() runs
  virtual const std::string& output_dir() const = 0;  // where the plugin may write files

  // Tasks: end the current attempt (after this tick), and add columns to attempts.csv.
  virtual void end_attempt(bool success, const std::string& reason) = 0;
  virtual void annotate(const std::string& column, const std::string& value) = 0;

  virtual void log(const std::string& message) = 0;
};

class Plugin {
 public:
  virtual ~Plugin() = default;
  // Once, while the world is being built: read parameters, add objects.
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
};

// ---- The C-compatible edge, checked before any C++ object crosses it ----
struct PluginInfo {
  int api_version;
  const char* compiler;      // compiler and standard library the plugin was built with
  std::size_t plugin_size;   // sizeof(Plugin) as the plugin saw it
  std::size_t context_size;  // sizeof(Context)
  int kind;                  // Kind
  const char* name;
  const char* description;
  Plugin* (*create)();
  void (*destroy)(Plugin*);
  std::vector<ParamSpec> (*parameters)();
};

}  // namespace hebbsim

#define HEBBSIM_STRINGIFY2(x) #x
#define HEBBSIM_STRINGIFY(x) HEBBSIM_STRINGIFY2(x)
#if defined(__clang__)
#define HEBBSIM_COMPILER "clang " __clang_version__
#elif defined(__GNUC__)
#define HEBBSIM_COMPILER "gcc " __VERSION__
#else
#define HEBBSIM_COMPILER "unknown"
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define HEBBSIM_STDLIB "libstdc++ cxx11-abi=" HEBBSIM_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#else
#define HEBBSIM_STDLIB "other"
#endif

// Register `Class` (with a static `std::vector<hebbsim::ParamSpec> parameters()`) as the
// plugin of this library. KIND is a hebbsim::Kind enumerator name, e.g. Sensor.
#define HEBBSIM_PLUGIN(Class, KIND, NAME, DESCRIPTION)      \
  namespace hebbsim_registration {                          \
  const ::hebbsim::PluginInfo* info() {                     \
    static const ::hebbsim::PluginInfo plugin_info{         \
        ::hebbsim::kApiVersion,                             \
        HEBBSIM_COMPILER " / " HEBBSIM_STDLIB,              \
        sizeof(::hebbsim::Plugin),                          \
        sizeof(::hebbsim::Context),                         \
        static_cast<int>(::hebbsim::Kind::KIND),            \
        NAME,                                               \
        DESCRIPTION,                                        \
        []() -> ::hebbsim::Plugin* { return new Class(); }, \
        [](::hebbsim::Plugin* p) { delete p; },             \
        []() { return Class::parameters(); }};              \
    return &plugin_info;                                    \
  }                                                         \
  }                                                         \
  BOOST_DLL_ALIAS(hebbsim_registration::info, hebbsim_plugin_info)
