// Testing a plugin without the simulator: the scheduler of every run, driven by the test,
// and a world without physics whose state you set. A test adds the plugin with its
// parameters, declares the inputs it stands in for, starts, and runs attempts tick by
// tick, checking what the plugin published, annotated or decided:
//
//   hebbsim::testing::FakeWorld world;
//   hebbsim::testing::TestRun run(&world, {/*seed*/ 1, /*physics_hz*/ 20, /*control_hz*/ 20});
//   run.add<MyTask>("task", hebbsim::Kind::Task, "{d: 0.02}");
//   run.start();
//   run.begin();
//   world.set_object_pose(0, ...);
//   run.tick();
//   EXPECT_TRUE(run.ended());
//
// Ticks, random streams (per instance and attempt), the wiring checks and what a plugin may
// do in which hook are those of `hebbsim run`: a plugin that passes here runs the same there.
#pragma once

#include <hebbsim/plugin.hpp>
#include <hebbsim/scheduler.hpp>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hebbsim::testing {

// No physics: objects stay where they are put, joints at the angles they are set to (a
// commanded velocity is only recorded), the hand where set_hand_pose puts it, contacts
// as set, and each camera shows the image set for it (black by default).
class HEBBSIM_API FakeWorld : public SchedulerWorld {
 public:
  // The iCub joints of scenes/icub_table.yaml at 0 rad (limits +-3.2 rad) and a 320 x 240
  // camera "left_eye" at the origin looking along +z.
  FakeWorld();

  // ---- Test controls ----
  void set_joint_angle(const std::string& joint, double rad);
  void set_joint_limits(const std::string& joint, double lower, double upper);
  void set_arm(std::vector<ArmJoint> arm) { arm_ = std::move(arm); }  // none by default
  void set_hand_pose(const Eigen::Isometry3d& pose) { hand_ = pose; }
  void set_hand_jacobian(const Eigen::MatrixXd& jacobian) { jacobian_ = jacobian; }  // 6 x joints
  void set_contacts(std::vector<Contact> contacts) { contacts_ = std::move(contacts); }
  void add_camera(const CameraSpec& spec, const Eigen::Isometry3d& pose);
  void set_image(const std::string& camera, Image image);
  void set_time(double seconds) { time_ = seconds; }
  double commanded_velocity(int joint) const { return commanded_.at(joint); }  // rad/s
  const ObjectSpec& object(int id) const { return objects_.at(id); }

  // ---- World ----
  int add_object(const ObjectSpec& spec) override;
  const std::vector<std::string>& joint_names() const override { return joints_; }
  const std::vector<ArmJoint>& arm() const override { return arm_; }
  int joint_index(const std::string& name) const override;
  double joint_angle(int joint) const override { return angles_.at(joint); }
  double joint_velocity(int joint) const override { return commanded_.at(joint); }
  std::pair<double, double> joint_limits(int joint) const override { return limits_.at(joint); }
  void command_velocity(int joint, double rad_per_s) override { commanded_.at(joint) = rad_per_s; }
  Eigen::Isometry3d hand_pose() const override { return hand_; }
  Eigen::MatrixXd hand_jacobian(const std::vector<int>& joints) const override;
  const std::vector<CameraSpec>& cameras() const override { return cameras_; }
  Eigen::Isometry3d camera_pose(const std::string& camera) const override;
  std::vector<std::string> object_names() const override;
  Eigen::Isometry3d object_pose(int object) const override { return poses_.at(object); }
  void set_object_pose(int object, const Eigen::Isometry3d& pose) override {
    poses_.at(object) = pose;
  }
  std::vector<Contact> contacts() const override { return contacts_; }
  std::vector<Visual> visuals() const override;
  const Image& render(const std::string& camera) const override;
  double time() const override { return time_; }

  // ---- As the scheduler runs it ----
  // An attempt begins: every object where it was added, no joint commanded, time 0 (the
  // joints stay where the test set them).
  void reset() override;
  void step(double dt) override { time_ += dt; }

 private:
  std::vector<std::string> joints_;
  std::vector<ArmJoint> arm_;
  std::vector<double> angles_, commanded_;
  std::vector<std::pair<double, double>> limits_;
  std::vector<ObjectSpec> objects_;
  std::vector<Eigen::Isometry3d> poses_;
  Eigen::Isometry3d hand_ = Eigen::Isometry3d::Identity();
  Eigen::MatrixXd jacobian_;
  std::vector<Contact> contacts_;
  std::vector<CameraSpec> cameras_;
  std::map<std::string, Eigen::Isometry3d> camera_poses_;
  std::map<std::string, Image> images_;
  double time_ = 0;
};

