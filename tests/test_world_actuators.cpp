// The actuator plugins on the Simbody world: joint_velocity executes arm.command (clamped
// to Table II, shoulder yaw held), gaze keeps the hand near the left eye's image centre.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <hebbsim/signals.hpp>
#include <hebbsim/testing.hpp>
#include <memory>

#include "kit.hpp"
#include "world/icub_world.hpp"

namespace {

using hebbsim::world::IcubWorld;
constexpr double kDeg = M_PI / 180.0;

// One actuator on the Simbody world as a run has it (20 Hz), an attempt begun; arm.command is
// the test's (it stands in for the arbiter). step(): one tick, the physics brought up to it.
struct Rig {
  std::unique_ptr<hebbsim::SimWorld> world =
      hebbsim::make_world(HEBBSIM_SOURCE_DIR "/scenes/icub_table.yaml");
  hebbsim::testing::TestRun run{world.get(), {1, 20, 20}};

  explicit Rig(const std::string& name, const std::string& params_yaml = "{}",
               const hebbsim::Signal& command = arm_command({0, 0, 0, 0, 0, 0})) {
    EXPECT_EQ(hebbsim::testing::library(name).kind, hebbsim::Kind::Actuator);
    hebbsim::testing::add_plugin(run, name, "actuator", params_yaml);
    run.input(hebbsim::signals::kArmCommand, command);  // what the arbiter publishes at start
    run.start();
    run.begin();
  }
  IcubWorld& icub() { return dynamic_cast<IcubWorld&>(*world); }
  static hebbsim::Signal arm_command(const std::vector<double>& deg_per_s) {
    hebbsim::Signal s;
    for (const char* n :
         {"shoulder_pitch", "shoulder_roll", "elbow", "wrist_prosup", "wrist_pitch", "wrist_yaw"})
      s.channels.push_back({n, -15, 15, 45, "deg/s"});
    s.values = deg_per_s;
    return s;
  }
  void command(const std::vector<double>& deg_per_s) {
    run.set(hebbsim::signals::kArmCommand, deg_per_s);
  }
  void step() {
    run.tick();
    run.scheduler().sync_world();
  }
};

TEST(JointVelocityActuator, ExecutesArmCommandClampedToTableTwo) {
  Rig rig("joint_velocity");
  hebbsim::SimWorld& w = *rig.world;
  rig.step();
  for (int j = 0; j < 12; ++j) EXPECT_EQ(w.joint_velocity(j), 0.0);

  rig.command({10, -40, 5, -3, 2, 30});
  rig.step();
  const std::vector<std::pair<std::string, double>> expected = {
      {"shoulder_pitch", 10}, {"shoulder_roll", -15}, {"elbow", 5},
      {"wrist_prosup", -3},   {"wrist_pitch", 2},     {"wrist_yaw", 20}};
  for (const auto& [name, deg] : expected)
    EXPECT_NEAR(w.joint_velocity(w.joint_index(name)), deg * kDeg, 1e-12) << name;
  EXPECT_EQ(w.joint_velocity(w.joint_index("shoulder_yaw")), 0.0);
}

TEST(JointVelocityActuator, HoldsShoulderYawAtSevenDegrees) {
  Rig rig("joint_velocity");
  IcubWorld& w = rig.icub();
  std::vector<double> q;
  for (int j = 0; j < 12; ++j) q.push_back(w.joint_angle(j));
  const int yaw = w.joint_index("shoulder_yaw");
  q[yaw] = 10 * kDeg;
  w.set_joint_angles(q);
  for (int t = 0; t < 10; ++t) {
    rig.step();
    EXPECT_LE(std::abs(w.joint_velocity(yaw)), 15 * kDeg + 1e-12);
  }
  EXPECT_NEAR(w.joint_angle(yaw), 7 * kDeg, 1e-9);
}

TEST(JointVelocityActuator, RefusesASignalOfTheWrongSize) {
  hebbsim::Signal s;
  s.channels.resize(3);
  s.values = {1, 2, 3};
  EXPECT_THROW(Rig("joint_velocity", "{}", s), hebbsim::ConfigError);
}

TEST(JointVelocityActuator, ChecksItsParameters) {
  EXPECT_THROW(Rig("joint_velocity", "max_speed: [15, 15]"), hebbsim::ConfigError);
  EXPECT_THROW(Rig("joint_velocity", "joints: [shoulder_pitch, elbw]"), hebbsim::ConfigError);
}

// Where the palm appears in the left eye's image (pixels).
Eigen::Vector2d palm_in_image(const hebbsim::World& w) {
  const hebbsim::CameraSpec& cam = w.cameras().at(0);
  const Eigen::Vector3d p = w.camera_pose(cam.name).inverse() * w.hand_pose().translation();
  return {cam.cx + cam.fx * p.x() / p.z(), cam.cy + cam.fy * p.y() / p.z()};
}

TEST(GazeActuator, KeepsTheMovingHandNearTheImageCentre) {
  Rig gaze("gaze");
  hebbsim::SimWorld& w = *gaze.world;
  const Eigen::Vector2d centre(160, 120);
  const double start_error = (palm_in_image(w) - centre).norm();
  // The arm sweeps (shoulder and elbow) while the gaze follows.
  w.command_velocity(w.joint_index("shoulder_pitch"), -8 * kDeg);
  w.command_velocity(w.joint_index("elbow"), -6 * kDeg);
  double worst_late = 0;
  const int pitch = w.joint_index("neck_pitch"), yaw = w.joint_index("neck_yaw");
  for (int t = 0; t < 80; ++t) {  // 4 s at 20 Hz
    gaze.step();
    EXPECT_LE(std::abs(w.joint_velocity(pitch)), 30 * kDeg + 1e-9);
    EXPECT_LE(std::abs(w.joint_velocity(yaw)), 30 * kDeg + 1e-9);
    if (t >= 20) worst_late = std::max(worst_late, (palm_in_image(w) - centre).norm());
  }
  EXPECT_LT(worst_late, 25.0) << "start error " << start_error;
  EXPECT_GT(
      std::abs(w.joint_angle(pitch) - (-40 * kDeg)) + std::abs(w.joint_angle(yaw) - 14 * kDeg),
      2 * kDeg);
}

TEST(GazeActuator, BoundedSpeedTowardsAFarTarget) {
  Rig gaze("gaze", "max_speed: 10");
  IcubWorld& w = gaze.icub();
  std::vector<double> q;
  for (int j = 0; j < 12; ++j) q.push_back(w.joint_angle(j));
  q[w.joint_index("neck_yaw")] = -40 * kDeg;  // looking far to the left of the hand
  w.set_joint_angles(q);
  const double start = (palm_in_image(w) - Eigen::Vector2d(160, 120)).norm();
  for (int t = 0; t < 5; ++t) {
    gaze.step();
    double fastest = 0;
    for (const char* j : {"neck_pitch", "neck_yaw", "eyes_tilt", "eyes_pan"})
      fastest = std::max(fastest, std::abs(w.joint_velocity(w.joint_index(j))));
    EXPECT_NEAR(fastest, 10 * kDeg, 1e-9);  // far off: turning at the bound
  }
  EXPECT_LT((palm_in_image(w) - Eigen::Vector2d(160, 120)).norm(),
            start - 10);  // and towards the hand
}

}  // namespace
