// The joint_encoders sensor: Table I channels on "encoders", values read from the world's
// joint angles (radians) in degrees, published in start() and every step().
#include <gtest/gtest.h>

#include <hebbsim/config.hpp>
#include <hebbsim/testing.hpp>

#include "csv_table.hpp"
#include "kit.hpp"
#include "rendered_world.hpp"

namespace hebbsim {
namespace {

using testing::read_table;

constexpr double kPi = 3.14159265358979323846;

// The encoders as a run has them (20 Hz, one tick per step), started.
struct Encoders {
  testing::RenderedWorld world;
  testing::TestRun run{&world, {1, 20, 20}};
  explicit Encoders(const std::string& yaml = "{}") {
    testing::add_plugin(run, "joint_encoders", "encoders", yaml);
  }
  const Signal& start() {
    run.start();
    return run.bus().get(signal);
  }
  std::string signal = "encoders";
};

TEST(JointEncoders, ChannelsAreTableI) {
  Encoders e;
  const Signal& encoders = e.start();
  const auto rows = read_table(HEBBSIM_TEST_TABLES "/encoder_channels.csv");
  ASSERT_EQ(encoders.channels.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("encoder_channels.csv line " + std::to_string(rows[i].line()));
    const Channel& c = encoders.channels[i];
    EXPECT_EQ(c.name, rows[i].str("name"));
    EXPECT_EQ(c.min, rows[i].num("min"));
    EXPECT_EQ(c.max, rows[i].num("max"));
    EXPECT_EQ(c.neurons, rows[i].integer("neurons"));
    EXPECT_EQ(c.unit, rows[i].str("unit"));
  }
}

TEST(JointEncoders, ValuesAreTheJointAnglesInDegrees) {
  Encoders e;
  const auto rows = read_table(HEBBSIM_TEST_TABLES "/encoder_angles.csv");
  const std::vector<std::string> joints = {"shoulder_pitch", "shoulder_roll", "elbow",
                                           "wrist_prosup",   "wrist_pitch",   "wrist_yaw",
                                           "neck_pitch",     "neck_yaw"};
  bool started = false;
  for (const auto& row : rows) {
    SCOPED_TRACE("encoder_angles.csv line " + std::to_string(row.line()));
    for (const std::string& joint : joints)
      e.world.set_joint_angle(joint, row.num(joint) * kPi / 180);
    // Joints that are not encoded must not leak in.
    for (const char* other : {"shoulder_yaw", "neck_roll", "eyes_tilt", "eyes_pan"})
      e.world.set_joint_angle(other, 0.3 + row.line());
    if (!started) {
      e.start();  // publishes the current angles too
      e.run.begin();
      started = true;
    } else {
      e.run.tick();
    }
    const std::vector<double>& values = e.run.bus().get("encoders").values;
    ASSERT_EQ(values.size(), joints.size());
    for (size_t i = 0; i < joints.size(); ++i)
      EXPECT_NEAR(values[i], row.num(joints[i]), 1e-9) << joints[i];
  }
}

TEST(JointEncoders, PublishesOnTheConfiguredSignal) {
  Encoders e("signal: arm.encoders");
  e.signal = "arm.encoders";
  e.start();
  EXPECT_TRUE(e.run.bus().has("arm.encoders"));
  EXPECT_FALSE(e.run.bus().has("encoders"));
}

// `joints` picks encoders, in its order; a name not in Table I, or named twice, is refused
// at the key.
TEST(JointEncoders, PublishesTheChosenJointsAndRefusesOthersAtTheKey) {
  Encoders e("joints: [neck_yaw, neck_pitch]");
  e.world.set_joint_angle("neck_yaw", 20 * kPi / 180);
  const Signal& encoders = e.start();
  ASSERT_EQ(encoders.channels.size(), 2u);
  EXPECT_EQ(encoders.channels[0].name, "neck_yaw");
  EXPECT_EQ(encoders.channels[1].name, "neck_pitch");
  EXPECT_NEAR(encoders.values[0], 20, 1e-9);
  for (const auto& [yaml, message] : std::vector<std::pair<std::string, std::string>>{
           {"joints: [neck_roll]", "not one of Table I's encoders"},
           {"joints: [elbow, elbow]", "named twice"},
           {"joints: []", "at least one"}}) {
    Encoders bad(yaml);
    try {
      bad.start();
      ADD_FAILURE() << yaml << ": accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.where().line, 1) << yaml;
      EXPECT_EQ(e.where().column, 9) << yaml;
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hebbsim
