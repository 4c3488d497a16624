#include "runner.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/bench.hpp"
#include "stats.hpp"

namespace fs = std::filesystem;

namespace hebbsim {

std::uint64_t plugin_seed(std::uint64_t master, const std::string& instance) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the name
  for (unsigned char c : instance) h = (h ^ c) * 1099511628211ull;
  std::uint64_t z = master ^ h;  // then one SplitMix64 round
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

namespace {

// What every plugin context of one run shares.
struct RunState {
  Bus bus;
  SimWorld* world = nullptr;
  AttemptInfo attempt;
  bool ended = false;
  bool success = false;
  std::string reason;
  std::vector<std::pair<std::string, std::string>> annotations;
  std::string out_dir;
  bool quiet = false;
};

class PluginContext : public Context {
 public:
  PluginContext(RunState& run, std::string instance, double rate_hz, std::uint64_t seed)
      : run_(run), instance_(std::move(instance)), rate_hz_(rate_hz), rng_(seed) {}

  Bus& bus() override { return run_.bus; }
  bool has_world() const override { return run_.world != nullptr; }
  World& world() override {
    if (!run_.world)
      throw std::runtime_error(instance_ + " needs a world, but the experiment has no scene");
    return *run_.world;
  }
  std::mt19937_64& rng() override { return rng_; }
  const AttemptInfo& attempt() const override { return run_.attempt; }
  const std::string& instance() const override { return instance_; }
  double rate_hz() const override { return rate_hz_; }
  const std::string& output_dir() const override { return run_.out_dir; }
  void end_attempt(bool success, const std::string& reason) override {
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
  void log(const std::string& message) override {
    if (!run_.quiet) std::cerr << "  " << instance_ << ": " << message << "\n";
  }

 private:
  RunState& run_;
  std::string instance_;
  double rate_hz_;
  std::mt19937_64 rng_;
};

struct Live {
  const PluginInstance* spec;
  std::shared_ptr<Plugin> plugin;
  std::unique_ptr<PluginContext> ctx;
  Kind kind() const { return spec->library.kind; }
};

std::string csv_escape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string num(double v) { return fmt::format("{:.6g}", v); }

// attempts.csv: fixed columns, then the tasks' annotations in order of first appearance.
// An annotation first seen after the header was written goes into `extra` as key=value.
class AttemptLog {
 public:
  explicit AttemptLog(const std::string& path) : out_(path, std::ios::trunc) {}

  void write(const AttemptInfo& a, bool success, const std::string& reason, double duration,
             double robot_from, double stopped_at,
             const std::vector<std::pair<std::string, std::string>>& annotations) {
    if (!header_written_) {
      for (const auto& [c, v] : annotations) columns_.push_back(c);
      out_ << "attempt,phase,index,success,reason,duration_s,takeover_s,robot_from_s,stopped_at_s";
      for (const auto& c : columns_) out_ << "," << csv_escape(c);
      out_ << ",extra\n";
      header_written_ = true;
    }
    out_ << a.number << "," << csv_escape(a.phase) << "," << a.index << "," << (success ? 1 : 0)
         << "," << csv_escape(reason) << "," << num(duration) << ","
         << (a.takeover_s < 0 ? "" : num(a.takeover_s)) << ","
         << (robot_from < 0 ? "" : num(robot_from)) << ","
         << (stopped_at < 0 ? "" : num(stopped_at));
    std::string extra;
    for (const auto& c : columns_) {
      std::string v;
      for (const auto& [k, val] : annotations)
        if (k == c) v = val;
      out_ << "," << csv_escape(v);
    }
    for (const auto& [k, v] : annotations)
      if (std::find(columns_.begin(), columns_.end(), k) == columns_.end())
        extra += (extra.empty() ? "" : ";") + k + "=" + v;
    out_ << "," << csv_escape(extra) << "\n";
    out_.flush();
  }

 private:
  std::ofstream out_;
  bool header_written_ = false;
  std::vector<std::string> columns_;
};

// trajectories.csv: joint angles (deg), palm position and object positions over time.
class TrajectoryLog {
 public:
  TrajectoryLog(const std::string& path, const SimWorld& world) : out_(path, std::ios::trunc) {
    out_ << "attempt,phase,t,actor";
    for (const auto& j : world.joint_names()) out_ << "," << j;
    out_ << ",hand_x,hand_y,hand_z";
    for (const auto& o : world.object_names()) out_ << "," << o << "_x," << o << "_y," << o << "_z";
    out_ << "\n";
  }
  void write(const AttemptInfo& a, const SimWorld& world) {
    out_ << a.number << "," << csv_escape(a.phase) << "," << num(a.time_s) << ","
         << (a.actor == Actor::Teacher ? "teacher" : "robot");
    for (size_t j = 0; j < world.joint_names().size(); ++j)
      out_ << "," << num(world.joint_angle(static_cast<int>(j)) * 180.0 / M_PI);
    Eigen::Vector3d h = world.hand_pose().translation();
    out_ << "," << num(h.x()) << "," << num(h.y()) << "," << num(h.z());
    for (size_t o = 0; o < world.object_names().size(); ++o) {
      Eigen::Vector3d p = world.object_pose(static_cast<int>(o)).translation();
      out_ << "," << num(p.x()) << "," << num(p.y()) << "," << num(p.z());
    }
    out_ << "\n";
  }
  void flush() { out_.flush(); }

