// A small stand-in for the scheduler's attempt loop, for closed-loop task + teacher tests:
// plugins share one bus and one attempt (hebbsim::testing::TestContext), each has its own
// seeded stream, and the phases of one tick run in the scheduler's order (actuation,
// physics, tasks, teacher) with a commit after each; the teacher always acts.
#pragma once

#include <cstdint>
#include <functional>
#include <hebbsim/plugin.hpp>
#include <hebbsim/signals.hpp>
#include <hebbsim/testing.hpp>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "plugin_loader.hpp"

namespace hebbsim::testing {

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
  Loop(World& world, std::uint64_t seed, double rate_hz = 20.0)
      : root_(&world, "loop", seed, rate_hz), seed_(seed), rate_hz_(rate_hz) {}

  // Instances are configured in the order added; their kind decides when they step.
  Plugin& add(const std::string& plugin, const std::string& instance,
              const std::string& params_yaml) {
    PluginType lib = PluginLoader({HEBBSIM_BINARY_DIR "/plugins"}, {}).find(plugin);
    Entry e{lib.kind, lib.create(),
            std::make_unique<TestContext>(root_, instance, seed_ ^ fnv(instance), rate_hz_)};
    Params params(lib.parameters, parse_yaml_string(params_yaml, instance + ".yaml"), instance);
    e.plugin->configure(params, *e.ctx);
    if (lib.kind == Kind::Task) root_.attempt_info().tasks.push_back(instance);
    entries_.push_back(std::move(e));
    return *entries_.back().plugin;
  }

  void start() {
    for (int k = 0; k < kKinds; ++k) {
      for (Entry& e : entries_)
        if (static_cast<int>(e.kind) == k) e.plugin->start(*e.ctx);
      root_.commit();
    }
  }

  AttemptOutcome attempt(const std::function<void()>& reset,
                         const std::function<void(double)>& physics,
                         const std::function<void()>& actuate, double time_limit_s,
                         int watch_object = -1) {
    root_.next_attempt();
    root_.attempt_info().number = number_++;
    root_.attempt_info().time_limit_s = time_limit_s;
    stopped_ = false;
    reset();
    for (int k = 0; k < kKinds; ++k) {
      for (Entry& e : entries_)
        if (static_cast<int>(e.kind) == k) e.plugin->begin_attempt(*e.ctx);
      root_.commit();
    }
    AttemptOutcome out;
    const World& world = root_.world();
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    if (watch_object >= 0) start = world.object_pose(watch_object).translation();
    const double dt = 1.0 / rate_hz_;
    for (long tick = 1; !root_.ended() && !stopped_; ++tick) {
      actuate();
      physics(dt);
      root_.attempt_info().time_s = tick * dt;
      for (Kind kind : {Kind::Sensor, Kind::Task, Kind::Teacher, Kind::Network}) {
        for (Entry& e : entries_)
          if (e.kind == kind) e.plugin->step(*e.ctx);
        root_.commit();
      }
      if (const Signal* teacher = bus().find(signals::kTeacherCommand)) {
        bus().publish(signals::kArmCommand, *teacher);
        root_.commit();
      }
      if (on_tick) on_tick();
      if (watch_object >= 0 && out.first_motion_s < 0 &&
          (world.object_pose(watch_object).translation() - start).norm() > 0.005)
        out.first_motion_s = root_.attempt().time_s;
      if (!root_.ended() && root_.attempt().time_s >= time_limit_s + 1.0)
        root_.end_attempt(false, "loop: no task ended the attempt");
    }
    for (Entry& e : entries_) e.plugin->end_attempt(root_.success(), *e.ctx);
    root_.commit();
    out.success = root_.success();
    out.reason = root_.reason();
    out.duration_s = root_.attempt().time_s;
    for (auto& [k, v] : root_.annotations()) out.annotations[k] = v;
    return out;
  }

  Bus& bus() { return root_.signals(); }
  const AttemptInfo& attempt_info() { return root_.attempt(); }
  void stop() { stopped_ = true; }  // end the attempt after this tick, without a verdict
  std::function<void()> on_tick;    // called after every tick (tracing while debugging)

 private:
  struct Entry {
    Kind kind;
    std::shared_ptr<Plugin> plugin;
    std::unique_ptr<TestContext> ctx;
  };
  static std::uint64_t fnv(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
  }

  TestContext root_;
  std::vector<Entry> entries_;
  std::uint64_t seed_;
  double rate_hz_;
  int number_ = 0;
  bool stopped_ = false;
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
