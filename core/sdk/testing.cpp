#include <algorithm>
#include <cmath>
#include <hebbsim/testing.hpp>
#include <iostream>
#include <stdexcept>

namespace hebbsim::testing {

FakeWorld::FakeWorld() {
  joints_ = {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
             "wrist_prosup",   "wrist_pitch",   "wrist_yaw",    "neck_pitch",
             "neck_roll",      "neck_yaw",      "eyes_tilt",    "eyes_pan"};
  angles_.assign(joints_.size(), 0.0);
  commanded_.assign(joints_.size(), 0.0);
  limits_.assign(joints_.size(), {-3.2, 3.2});
  jacobian_ = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(joints_.size()));
  CameraSpec eye;
  eye.name = "left_eye";
  add_camera(eye, Eigen::Isometry3d::Identity());
}

int FakeWorld::joint_index(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i] == name) return static_cast<int>(i);
  throw std::invalid_argument("unknown joint '" + name + "'");
}

void FakeWorld::set_joint_angle(const std::string& joint, double rad) {
  angles_[joint_index(joint)] = rad;
}

void FakeWorld::set_joint_limits(const std::string& joint, double lower, double upper) {
  limits_[joint_index(joint)] = {lower, upper};
}

void FakeWorld::add_camera(const CameraSpec& spec, const Eigen::Isometry3d& pose) {
  cameras_.push_back(spec);
  camera_poses_[spec.name] = pose;
  Image black;
  black.width = spec.width;
  black.height = spec.height;
  black.rgb.assign(3 * static_cast<size_t>(spec.width) * spec.height, 0);
  images_[spec.name] = std::move(black);
}

void FakeWorld::set_image(const std::string& camera, Image image) {
  if (!images_.count(camera)) throw std::invalid_argument("no camera '" + camera + "'");
  images_[camera] = std::move(image);
}

int FakeWorld::add_object(const ObjectSpec& spec) {
  objects_.push_back(spec);
  poses_.push_back(spec.pose);
  return static_cast<int>(objects_.size()) - 1;
}

Eigen::MatrixXd FakeWorld::hand_jacobian(const std::vector<int>& joints) const {
  Eigen::MatrixXd j(6, static_cast<Eigen::Index>(joints.size()));
  for (size_t i = 0; i < joints.size(); ++i)
    j.col(static_cast<Eigen::Index>(i)) = jacobian_.col(joints[i]);
  return j;
}

Eigen::Isometry3d FakeWorld::camera_pose(const std::string& camera) const {
  auto it = camera_poses_.find(camera);
  if (it == camera_poses_.end()) throw std::invalid_argument("no camera '" + camera + "'");
  return it->second;
}

std::vector<std::string> FakeWorld::object_names() const {
  std::vector<std::string> names;
  for (const ObjectSpec& o : objects_) names.push_back(o.name);
  return names;
}

std::vector<Visual> FakeWorld::visuals() const {
  std::vector<Visual> out;
  for (size_t i = 0; i < objects_.size(); ++i)
    out.push_back({objects_[i].shape, objects_[i].size, objects_[i].rgba, poses_[i]});
  return out;
}

const Image& FakeWorld::render(const std::string& camera) const {
  auto it = images_.find(camera);
  if (it == images_.end()) throw std::invalid_argument("no camera '" + camera + "'");
  return it->second;
}

void FakeWorld::reset() {
  for (size_t i = 0; i < objects_.size(); ++i) poses_[i] = objects_[i].pose;
  commanded_.assign(joints_.size(), 0.0);
  time_ = 0;
}

// ---- TestRun ----

namespace {

// The test's inputs, as the plugin that would publish them: declared in configure(),
// published in start() (as an actuator: before every other kind starts).
class Inputs : public Plugin {
 public:
  std::vector<std::pair<std::string, Signal>> signals;
  void configure(const Params&, Context& ctx) override {
    for (const auto& [name, signal] : signals) ctx.publishes(name, {}, signal.channels);
  }
  void start(Context& ctx) override {
    for (const auto& [name, signal] : signals) ctx.bus().publish(name, signal);
  }
  void step(Context&) override {}
};

const Location kTest{"<test>", 0, 0};

}  // namespace

