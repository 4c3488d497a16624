// Unit-testing a plugin without the simulator: a Context you drive by hand and a world
// without physics whose state you set. A test configures the plugin with its declared
// parameters, publishes its inputs, steps it, and checks what it published, annotated or
// decided:
//
//   hebbsim::testing::FakeWorld world;
//   hebbsim::testing::TestContext ctx(&world, "task");
//   MyTask task;
//   task.configure(hebbsim::testing::params_for<MyTask>("{d: 0.02}"), ctx);
//   task.start(ctx);
//   ctx.commit();
//   ...
//
// The plugin's bus is limited to what it declared, as in a run; ctx.signals() is the
// whole bus for the test's own inputs.
#pragma once

#include <hebbsim/plugin.hpp>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hebbsim::testing {

// No physics: objects stay where they are put, joints at the angles they are set to (a
// commanded velocity is only recorded), the hand where set_hand_pose puts it, contacts
// as set, and each camera shows the image set for it (black by default).
class HEBBSIM_API FakeWorld : public World {
 public:
  // The iCub joints of scenes/icub_table.yaml at 0 rad (limits +-3.2 rad) and a 320 x 240
  // camera "left_eye" at the origin looking along +z.
  FakeWorld();

  // ---- Test controls ----
  void set_joint_angle(const std::string& joint, double rad);
  void set_joint_limits(const std::string& joint, double lower, double upper);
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

 private:
  std::vector<std::string> joints_;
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

class HEBBSIM_API TestContext : public Context {
 public:
  explicit TestContext(World* world = nullptr, std::string instance = "plugin",
                       std::uint64_t seed = 1, double rate_hz = 20.0, std::string output_dir = ".");
  // Another plugin's context on the same signals, world, attempt and verdict (several
  // plugins in one test); its own instance name, stream, rate and declarations.
  TestContext(TestContext& share_with, std::string instance, std::uint64_t seed = 1,
              double rate_hz = 20.0);
  ~TestContext() override;
  TestContext(const TestContext&) = delete;
  TestContext& operator=(const TestContext&) = delete;

  // ---- Driving ----
  AttemptInfo& attempt_info();  // edit the attempt: phase, time_s, learn, tasks, ...
  Bus& signals();               // the whole bus, unrestricted: the test's inputs
  // End the phase: make what was published visible; a task's shared signals (task.goal,
  // ...) are copied from its own as if it were the active task.
  void commit();
  // Start a fresh attempt: no verdict, no annotations, time 0, the attempt number + 1.
  void next_attempt();

  // ---- What the plugin did ----
  bool ended() const;
  bool success() const;
  const std::string& reason() const;
  std::string annotation(const std::string& column) const;  // "" when not annotated
  const std::vector<std::pair<std::string, std::string>>& annotations() const;
  const BusPorts& ports() const { return ports_; }  // its declared signals
  const std::vector<std::string>& offered_variants() const { return offered_; }
  const std::vector<std::string>& log_lines() const { return log_; }
  struct SavedImage {
    std::string file;
    Image image;
    Overlay overlay;
    int scale;
  };
  const std::vector<SavedImage>& saved_images() const { return saved_; }  // not written
  bool verbose = false;  // log lines also to stderr

  // ---- Context ----
  const std::string& instance() const override { return instance_; }
  double rate_hz() const override { return rate_hz_; }
  const AttemptInfo& attempt() const override;
  std::mt19937_64& rng() override { return rng_; }
  const std::string& output_dir() const override;
  void log(const std::string& message) override;
  void publishes(const std::string& signal, const Location& where,
                 const std::vector<Channel>& channels) override;
  void reads(const std::string& signal, const Location& where, Need need) override;
  void shares(const std::string& signal, const std::string& shared) override;
  Bus& bus() override { return bus_; }
  bool has_world() const override;
  const World& world() const override;
  World& edit_world() override;
  void end_attempt(bool success, const std::string& reason) override;
  void annotate(const std::string& column, const std::string& value) override;
  void save_image(const std::string& file, const Image& image, const Overlay& overlay,
                  int scale) override;
  void offers_variants(const std::vector<std::string>& names) override { offered_ = names; }

 private:
  struct Shared;
  std::shared_ptr<Shared> shared_;
  std::string instance_;
  double rate_hz_;
  std::mt19937_64 rng_;
  BusPorts ports_;
  Bus bus_;
  std::vector<std::pair<std::string, std::string>> shares_;
  std::vector<std::string> log_;
  std::vector<SavedImage> saved_;
  std::vector<std::string> offered_;
};

// Parameters for plugin class T from YAML text (a map), checked against T::parameters().
template <class T>
Params params_for(const std::string& yaml) {
  return Params(T::parameters(), parse_yaml_string(yaml, "<test parameters>"), "the test's plugin");
}

}  // namespace hebbsim::testing
