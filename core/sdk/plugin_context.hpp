// The Context the scheduler gives each plugin instance: its declarations (the wiring), a
// bus handle limited to them, the world as its kind and hook may see it, the protocol's
// attempt and verdict. And Live, one instance with its hooks called under one error rule.
// Private to libhebbsim: the one Context of every run and of the test kit.
#pragma once

#include <hebbsim/plugin.hpp>
#include <hebbsim/scheduler.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hebbsim {

// Which hook a plugin is in: what it may change depends on it.
enum class Stage {
  Configure,
  Start,
  BeginAttempt,
  Step,
  EndAttempt,
  EndPhase,
  Finish,
  DrawOverlay
};
inline const char* to_string(Stage s) {
  switch (s) {
    case Stage::Configure:
      return "configure";
    case Stage::Start:
      return "start";
    case Stage::BeginAttempt:
      return "begin_attempt";
    case Stage::Step:
      return "step";
    case Stage::EndAttempt:
      return "end_attempt";
    case Stage::EndPhase:
      return "end_phase";
    case Stage::Finish:
      return "finish";
    case Stage::DrawOverlay:
      return "draw_overlay";
  }
  return "?";
}

// What every plugin context of one run shares.
struct RunState {
  Bus bus;  // unrestricted: the host's
  SchedulerWorld* world = nullptr;
  World* view = nullptr;  // what plugins see: the world, or its profiled view
  AttemptInfo attempt;
  long long tick = 0;  // physics ticks into the attempt
  bool ended = false;
  bool success = false;
  std::string reason;
  std::vector<std::pair<std::string, std::string>> annotations;
  std::string out_dir;
  Scheduler::Host* host = nullptr;
};

class PluginContext : public Context {
 public:
  PluginContext(RunState& run, const ScheduledPlugin& instance, std::uint64_t seed,
                PluginWiring& wiring)
      : run_(run),
        instance_(instance),
        rng_(seed),
        wiring_(wiring),
        ports_{label(), {}, {}},
        bus_(run.bus.client(&ports_)) {}

  std::string label() const {
    return "plugin instance '" + instance_.name + "' (" + instance_.plugin + ")";
  }
  // Where the run is, for errors: the hook, and in an attempt its phase, number and tick.
  std::string when() const {
    std::string w = "in " + std::string(to_string(stage)) + "()";
    const AttemptInfo& a = run_.attempt;
    if (stage == Stage::BeginAttempt || stage == Stage::Step || stage == Stage::EndAttempt ||
        stage == Stage::DrawOverlay)
      w += " (phase '" + a.phase + "', attempt " + std::to_string(a.index) + ", run attempt " +
           std::to_string(a.number) + ", tick " + std::to_string(run_.tick) + ")";
    else if (stage == Stage::EndPhase)
      w += " (phase '" + a.phase + "')";
    return w;
  }
  Stage stage = Stage::Configure;

  const std::string& instance() const override { return instance_.name; }
  double rate_hz() const override { return instance_.rate_hz; }
  const AttemptInfo& attempt() const override { return run_.attempt; }
  std::mt19937_64& rng() override { return rng_; }
  const std::string& output_dir() const override { return run_.out_dir; }
  void log(const std::string& message) override { run_.host->log(instance_, message); }

  void publishes(const std::string& signal, const Location& where,
                 const std::vector<Channel>& channels) override {
    declaring("publishes");
    wiring_.publishes.push_back({signal, located(where), Need::Required, channels});
    ports_.publishes.insert(signal);
  }
  void reads(const std::string& signal, const Location& where, Need need,
             const std::vector<Channel>& channels) override {
    declaring("reads");
    wiring_.reads.push_back({signal, located(where), need, channels});
    ports_.reads.insert(signal);
  }
  void shares(const std::string& signal, const std::string& shared) override {
    declaring("shares");
    if (instance_.kind != Kind::Task)
      throw std::logic_error(label() + " shares '" + signal + "': only tasks share signals");
    if (!ports_.publishes.count(signal))
      throw std::logic_error(label() + " shares '" + signal + "', which it does not publish");
    wiring_.shares.emplace_back(signal, shared);
  }
  Bus& bus() override { return bus_; }