struct TestRun::Impl : Scheduler::Host {
  SchedulerWorld* world;
  RunSettings settings;
  std::vector<ScheduledPlugin> plugins;
  std::shared_ptr<Inputs> inputs;
  std::vector<PhaseSpec> phases{PhaseSpec{}};
  std::unique_ptr<Scheduler> scheduler;
  std::map<std::string, std::vector<std::string>> logs;
  std::vector<SavedImage> saved;
  std::vector<Figure> figures;
  std::vector<ReportTable> tables;
  // Where the attempts are: the phase of the last one, attempts begun per phase, in all.
  size_t phase = 0;
  std::vector<int> begun;
  int number = 0;

  void log(const ScheduledPlugin& plugin, const std::string& message) override {
    logs[plugin.name].push_back(message);
    if (settings.verbose) std::cerr << plugin.name << ": " << message << "\n";
  }
  void save_image(const ScheduledPlugin& plugin, const std::string& file, const Image& image,
                  const Overlay& overlay, int scale) override {
    saved.push_back({plugin.name, file, image, overlay, scale});
  }
  void add_figure(const ScheduledPlugin&, const Figure& figure) override {
    figures.push_back(figure);
  }
  void add_table(const ScheduledPlugin&, const ReportTable& table) override {
    tables.push_back(table);
  }
  Scheduler& started() const {
    if (!scheduler) throw std::logic_error("testing::TestRun: call start() first");
    return *scheduler;
  }
  Attempt outcome() const {
    const Scheduler& s = *scheduler;
    const Scheduler::Outcome o = s.outcome();
    return {s.success(), s.reason(), o.duration_s, o.robot_from_s, o.stopped_at_s, s.annotations()};
  }
};

TestRun::TestRun(SchedulerWorld* world, RunSettings settings) : impl_(std::make_unique<Impl>()) {
  impl_->world = world;
  impl_->settings = std::move(settings);
}

TestRun::~TestRun() = default;

Plugin& TestRun::add(const std::string& instance, Kind kind, std::shared_ptr<Plugin> plugin,
                     Params params, double rate_hz, const std::string& type) {
  Impl& im = *impl_;
  if (im.scheduler) throw std::logic_error("testing::TestRun: add plugins before start()");
  const double rate = rate_hz > 0 ? rate_hz : im.settings.control_hz;
  const double period = im.settings.physics_hz / rate;
  if (std::abs(period - std::round(period)) > 1e-9 || period < 1)
    throw std::invalid_argument("testing::TestRun: " + instance + "'s rate " +
                                std::to_string(rate) + " Hz does not divide the physics rate");
  Plugin& p = *plugin;
  im.plugins.push_back({instance, type, kind, std::move(plugin), std::move(params), rate,
                        std::llround(period), kTest});
  return p;
}

void TestRun::input(const std::string& signal, Signal initial) {
  Impl& im = *impl_;
  if (!im.inputs) {
    im.inputs = std::make_shared<Inputs>();
    add("test inputs", Kind::Actuator, im.inputs, Params(), 0, "the test");
  }
  im.inputs->signals.emplace_back(signal, std::move(initial));
}

void TestRun::set_phases(std::vector<PhaseSpec> phases) {
  if (phases.empty()) throw std::invalid_argument("testing::TestRun: give at least one phase");
  impl_->phases = std::move(phases);
}

void TestRun::start() {
  Impl& im = *impl_;
  if (im.scheduler) throw std::logic_error("testing::TestRun: start() twice");
  // As an experiment file: plugins in phase order (stable), a phase without tasks runs all.
  std::stable_sort(im.plugins.begin(), im.plugins.end(),
                   [](const ScheduledPlugin& a, const ScheduledPlugin& b) {
                     return static_cast<int>(a.kind) < static_cast<int>(b.kind);
                   });
  for (PhaseSpec& phase : im.phases)
    if (phase.tasks.empty())
      for (const ScheduledPlugin& p : im.plugins)
        if (p.kind == Kind::Task) phase.tasks.push_back(p.name);
  im.begun.assign(im.phases.size(), 0);
  const RunSettings& s = im.settings;
  im.scheduler = std::make_unique<Scheduler>(
      Scheduler::Settings{s.seed, s.physics_hz, s.control_hz, s.output_dir}, im.world,
      std::move(im.plugins), im.phases, im);
  im.scheduler->configure();
  im.scheduler->start();
}