// What a TestRun starts from: the master seed and rates of a run, where plugins write files.
struct RunSettings {
  std::uint64_t seed = 1;
  double physics_hz = 1000, control_hz = 20;
  std::string output_dir = ".";
  bool verbose = false;  // plugins' log lines also to stderr
};

// Plugins run as `hebbsim run` runs them: the scheduler of every run (hebbsim/scheduler.hpp)
// with its ticks, per-attempt random streams, wiring checks and rules (what a plugin may do
// in which hook), on a FakeWorld, a world of your own, or none.
class HEBBSIM_API TestRun {
 public:
  explicit TestRun(SchedulerWorld* world = nullptr, RunSettings settings = RunSettings());
  ~TestRun();
  TestRun(const TestRun&) = delete;
  TestRun& operator=(const TestRun&) = delete;

  // ---- Setting up, before start() ----
  // A plugin instance of `kind` with its checked parameters; rate_hz 0: the control rate.
  // `type` names the plugin in errors (as its registered name would).
  Plugin& add(const std::string& instance, Kind kind, std::shared_ptr<Plugin> plugin, Params params,
              double rate_hz = 0, const std::string& type = "test plugin");
  // The same with parameters from YAML text (a map), checked against T::parameters().
  template <class T>
  T& add(const std::string& instance, Kind kind, const std::string& params_yaml = "{}",
         double rate_hz = 0) {
    auto plugin = std::make_shared<T>();
    add(instance, kind, plugin,
        Params(T::parameters(), parse_yaml_string(params_yaml, instance + ".yaml"),
               "plugin instance '" + instance + "'"),
        rate_hz);
    return *plugin;
  }
  // A signal the test publishes itself, standing in for the plugin that would: declared as
  // that plugin would declare it, so the wiring is checked as in a run.
  void input(const std::string& signal, Signal initial);
  // The protocol (default: one phase "test" of one attempt, every task, 30 s). A phase
  // without tasks runs every task, as in an experiment file.
  void set_phases(std::vector<PhaseSpec> phases);
  // Every plugin configured (the wiring and variants checked), the world built, every
  // plugin started: where `hebbsim run` and `validate` refuse an experiment, this throws.
  void start();

  // ---- Attempts ----
  struct Attempt {
    bool success = false;
    std::string reason;
    double duration_s = 0, robot_from_s = -1, stopped_at_s = -1;
    std::vector<std::pair<std::string, std::string>> annotations;
    std::string annotation(const std::string& column) const;  // "" when not annotated
  };
  // The next attempt begins, in phase `phase` (default: where the last one was, or the
  // first phase); attempt numbers count on as in a run.
  void begin(const std::string& phase = "");
  // Physics ticks of the attempt under way; false once it has ended (a verdict, the phase's
  // time limit, a physics failure).
  bool tick(int n = 1);
  bool run_for(double seconds);  // as many ticks
  // The test stands in for a task: the attempt ends now with this verdict (unless it has one).
  void decide(bool success, const std::string& reason);
  Attempt end();                                   // every plugin's end_attempt(), and the outcome
  Attempt attempt(const std::string& phase = "");  // begin, ticks until it ends, end
  void end_phase();
  void finish();
  // Every phase's every attempt, then end_phase and finish, as `hebbsim run` does.
  std::vector<Attempt> run_all();

  // ---- Inputs and outputs ----
  void set(const std::string& input, const std::vector<double>& values);  // visible at once
  const Bus& bus() const;  // every signal as the plugins read it now
  const AttemptInfo& attempt_info() const;
  bool ended() const;
  bool success() const;
  const std::string& reason() const;
  std::string annotation(const std::string& column) const;        // of the attempt under way
  const PluginWiring& wiring(const std::string& instance) const;  // what it declared
  const std::vector<std::string>& log_lines(const std::string& instance) const;
  struct SavedImage {
    std::string instance, file;
    Image image;
    Overlay overlay;
    int scale;
  };
  const std::vector<SavedImage>& saved_images() const;  // kept, not written
  const std::vector<Figure>& figures() const;           // contributed to the report
  const std::vector<ReportTable>& tables() const;
  Overlay overlay();       // what every plugin draws now
  Scheduler& scheduler();  // after start()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Parameters for plugin class T from YAML text (a map), checked against T::parameters().
template <class T>
Params params_for(const std::string& yaml) {
  return Params(T::parameters(), parse_yaml_string(yaml, "<test parameters>"), "the test's plugin");
}

}  // namespace hebbsim::testing
