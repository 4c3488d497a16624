// A small stand-in for the scheduler's attempt loop, for closed-loop task + teacher tests:
// plugins share one bus and one attempt, each has its own seeded stream, and the phases of
// one tick run in the scheduler's order (actuation, physics, tasks, teacher) with a bus
// commit after each.
#pragma once

#include "plugin_loader.hpp"

#include <hebbsim/plugin.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hebbsim::testing {

struct LoopState {
  Bus bus;
  World* world = nullptr;
  AttemptInfo attempt;
  bool ended = false;
  bool success = false;
  std::string reason;
  std::vector<std::pair<std::string, std::string>> annotations;
};

class LoopContext : public Context {
 public:
  LoopContext(LoopState& state, std::string instance, std::uint64_t seed, double rate_hz)
      : state_(state), instance_(std::move(instance)), rng_(seed), rate_hz_(rate_hz) {}
  Bus& bus() override { return state_.bus; }
  bool has_world() const override { return state_.world != nullptr; }
  World& world() override { return *state_.world; }
  std::mt19937_64& rng() override { return rng_; }
  const AttemptInfo& attempt() const override { return state_.attempt; }
  const std::string& instance() const override { return instance_; }
  double rate_hz() const override { return rate_hz_; }
  const std::string& output_dir() const override { return out_; }
  void end_attempt(bool success, const std::string& reason) override {
    if (state_.ended) return;
    state_.ended = true;
    state_.success = success;
    state_.reason = reason;
  }
  void annotate(const std::string& column, const std::string& value) override {
    state_.annotations.emplace_back(column, value);
  }
  void log(const std::string&) override {}

 private:
  LoopState& state_;
  std::string instance_;
  std::mt19937_64 rng_;
  double rate_hz_;
  std::string out_ = ".";
};

struct AttemptOutcome {
  bool success = false;
  std::string reason;
  double duration_s = 0;
  double first_motion_s = -1;  // when the task's first object moved more than 5 mm
  std::map<std::string, std::string> annotations;
};

// Loads plugins by name, configures them against `world`, and runs attempts.
// `physics(dt)` advances the world; `actuate()` applies arm.command to the world.
class Loop {
 public:
  Loop(World& world, std::uint64_t seed, double rate_hz = 20.0) : seed_(seed), rate_hz_(rate_hz) {
    state_.world = &world;
  }

  // Instances are configured in the order added; their kind decides when they step.
  Plugin& add(const std::string& plugin, const std::string& instance, const std::string& params_yaml) {
    PluginLibrary lib = PluginLoader({HEBBSIM_BINARY_DIR "/plugins"}, {}).find(plugin);
    Entry e{lib.kind, lib.create(),
            std::make_unique<LoopContext>(state_, instance, seed_ ^ fnv(instance), rate_hz_)};
    Params params(lib.parameters, parse_yaml_string(params_yaml, instance + ".yaml"), instance);
    e.plugin->configure(params, *e.ctx);
    if (lib.kind == Kind::Task) state_.attempt.tasks.push_back(instance);
    entries_.push_back(std::move(e));
    return *entries_.back().plugin;
  }

  void start() {
    for (int k = 0; k <= static_cast<int>(Kind::Network); ++k) {
      for (Entry& e : entries_)
        if (static_cast<int>(e.kind) == k) e.plugin->start(*e.ctx);
      state_.bus.commit();
    }
  }

  AttemptOutcome attempt(const std::function<void()>& reset, const std::function<void(double)>& physics,
                         const std::function<void()>& actuate, double time_limit_s, int watch_object = -1) {
    const std::vector<std::string> tasks = state_.attempt.tasks;
    state_.attempt = AttemptInfo{};
    state_.attempt.tasks = tasks;
    state_.attempt.number = number_++;
    state_.attempt.time_limit_s = time_limit_s;
    state_.ended = false;
    state_.annotations.clear();
    reset();
    for (int k = 0; k <= static_cast<int>(Kind::Network); ++k) {
      for (Entry& e : entries_)
        if (static_cast<int>(e.kind) == k) e.plugin->begin_attempt(*e.ctx);
      state_.bus.commit();
    }
    AttemptOutcome out;
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    if (watch_object >= 0) start = state_.world->object_pose(watch_object).translation();
    const double dt = 1.0 / rate_hz_;
    for (long tick = 1; !state_.ended; ++tick) {
      actuate();
      physics(dt);
      state_.attempt.time_s = tick * dt;
      for (Kind kind : {Kind::Sensor, Kind::Task, Kind::Teacher, Kind::Network}) {
        for (Entry& e : entries_)
          if (e.kind == kind) e.plugin->step(*e.ctx);
        state_.bus.commit();
      }
      if (const Signal* teacher = state_.bus.find(signals::kTeacherCommand)) {
        state_.bus.publish(signals::kArmCommand, *teacher);
        state_.bus.commit();
      }
      if (on_tick) on_tick();
      if (watch_object >= 0 && out.first_motion_s < 0 &&
          (state_.world->object_pose(watch_object).translation() - start).norm() > 0.005)
        out.first_motion_s = state_.attempt.time_s;
      if (!state_.ended && state_.attempt.time_s >= time_limit_s + 1.0) {
        state_.ended = true;
        state_.reason = "loop: no task ended the attempt";
      }
    }
    for (Entry& e : entries_) e.plugin->end_attempt(state_.success, *e.ctx);
    state_.bus.commit();
    out.success = state_.success;
    out.reason = state_.reason;
    out.duration_s = state_.attempt.time_s;
    for (auto& [k, v] : state_.annotations) out.annotations[k] = v;
    return out;
  }

  LoopState& state() { return state_; }
  std::function<void()> on_tick;  // called after every tick (tracing while debugging)

 private:
  struct Entry {
    Kind kind;
    std::shared_ptr<Plugin> plugin;
    std::unique_ptr<LoopContext> ctx;
  };
  static std::uint64_t fnv(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
  }

  LoopState state_;
  std::vector<Entry> entries_;
  std::uint64_t seed_;
  double rate_hz_;
  int number_ = 0;
};

// arm.command (deg/s, Table II order) straight onto the world's joints: what the
// joint_velocity actuator does, without its own limits.
inline void apply_arm_command(World& world, const Bus& bus) {
  static const char* joints[] = {"shoulder_pitch", "shoulder_roll", "elbow",
                                 "wrist_prosup",   "wrist_pitch",   "wrist_yaw"};
  const Signal* cmd = bus.find(signals::kArmCommand);
  for (int i = 0; i < 6; ++i)
    world.command_velocity(world.joint_index(joints[i]), cmd ? cmd->values[i] * M_PI / 180 : 0.0);
}

}  // namespace hebbsim::testing