void TestRun::begin(const std::string& phase) {
  Impl& im = *impl_;
  Scheduler& s = im.started();
  if (!phase.empty()) {
    auto it = std::find_if(im.phases.begin(), im.phases.end(),
                           [&](const PhaseSpec& p) { return p.name == phase; });
    if (it == im.phases.end())
      throw std::invalid_argument("testing::TestRun: no phase '" + phase + "'");
    im.phase = static_cast<size_t>(it - im.phases.begin());
  }
  s.begin_attempt(im.phases[im.phase], static_cast<int>(im.phase), im.begun[im.phase]++,
                  im.number++);
}

bool TestRun::tick(int n) {
  Scheduler& s = impl_->started();
  for (int i = 0; i < n; ++i)
    if (!s.tick(impl_->phases[impl_->phase])) return false;
  return !s.ended();
}

bool TestRun::run_for(double seconds) {
  return tick(static_cast<int>(std::llround(seconds * impl_->settings.physics_hz)));
}

void TestRun::decide(bool success, const std::string& reason) {
  impl_->started().decide(success, reason);
}

TestRun::Attempt TestRun::end() {
  Scheduler& s = impl_->started();
  s.sync_world();
  s.end_attempt();
  return impl_->outcome();
}

TestRun::Attempt TestRun::attempt(const std::string& phase) {
  begin(phase);
  impl_->scheduler->simulate(impl_->phases[impl_->phase]);
  return end();
}

void TestRun::end_phase() { impl_->started().end_phase(); }
void TestRun::finish() { impl_->started().finish(); }

std::vector<TestRun::Attempt> TestRun::run_all() {
  Impl& im = *impl_;
  std::vector<Attempt> out;
  for (const PhaseSpec& phase : im.phases) {
    for (int i = 0; i < phase.attempts; ++i) out.push_back(attempt(phase.name));
    end_phase();
  }
  finish();
  return out;
}

void TestRun::set(const std::string& input, const std::vector<double>& values) {
  Scheduler& s = impl_->started();
  s.bus().set(input, values);
  s.bus().commit();
}

const Bus& TestRun::bus() const { return impl_->started().bus(); }
const AttemptInfo& TestRun::attempt_info() const { return impl_->started().attempt(); }
bool TestRun::ended() const { return impl_->started().ended(); }
bool TestRun::success() const { return impl_->started().success(); }
const std::string& TestRun::reason() const { return impl_->started().reason(); }

std::string TestRun::annotation(const std::string& column) const {
  return impl_->outcome().annotation(column);
}

std::string TestRun::Attempt::annotation(const std::string& column) const {
  for (const auto& [c, v] : annotations)
    if (c == column) return v;
  return "";
}

const PluginWiring& TestRun::wiring(const std::string& instance) const {
  for (const PluginWiring& w : impl_->started().wiring())
    if (w.instance->name == instance) return w;
  throw std::invalid_argument("testing::TestRun: no plugin instance '" + instance + "'");
}

const std::vector<std::string>& TestRun::log_lines(const std::string& instance) const {
  return impl_->logs[instance];
}

const std::vector<TestRun::SavedImage>& TestRun::saved_images() const { return impl_->saved; }
const std::vector<Figure>& TestRun::figures() const { return impl_->figures; }
const std::vector<ReportTable>& TestRun::tables() const { return impl_->tables; }
Overlay TestRun::overlay() { return impl_->started().overlay(); }
Scheduler& TestRun::scheduler() { return impl_->started(); }

}  // namespace hebbsim::testing