 private:
  std::ofstream out_;
};

// The arm command layout of Table II, used when no teacher publishes one.
Signal default_arm_signal() {
  Signal s;
  const char* names[] = {"shoulder_pitch", "shoulder_roll", "elbow",
                         "wrist_prosup",   "wrist_pitch",   "wrist_yaw"};
  const int neurons[] = {45, 45, 45, 33, 33, 33};
  const double limit[] = {15, 15, 15, 15, 15, 20};
  for (int i = 0; i < 6; ++i)
    s.channels.push_back({names[i], -limit[i], limit[i], neurons[i], "deg/s"});
  s.values.assign(6, 0.0);
  return s;
}

}  // namespace

struct Session::Impl {
  const ExperimentSpec& spec;
  RunOptions options;
  RunState st;
  std::unique_ptr<SimWorld> world;
  std::vector<Live> live;
  double start_wall = seconds_now();
};

Session::Session(const ExperimentSpec& spec, RunOptions options)
    : impl_(new Impl{spec, std::move(options), {}, {}, {}}) {
  RunState& st = impl_->st;
  st.out_dir = impl_->options.out_dir;
  st.quiet = !impl_->options.progress;
  if (!spec.scene.empty()) impl_->world = make_world(spec.scene);
  st.world = impl_->world.get();
  auto& live = impl_->live;
  for (const PluginInstance& p : spec.plugins)
    live.push_back(
        {&p, p.library.create(),
         std::make_unique<PluginContext>(st, p.name, p.rate_hz, plugin_seed(spec.seed, p.name))});
  for (Live& l : live) l.plugin->configure(l.spec->params, *l.ctx);
  if (st.world) impl_->world->build();
  for (int k = 0; k <= static_cast<int>(Kind::Network); ++k) {
    for (Live& l : live)
      if (static_cast<int>(l.kind()) == k) l.plugin->start(*l.ctx);
    st.bus.commit();
  }
}

Session::~Session() = default;

SimWorld* Session::world() { return impl_->world.get(); }

namespace {

// A fresh attempt: its description, the world's reset, every plugin's begin_attempt.
void begin_attempt(RunState& st, std::vector<Live>& live, SimWorld* world, const PhaseSpec& phase,
                   int phase_index, int index, int number) {
  st.attempt = AttemptInfo{};
  st.attempt.phase = phase.name;
  st.attempt.phase_index = phase_index;
  st.attempt.index = index;
  st.attempt.number = number;
  st.attempt.learn = phase.learn;
  st.attempt.takeover_s = phase.takeover_s;
  st.attempt.hypothesis = phase.hypothesis;
  st.attempt.time_limit_s = phase.time_limit_s;
  st.attempt.tasks = phase.tasks;
  st.ended = false;
  st.success = false;
  st.reason.clear();
  st.annotations.clear();
  if (world) world->reset();
  for (int k = 0; k <= static_cast<int>(Kind::Network); ++k) {
    for (Live& l : live)
      if (static_cast<int>(l.kind()) == k) l.plugin->begin_attempt(*l.ctx);
    st.bus.commit();
  }
}

}  // namespace

void Session::preview(int number) {
  if (impl_->spec.phases.empty()) return;
  for (int i = 0; i <= number; ++i)
    begin_attempt(impl_->st, impl_->live, impl_->world.get(), impl_->spec.phases[0], 0, i, i);
}

RunResult Session::run() {
  const ExperimentSpec& spec = impl_->spec;
  const RunOptions& options = impl_->options;
  RunState& st = impl_->st;
  auto& world = impl_->world;
  auto& live = impl_->live;
  const double start_wall = impl_->start_wall;
  const double dt = 1.0 / spec.physics_hz;
  const long long control_period = std::llround(spec.physics_hz / spec.control_hz);
  const long long record_period = std::llround(spec.physics_hz / spec.record_hz);
  const double stop_grace_s = 5.0;  // a stopped robot whose task does not decide fails after this

  AttemptLog attempts(options.out_dir + "/attempts.csv");
  std::unique_ptr<TrajectoryLog> trajectories;
  if (world)
    trajectories = std::make_unique<TrajectoryLog>(options.out_dir + "/trajectories.csv", *world);

  RunResult result;
  int number = 0;
  for (size_t pi = 0; pi < spec.phases.size(); ++pi) {
    const PhaseSpec& phase = spec.phases[pi];
    PhaseResult pr{phase.name, 0, 0};
    for (int i = 0; i < phase.attempts; ++i) {
      begin_attempt(st, live, world.get(), phase, static_cast<int>(pi), i, number++);

      long long tick = 0, world_tick = 0;
      double robot_from = -1, stopped_at = -1;
      auto flush = [&] {
        if (!world || world_tick == tick) return;
        world->step(static_cast<double>(tick - world_tick) * dt);
        world_tick = tick;
        std::string bad = world->health();
        if (!bad.empty() && !st.ended) {
          st.ended = true;
          st.success = false;
          st.reason = "physics: " + bad;
        }
      };
      // Step every plugin of `kind` due at `at`; true when one ran.
      auto run_kind = [&](Kind kind, long long at) {
        bool any = false;
        for (Live& l : live) {
          if (l.kind() != kind || at % l.spec->period_ticks != 0) continue;
          if (kind == Kind::Task && !st.attempt.task_active(l.spec->name)) continue;
          if (!any) flush();
          any = true;
          l.plugin->step(*l.ctx);
        }
        if (any) st.bus.commit();
      };
      const long long limit_ticks = std::llround(phase.time_limit_s * spec.physics_hz);
      while (!st.ended) {
        st.attempt.time_s = static_cast<double>(tick) * dt;
        run_kind(Kind::Actuator, tick);
        ++tick;  // physics: advanced lazily by flush()
        st.attempt.time_s = static_cast<double>(tick) * dt;
        run_kind(Kind::Sensor, tick);
        run_kind(Kind::Task, tick);
        run_kind(Kind::Teacher, tick);
        run_kind(Kind::Network, tick);
        if (tick % control_period == 0) {
          // The actuation manager: the teacher until takeover, then the network until it stops.
          AttemptInfo& a = st.attempt;
          if (a.actor == Actor::Teacher && a.takeover_s >= 0 && a.time_s + 1e-12 >= a.takeover_s) {
            a.actor = Actor::Robot;
            robot_from = a.time_s;
          }
          const Signal* teacher = st.bus.find(signals::kTeacherCommand);
          Signal cmd = teacher ? *teacher : default_arm_signal();
          if (a.actor == Actor::Robot) {
            const Signal* net = st.bus.find(signals::kNetworkCommand);
            const Signal* stop = st.bus.find(signals::kNetworkStop);
            if (!a.stopped && (!net || (stop && !stop->values.empty() && stop->values[0] > 0.5))) {
              a.stopped = true;
              stopped_at = a.time_s;
            }
            if (a.stopped || !net)
              std::fill(cmd.values.begin(), cmd.values.end(), 0.0);
            else
              cmd.values = net->values;
          }
          st.bus.publish(signals::kArmCommand, std::move(cmd));
          st.bus.commit();
          if (!options.observers.empty()) {
            flush();
            TickView view{st.attempt, st.bus, world.get()};
            for (RunObserver* o : options.observers) o->on_control_tick(view);
          }
          if (a.stopped && a.time_s - stopped_at > stop_grace_s && !st.ended) {
            st.ended = true;
            st.reason = "robot stopped; the task did not succeed";
          }
        }
        if (trajectories && tick % record_period == 0) {
          flush();
          trajectories->write(st.attempt, *world);
        }
        if (!st.ended && tick >= limit_ticks) {
          st.ended = true;
          st.reason = "time limit";
        }
      }
      flush();
      const double duration = st.attempt.time_s;
      for (Live& l : live)
        if (l.kind() != Kind::Task || st.attempt.task_active(l.spec->name))
          l.plugin->end_attempt(st.success, *l.ctx);
      st.bus.commit();
      attempts.write(st.attempt, st.success, st.reason, duration, robot_from, stopped_at,
                     st.annotations);
      if (trajectories) trajectories->flush();
      AttemptResult ar{st.attempt, st.success, st.reason, duration};
      for (RunObserver* o : options.observers) o->on_attempt_end(ar, world.get());
      result.simulated_s += duration;
      ++pr.attempts;
      pr.successes += st.success ? 1 : 0;
      if (options.progress)
        std::cerr << fmt::format("[{} {}/{}] {} ({}, {:.1f} s)  {}/{} so far\n", phase.name, i + 1,
                                 phase.attempts, st.success ? "success" : "failure", st.reason,
                                 duration, pr.successes, pr.attempts);
    }
    for (Live& l : live) l.plugin->end_phase(*l.ctx);
    result.phases.push_back(pr);
  }
  for (Live& l : live) l.plugin->finish(*l.ctx);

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
  result.wall_s = seconds_now() - start_wall;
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

}  // namespace hebbsim