  bool has_world() const override { return run_.world != nullptr; }
  const World& world() const override {
    if (!run_.world)
      throw std::runtime_error(instance_.name + " needs a world, but the experiment has no scene");
    if (stage == Stage::Configure || stage == Stage::Start) wiring_.uses_world = true;
    return run_.view ? *run_.view : *run_.world;
  }
  World& edit_world() override {
    const Kind kind = instance_.kind;
    const bool allowed = stage == Stage::Configure ||
                         (stage == Stage::BeginAttempt && kind == Kind::Task) ||
                         (stage == Stage::Step && kind == Kind::Actuator);
    if (!allowed)
      throw std::logic_error(label() + " may not change the world in " + to_string(stage) +
                             "(): objects are added in configure(), placed by tasks in "
                             "begin_attempt(), and joints commanded by actuators in step()");
    static_cast<const PluginContext*>(this)->world();
    return run_.view ? *run_.view : *run_.world;
  }

  void end_attempt(bool success, const std::string& reason) override {
    const Kind kind = instance_.kind;
    if (kind != Kind::Task && kind != Kind::Arbiter)
      throw std::logic_error(label() + " may not end an attempt: only tasks and arbiters do");
    if (run_.ended) return;  // the first verdict stands
    run_.ended = true;
    run_.success = success;
    run_.reason = reason;
  }
  void annotate(const std::string& column, const std::string& value) override {
    for (auto& [c, v] : run_.annotations)
      if (c == column) {
        v = value;
        return;
      }
    run_.annotations.emplace_back(column, value);
  }
  void save_image(const std::string& file, const Image& image, const Overlay& overlay,
                  int scale) override {
    plain_name(file, "save_image");
    run_.host->save_image(instance_, file, image, overlay, scale);
  }
  void add_figure(const Figure& figure) override {
    plain_name(figure.name, "add_figure");
    run_.host->add_figure(instance_, figure);
  }
  void add_table(const ReportTable& table) override {
    plain_name(table.name, "add_table");
    run_.host->add_table(instance_, table);
  }
  void offers_variants(const std::vector<std::string>& names) override {
    declaring("offers");
    if (instance_.kind != Kind::Task)
      throw std::logic_error(label() + " offers variants: only tasks choose among variants");
    wiring_.variants = names;
  }

 private:
  void plain_name(const std::string& name, const char* what) const {
    if (name.empty() || name.find('/') != std::string::npos || name[0] == '.')
      throw std::invalid_argument(label() + ": " + what + " takes a plain file name, not '" + name +
                                  "'");
  }
  void declaring(const char* what) const {
    if (stage != Stage::Configure)
      throw std::logic_error(label() + " " + what + " a signal in " + to_string(stage) +
                             "(): signals are declared in configure()");
  }
  Location located(const Location& where) const {
    return where.file.empty() ? instance_.where : where;
  }

  RunState& run_;
  const ScheduledPlugin& instance_;
  std::mt19937_64 rng_;
  PluginWiring& wiring_;
  BusPorts ports_;
  Bus bus_;
};

struct Live {
  const ScheduledPlugin* spec;
  std::shared_ptr<Plugin> plugin;
  std::unique_ptr<PluginContext> ctx;
  Kind kind() const { return spec->kind; }

  // Calls a hook: errors name the plugin, the hook and where the run is (configuration
  // errors pass as they are). Whatever a plugin throws stops the run, never the process.
  template <class F>
  void call(Stage stage, F&& hook) {
    ctx->stage = stage;
    try {
      hook();
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      throw std::runtime_error(ctx->label() + " " + ctx->when() + ": " + e.what());
    } catch (...) {
      throw std::runtime_error(ctx->label() + " threw a non-standard exception " + ctx->when());
    }
  }
};

}  // namespace hebbsim
