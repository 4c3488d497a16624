// The Simbody iCub world: kinematics against iKin, joint limits, velocity tracking,
// contact (rest, push, no passing through), resets, health, scene-file errors.
// Cases are rows in tests/tables/world_*.csv and tests/tables/bad_scenes/.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>

#include "world/icub_world.hpp"

namespace {

using hebbsim::ObjectSpec;
using hebbsim::world::IcubWorld;

constexpr double kDeg = M_PI / 180.0;
const std::string kScene = HEBBSIM_SOURCE_DIR "/scenes/icub_table.yaml";
const std::string kTables = HEBBSIM_TEST_TABLES;

// ---- A small CSV reader: header, then rows; '#' lines are comments ----
using Row = std::map<std::string, std::string>;
std::vector<Row> read_csv(const std::string& name) {
  std::ifstream in(kTables + "/" + name);
  if (!in) throw std::runtime_error("cannot open " + name);
  std::vector<std::string> header;
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    Row row;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

std::unique_ptr<IcubWorld> make(const std::function<void(IcubWorld&)>& add = {},
                                const std::string& scene = kScene) {
  std::unique_ptr<hebbsim::SimWorld> w = hebbsim::make_world(scene);
  auto* icub = dynamic_cast<IcubWorld*>(w.get());
  if (!icub) throw std::runtime_error("make_world did not make an IcubWorld");
  w.release();
  std::unique_ptr<IcubWorld> world(icub);
  if (add) add(*world);
  world->build();
  return world;
}

ObjectSpec cube_at(const Eigen::Vector3d& p) {
  ObjectSpec cube;
  cube.name = "cube";
  cube.pose.translation() = p;
  return cube;
}

// An object of a table row's shape (box, sphere, cylinder), size (box edge, sphere or
// cylinder radius, m), height (cylinder, m) and mass (kg), standing on the table over (x, y).
struct TableObject {
  ObjectSpec spec;
  double half_width, half_height;
};
TableObject table_object(const Row& row, double x, double y) {
  constexpr double kTop = -0.05;
  const double size = std::stod(row.at("size")), height = std::stod(row.at("height"));
  const bool sphere = row.at("shape") == "sphere", cylinder = row.at("shape") == "cylinder";
  const double half_width = sphere || cylinder ? size : 0.5 * size;
  const double half_height = sphere ? size : cylinder ? 0.5 * height : 0.5 * size;
  ObjectSpec spec = cube_at({x, y, kTop + half_height});
  spec.shape = sphere     ? hebbsim::Shape::Sphere
               : cylinder ? hebbsim::Shape::Cylinder
                          : hebbsim::Shape::Box;
  spec.size = cylinder ? Eigen::Vector3d(size, size, height) : Eigen::Vector3d::Constant(size);
  spec.mass = std::stod(row.at("mass"));
  return {spec, half_width, half_height};
}

// ---- The iKin reference: a direct product of DH matrices (DESIGN part B) ----
Eigen::Matrix4d dh(double a, double d, double alpha_deg, double theta_rad) {
  const double ct = std::cos(theta_rad), st = std::sin(theta_rad);
  const double ca = std::cos(alpha_deg * kDeg), sa = std::sin(alpha_deg * kDeg);
  Eigen::Matrix4d T;
  T << ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0, 0, 1;
  return T;
}

struct DhRow {
  double a, d, alpha, offset;
};
const DhRow kArm[10] = {
    {0.032, 0, 90, 0},       {0, -0.0055, 90, -90}, {0.0233647, -0.1433, -90, 105},
    {0, 0.10774, -90, 90},   {0, 0, 90, -90},       {0.015, 0.15228, -90, 75},
    {-0.015, 0, 90, 0},      {0, 0.1413, 90, -90},  {0, 0, 90, 90},
    {0.0625, -0.02598, 0, 0}};
const DhRow kEye[8] = {{0.032, 0, 90, 0},   {0, -0.0055, 90, -90}, {0, -0.2233, -90, -90},
                       {0.0095, 0, 90, 90}, {0, 0, -90, -90},      {-0.0509, 0.08205, -90, 90},
                       {0, -0.034, -90, 0}, {0, 0, 90, -90}};

Eigen::Matrix4d chain_product(const DhRow* rows, int n,
                              const std::vector<double>& q_rad /* n - 3 */) {
  Eigen::Matrix4d T;
  T << 0, -1, 0, 0, 0, 0, -1, 0, 1, 0, 0, 0, 0, 0, 0, 1;  // H0
  for (int i = 0; i < n; ++i)
    T = T *
        dh(rows[i].a, rows[i].d, rows[i].alpha, (i < 3 ? 0 : q_rad[i - 3]) + rows[i].offset * kDeg);
  return T;
}

// Drive the palm at a Cartesian velocity (damped least squares on the 6 commanded joints,
// speeds capped like the teacher's), calling `each` after every 50 ms tick.
void move_hand(IcubWorld& w, const Eigen::Vector3d& velocity, double seconds,
               const std::function<void()>& each = {}) {
  const std::vector<int> arm = {0, 1, 3, 4, 5, 6};
  for (int tick = 0; tick < std::lround(seconds / 0.05); ++tick) {
    const Eigen::MatrixXd J = w.hand_jacobian(arm).topRows(3);
    Eigen::VectorXd qd =
        J.transpose() *
        (J * J.transpose() + 1e-4 * Eigen::Matrix3d::Identity()).ldlt().solve(velocity);
    const double fastest = qd.cwiseAbs().maxCoeff();
    if (fastest > 15 * kDeg) qd *= 15 * kDeg / fastest;
    for (size_t i = 0; i < arm.size(); ++i) w.command_velocity(arm[i], qd[static_cast<long>(i)]);
    w.step(0.05);
    ASSERT_EQ(w.health(), "");
    if (each) each();
  }
  for (int j : arm) w.command_velocity(j, 0);
}

// The robot sphere (not the forearm's) that reaches farthest along `dir`.
IcubWorld::SphereNow leading_sphere(const IcubWorld& w, const Eigen::Vector3d& dir) {
  const std::vector<IcubWorld::SphereNow> spheres = w.robot_spheres();
  const IcubWorld::SphereNow* lead = nullptr;
  for (const auto& s : spheres)
    if (s.name != "forearm" &&
        (!lead || s.center.dot(dir) + s.radius > lead->center.dot(dir) + lead->radius))
      lead = &s;
  if (!lead) throw std::runtime_error("no robot sphere but the forearm's");
  return *lead;
}

double lowest_robot_point(const IcubWorld& w) {
  double lowest = 1e9;
  for (const auto& s : w.robot_spheres()) lowest = std::min(lowest, s.center.z() - s.radius);
  return lowest;
}

// ---------------------------------------------------------------------------------------

TEST(WorldKinematics, MatchesIkinDhProductOverTable) {
  auto w = make();
  const std::vector<Row> rows = read_csv("world_fk.csv");
  ASSERT_GE(rows.size(), 5u);
  for (const Row& row : rows) {
    std::vector<double> q;
    for (const std::string& name : w->joint_names()) q.push_back(std::stod(row.at(name)) * kDeg);
    w->set_joint_angles(q);
    for (size_t j = 0; j < q.size(); ++j)
      ASSERT_NEAR(w->joint_angle(static_cast<int>(j)), q[j], 1e-12);
    const Eigen::Matrix4d hand = chain_product(kArm, 10, {q.begin(), q.begin() + 7});
    const Eigen::Matrix4d eye = chain_product(kEye, 8, {q.begin() + 7, q.end()});
    const Eigen::Isometry3d model_hand = w->hand_pose(), model_eye = w->camera_pose("left_eye");
    EXPECT_LT((model_hand.translation() - hand.block<3, 1>(0, 3)).norm(), 1e-3)
        << "row " << row.at("elbow");
    EXPECT_LT((model_hand.linear() - hand.block<3, 3>(0, 0)).norm(), 1e-6);
    EXPECT_LT((model_eye.translation() - eye.block<3, 1>(0, 3)).norm(), 1e-3);
    EXPECT_LT((model_eye.linear() - eye.block<3, 3>(0, 0)).norm(), 1e-6);

    // The Jacobian against finite differences of the palm pose.
    const std::vector<int> arm = {0, 1, 2, 3, 4, 5, 6, 9};
    const Eigen::MatrixXd J = w->hand_jacobian(arm);
    for (size_t k = 0; k < arm.size(); ++k) {
      std::vector<double> q2 = q;
      const double h = 1e-6;
      q2[arm[k]] += q2[arm[k]] + h > w->joint_limits(arm[k]).second ? -h : h;
      const double step = q2[arm[k]] - q[arm[k]];
      w->set_joint_angles(q2);
      const Eigen::Vector3d dp = (w->hand_pose().translation() - model_hand.translation()) / step;
      const Eigen::AngleAxisd dr(w->hand_pose().linear() * model_hand.linear().transpose());
      EXPECT_LT((J.block<3, 1>(0, static_cast<long>(k)) - dp).norm(), 1e-4) << "joint " << arm[k];
      EXPECT_LT((J.block<3, 1>(3, static_cast<long>(k)) - dr.axis() * dr.angle() / step).norm(),
                1e-4);
      w->set_joint_angles(q);
    }
  }
}

// The guards and contact read link poses and velocities the world keeps from the joint
// angles and rates instead of realizing the robot: they must be Simbody's own, to the bit,
// or every result would change. At the rows of world_fk.csv, and along a second of motion
// of every joint.
TEST(WorldKinematics, LinkKinematicsIsSimbodysToTheBit) {
  auto w = make();
  EXPECT_TRUE(w->link_kinematics_is_simbodys()) << "after reset";
  for (const Row& row : read_csv("world_fk.csv")) {
    std::vector<double> q;
    for (const std::string& name : w->joint_names()) q.push_back(std::stod(row.at(name)) * kDeg);
    w->set_joint_angles(q);
    EXPECT_TRUE(w->link_kinematics_is_simbodys()) << "row " << row.at("elbow");
  }
  w->reset();
  const int joints = static_cast<int>(w->joint_names().size());
  for (int j = 0; j < joints; ++j) w->command_velocity(j, 0.3 * std::sin(1.0 + 2.3 * j));
  for (int tick = 0; tick < 50; ++tick) {
    w->step(0.02);
    ASSERT_TRUE(w->link_kinematics_is_simbodys()) << "at t = " << w->time();
  }
}

// hand_at: the palm pose and Jacobian at other angles are those the world would have there,
// and asking moves nothing.
TEST(WorldKinematics, HandAtOtherAnglesIsThePoseThereOverTable) {
  auto w = make();
  const std::vector<Row> rows = read_csv("world_fk.csv");
  const std::vector<int> arm = {0, 1, 2, 3, 4, 5, 6};
  const Eigen::Isometry3d rest = w->hand_pose();
  for (const Row& row : rows) {
    std::vector<double> q;
    for (const std::string& name : w->joint_names()) q.push_back(std::stod(row.at(name)) * kDeg);
    const hebbsim::World::HandAt at = w->hand_at(arm, {q.begin(), q.begin() + 7});
    EXPECT_EQ(w->hand_pose().matrix(), rest.matrix()) << "hand_at moved the arm";
    std::vector<double> posture(q.size());
    for (size_t j = 0; j < q.size(); ++j)
      posture[j] = j < 7 ? q[j] : w->joint_angle(static_cast<int>(j));
    w->set_joint_angles(posture);
    EXPECT_LT((at.pose.matrix() - w->hand_pose().matrix()).norm(), 1e-12)
        << "row " << row.at("elbow");
    EXPECT_LT((at.jacobian - w->hand_jacobian(arm)).norm(), 1e-12);
    w = make();
  }
  EXPECT_THROW(w->hand_at(arm, {0, 0}), std::invalid_argument);
  EXPECT_THROW(w->hand_at({0}, {std::nan("")}), std::invalid_argument);
}

TEST(WorldKinematics, CamerasLookWhereTheyShould) {
  auto w = make();
  std::vector<double> zero(w->joint_names().size(), 0.0);
  w->set_joint_angles(zero);  // clamps the elbow and shoulder roll to their limits; head at 0
  const Eigen::Isometry3d eye = w->camera_pose("left_eye");
  // Head at 0: looks ahead (-x), image x to the robot's right (+y), image y down (-z).
  EXPECT_LT((eye.linear().col(2) - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-9);
  EXPECT_LT((eye.linear().col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-9);
  EXPECT_LT((eye.linear().col(1) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9);
  EXPECT_LT(eye.translation().y(), 0);  // the left eye is on the robot's left
  // The overview camera sees the table centre in front of it, with image y pointing down.
  const Eigen::Isometry3d over = w->camera_pose("overview");
  const Eigen::Vector3d table = over.inverse() * Eigen::Vector3d(-0.3, 0, -0.05);
  EXPECT_GT(table.z(), 0.3);
  EXPECT_LT(over.linear().col(1).z(), 0);
  const hebbsim::CameraSpec& spec = w->cameras().at(0);
  EXPECT_EQ(spec.name, "left_eye");
  EXPECT_EQ(spec.width, 320);
  EXPECT_DOUBLE_EQ(spec.fx, 257.34);
}

TEST(WorldKinematics, ResetPostureHasThePalmAboveTheTable) {
  auto w = make();
  const double above = w->hand_pose().translation().z() - w->table_top();
  EXPECT_GT(above, 0.07);
  EXPECT_LT(above, 0.12);
  EXPECT_GT(lowest_robot_point(*w), w->table_top() + 0.02);
  EXPECT_NEAR(w->joint_angle(w->joint_index("shoulder_yaw")), 7 * kDeg, 1e-12);
}

TEST(WorldJoints, LimitsHoldOverTable) {
  for (const Row& row : read_csv("world_limits.csv")) {
    auto w = make();
    const int j = w->joint_index(row.at("joint"));
    const auto [lower, upper] = w->joint_limits(j);
    const double limit = row.at("limit") == "upper" ? upper : lower;
    std::vector<double> q;
    for (int k = 0; k < static_cast<int>(w->joint_names().size()); ++k)
      q.push_back(w->joint_angle(k));
    std::istringstream setup(row.count("setup") ? row.at("setup") : "");
    for (std::string item; setup >> item;) {
      const size_t eq = item.find('=');
      q[w->joint_index(item.substr(0, eq))] = std::stod(item.substr(eq + 1)) * kDeg;
    }
    w->set_joint_angles(q);
    w->command_velocity(j, std::stod(row.at("velocity_deg_s")) * kDeg);
    const int ticks = static_cast<int>(std::lround(std::stod(row.at("seconds")) / 0.05));
    for (int t = 0; t < ticks; ++t) {
      w->step(0.05);
      ASSERT_GE(w->joint_angle(j), lower - 1e-9) << row.at("joint");
      ASSERT_LE(w->joint_angle(j), upper + 1e-9) << row.at("joint");
    }
    EXPECT_NEAR(w->joint_angle(j), limit, 1e-6) << row.at("joint");
    EXPECT_NEAR(w->joint_velocity(j), 0, 1e-9) << row.at("joint");
  }
}

// A joint a rounding error inside its limit, driven into it: the clamped rate overshoots
// the limit by 1e-51 rad, which once made step() re-prescribe the same rates for ever.
TEST(WorldJoints, AJointARoundingErrorFromItsLimitStillSteps) {
  auto w = make();
  const int j = w->joint_index("shoulder_roll");
  ASSERT_EQ(w->joint_limits(j).first, 0.0);
  std::vector<double> q;
  for (int k = 0; k < static_cast<int>(w->joint_names().size()); ++k)
    q.push_back(w->joint_angle(k));
  q[j] = 9.4784994007251435e-36;  // seen in a cup run, where the hand pressed on the table
  w->set_joint_angles(q);
  w->command_velocity(j, -10 * kDeg);
  w->step(0.05);
  EXPECT_NEAR(w->time(), 0.05, 1e-12);
  EXPECT_GE(w->joint_angle(j), -1e-12);
}

// With a guard period of two integrator steps, the joints still advance one step at a time
// (q + h*u twice, not q + 2h*u), with or without a free object to integrate: the robot moves
// between the objects' steps, as it would in one system holding both.
TEST(WorldJoints, AnglesAdvanceOneIntegratorStepAtATime) {
  for (const bool with_cube : {false, true}) {
    hebbsim::scene::Scene scene = hebbsim::scene::load(kScene);
    const double h = scene.physics.step;
    scene.physics.guard_period = 2 * h;
    IcubWorld w(scene);
    if (with_cube) w.add_object(cube_at(Eigen::Vector3d(-0.3, -0.14, -0.03)));
    w.build();
    const int j = w.joint_index("elbow");
    const double rate = 0.123456789, q0 = w.joint_angle(j);
    const double stepwise = (q0 + h * rate) + h * rate, at_once = q0 + (2 * h) * rate;
    ASSERT_NE(stepwise, at_once) << "the case must tell the two apart";
    w.command_velocity(j, rate);
    w.step(2 * h);
    EXPECT_EQ(w.joint_angle(j), stepwise) << (with_cube ? "with a cube" : "no free object");
    EXPECT_EQ(w.time(), 2 * h);
  }
}

TEST(WorldJoints, CommandedVelocityIsTrackedOverTable) {
  for (const Row& row : read_csv("world_tracking.csv")) {
    auto w = make();
    const int j = w->joint_index(row.at("joint"));
    const double command = std::stod(row.at("velocity_deg_s")) * kDeg;
    w->command_velocity(j, command);
    double error = 0;
    double previous = w->joint_angle(j);
    for (int t = 0; t < 20; ++t) {  // 1 s at 20 Hz
      w->step(0.05);
      const double now = w->joint_angle(j);
      error += std::abs((now - previous) / 0.05 - command);
      previous = now;
    }
    EXPECT_LT(error / 20, 0.05 * std::abs(command)) << row.at("joint");
    EXPECT_NEAR(w->time(), 1.0, 1e-9);
  }
}

TEST(WorldContact, ObjectsRestWithoutDriftingOrSinkingOverTable) {
  for (const Row& row : read_csv("world_rest.csv")) {
    const double top = -0.05;
    const TableObject object = table_object(row, std::stod(row.at("x")), std::stod(row.at("y")));
    const ObjectSpec& spec = object.spec;
    const Eigen::Vector3d start = spec.pose.translation();
    auto w = make([&](IcubWorld& world) { world.add_object(spec); });
    ASSERT_DOUBLE_EQ(w->table_top(), top);
    const std::string what = row.at("shape") + " " + row.at("mass") + " kg";
    for (int t = 0; t < 200; ++t) {  // 10 s
      w->step(0.05);
      ASSERT_EQ(w->health(), "") << what;
      ASSERT_GT(w->object_pose(0).translation().z(), start.z() - 0.0005)
          << what << " sinks at t=" << w->time();
    }
    const Eigen::Isometry3d end = w->object_pose(0);
    EXPECT_LT((end.translation() - start).norm(), 1e-3) << what;
    EXPECT_LT(Eigen::AngleAxisd(end.linear()).angle(), 0.01) << what;
    bool on_table = false;
    for (const hebbsim::Contact& c : w->contacts())
      on_table = on_table || (c.object == 0 && c.link == "table");
    EXPECT_TRUE(on_table) << what;
  }
}

TEST(WorldContact, HandPushesTheCubeWhereItMovesOverTable) {
  for (const Row& row : read_csv("world_push.csv")) {
    const Eigen::Vector3d dir =
        Eigen::Vector3d(std::stod(row.at("dx")), std::stod(row.at("dy")), 0).normalized();
    ObjectSpec cube = cube_at(Eigen::Vector3d(-0.45, 0.2, -0.03));
    cube.mass = std::stod(row.at("mass"));
    const bool cup = row.at("shape") == "cup";
    if (cup) {
      cube.shape = hebbsim::Shape::Cylinder;
      cube.size = {0.0375, 0.0375, 0.08};
    }
    const double half_width = cup ? 0.0375 : 0.02, centre_z = cup ? 0.04 : 0.02;
    cube.pose.translation().z() = -0.05 + centre_z;  // standing on the table
    auto w = make([&](IcubWorld& world) { world.add_object(cube); });
    // Lower the palm to cube height, then put the cube ahead of it.
    const double cube_z = w->table_top() + 0.02;
    move_hand(*w, Eigen::Vector3d(0, 0, (cube_z - w->hand_pose().translation().z()) / 2.0), 2.0);
    // The cube goes `gap` beyond the hand's leading sphere, in line with it.
    const IcubWorld::SphereNow lead = leading_sphere(*w, dir);
    Eigen::Vector3d start =
        lead.center + (lead.radius + std::stod(row.at("gap")) + half_width) * dir;
    start.z() = w->table_top() + centre_z;
    w->set_object_pose(0, Eigen::Isometry3d(Eigen::Translation3d(start)));
    bool touched = false;
    move_hand(*w, 0.04 * dir, std::stod(row.at("seconds")), [&] {
      for (const hebbsim::Contact& c : w->contacts())
        touched = touched || (c.object == 0 && c.link != "table");
    });
    const Eigen::Vector3d moved = w->object_pose(0).translation() - start;
    EXPECT_TRUE(touched) << "dir " << dir.transpose();
    EXPECT_GT(moved.dot(dir), 0.02) << "dir " << dir.transpose() << " moved " << moved.transpose();
    EXPECT_GT(moved.dot(dir), 2 * std::abs(moved.dot(Eigen::Vector3d(-dir.y(), dir.x(), 0))))
        << "dir " << dir.transpose() << " moved " << moved.transpose();
    EXPECT_GT(w->object_pose(0).translation().z(), start.z() - 0.001);
    if (cup) {  // pushed below its middle it slides, leaning on the fingers (up to 19 deg
                // measured) but not over: upright as cup_moving judges it (within 30 deg)
      EXPECT_GT(w->object_pose(0).linear().col(2).z(), std::cos(30 * M_PI / 180))
          << "dir " << dir.transpose();
    }
  }
}

// physics.sleep: an object at rest out of reach is held exactly (not integrated), wakes
// when the hand comes, and is pushed as it would be awake; with sleep off nothing sleeps.
TEST(WorldSleep, AnObjectAtRestSleepsAndWakesForTheHand) {
  const std::string awake_scene = HEBBSIM_SOURCE_DIR "/scenes/icub_table_awake.yaml";
  const Eigen::Vector3d ahead(-1, 0, 0);  // away from the body
  struct Run {
    bool slept = false, held = false, woke = false;
    Eigen::Vector3d start, end;
  };
  for (const Row& row : read_csv("world_sleep.csv")) {
    const std::string what =
        row.at("shape") + " " + row.at("size") + " m, " + row.at("mass") + " kg";
    auto push = [&](const std::string& scene) {
      Run run;
      const TableObject object = table_object(row, -0.45, 0.2);
      auto w = make([&](IcubWorld& world) { world.add_object(object.spec); }, scene);
      // The palm down to 2 cm above the table, then the object 3 cm ahead of its leading sphere.
      const double palm_z = w->table_top() + 0.02;
      move_hand(*w, Eigen::Vector3d(0, 0, (palm_z - w->hand_pose().translation().z()) / 2.0), 2.0);
      const IcubWorld::SphereNow lead = leading_sphere(*w, ahead);
      run.start = lead.center + (lead.radius + 0.03 + object.half_width) * ahead;
      run.start.z() = w->table_top() + object.half_height;
      w->set_object_pose(0, Eigen::Isometry3d(Eigen::Translation3d(run.start)));
      w->step(0.5);
      run.slept = w->objects_asleep();
      const Eigen::Isometry3d resting = w->object_pose(0);
      w->step(0.5);
      run.held = w->objects_asleep() && w->object_pose(0).isApprox(resting, 0);
      move_hand(*w, 0.04 * ahead, 3.0, [&] { run.woke = run.woke || !w->objects_asleep(); });
      w->step(1.0);  // settles, and may sleep again
      run.end = w->object_pose(0).translation();
      return run;
    };
    const Run awake = push(awake_scene);
    EXPECT_FALSE(awake.slept) << what << ": sleep: false";
    EXPECT_GT((awake.end - awake.start).dot(ahead), 0.02) << what;
    const Run run = push(kScene);
    EXPECT_TRUE(run.slept) << what;
    EXPECT_TRUE(run.held) << what << ": a sleeping object is held to the bit";
    EXPECT_TRUE(run.woke) << what;
    EXPECT_GT((run.end - run.start).dot(ahead), 0.02) << what << ": the hand pushed it";
    EXPECT_LT((run.end - awake.end).norm(), 1e-3)
        << what << ": " << run.end.transpose() << " against " << awake.end.transpose();
  }
}

TEST(WorldSleep, MovingAnObjectWakesIt) {
  auto w = make([](IcubWorld& world) { world.add_object(cube_at({-0.33, -0.12, -0.03})); });
  w->step(0.5);
  ASSERT_TRUE(w->objects_asleep());
  // Lifted 5 cm: awake, it falls back onto the table.
  w->set_object_pose(0, Eigen::Isometry3d(Eigen::Translation3d(-0.33, -0.12, 0.02)));
  EXPECT_FALSE(w->objects_asleep());
  w->step(0.5);
  EXPECT_NEAR(w->object_pose(0).translation().z(), -0.03, 1e-3);
  w->reset();
  EXPECT_FALSE(w->objects_asleep());
}

TEST(WorldContact, HandCannotPassThroughTheTable) {
  auto w = make();
  double lowest = 1e9;
  move_hand(*w, Eigen::Vector3d(0, 0, -0.06), 4.0,
            [&] { lowest = std::min(lowest, lowest_robot_point(*w)); });
  EXPECT_LT(lowest, w->table_top() + 0.001);  // it did reach the table
  EXPECT_GT(lowest, w->table_top() - 0.003);  // and stopped on it
  // Pushing down and forward at once: it slides along the top instead of sinking.
  const double x0 = w->hand_pose().translation().x();
  move_hand(*w, Eigen::Vector3d(-0.03, 0, -0.03), 2.0,
            [&] { lowest = std::min(lowest, lowest_robot_point(*w)); });
  EXPECT_GT(lowest, w->table_top() - 0.003);
  EXPECT_LT(w->hand_pose().translation().x(), x0 - 0.01);
}

TEST(WorldContact, HandCannotPassThroughTheCube) {
  auto w = make(
      [&](IcubWorld& world) { world.add_object(cube_at(Eigen::Vector3d(-0.45, 0.2, -0.03))); });
  const Eigen::Vector3d palm = w->hand_pose().translation();
  const Eigen::Vector3d cube(palm.x(), palm.y(), w->table_top() + 0.02);
  w->set_object_pose(0, Eigen::Isometry3d(Eigen::Translation3d(cube)));
  double worst = 0;  // deepest robot sphere inside the cube
  move_hand(*w, Eigen::Vector3d(0, 0, -0.05), 3.0, [&] {
    const Eigen::Isometry3d X = w->object_pose(0);
    for (const auto& s : w->robot_spheres()) {
      const Eigen::Vector3d l = X.inverse() * s.center;
      const Eigen::Vector3d q = l.cwiseMax(-0.02).cwiseMin(0.02);
      const double depth = (l - q).norm() < 1e-12 ? s.radius + (0.02 - l.cwiseAbs().maxCoeff())
                                                  : s.radius - (l - q).norm();
      worst = std::max(worst, depth);
    }
  });
  double pressed = 0;
  for (const hebbsim::Contact& c : w->contacts())
    if (c.object == 0 && c.link != "table") pressed += c.force;
  EXPECT_GT(pressed, 0.5);  // the hand does press on it
  EXPECT_LT(worst, 0.004);  // without entering it
  EXPECT_GT(w->object_pose(0).translation().z(),
            w->table_top() + 0.02 - 0.002);  // nor pushing it into the table
}

TEST(WorldContact, PalmPressingAStaticSphereIsReportedAndForceLimited) {
  ObjectSpec button;
  button.name = "green";
  button.shape = hebbsim::Shape::Sphere;
  button.size = Eigen::Vector3d::Constant(0.03);  // radius
  button.fixed = true;
  button.rgba = {0, 1, 0, 1};
  auto w = make([&](IcubWorld& world) { world.add_object(button); });
  // Put the button just below the palm; press down.
  const Eigen::Vector3d palm = w->hand_pose().translation();
  w->set_object_pose(0,
                     Eigen::Isometry3d(Eigen::Translation3d(palm - Eigen::Vector3d(0, 0, 0.07))));
  move_hand(*w, Eigen::Vector3d(0, 0, -0.04), 3.0);
  double force = 0;
  std::string link;
  for (const hebbsim::Contact& c : w->contacts())
    if (c.object == 0) force += c.force, link = c.link;
  EXPECT_GT(force, 1.0) << link;
  EXPECT_LT(force, 4 * w->scene().physics.arm_force_limit);
  EXPECT_TRUE(link == "palm" || link == "finger" || link == "thumb") << link;
  EXPECT_EQ(w->object_pose(0).translation(), palm - Eigen::Vector3d(0, 0, 0.07));  // static stays
}

TEST(WorldReset, RestoresEverything) {
  const Eigen::Vector3d start(-0.30, -0.14, -0.03);
  auto w = make([&](IcubWorld& world) { world.add_object(cube_at(start)); });
  std::vector<double> posture;
  for (int j = 0; j < static_cast<int>(w->joint_names().size()); ++j)
    posture.push_back(w->joint_angle(j));
  const Eigen::Isometry3d hand = w->hand_pose();
  for (int j = 0; j < 12; ++j) w->command_velocity(j, 0.2);
  w->set_object_pose(0,
                     Eigen::Isometry3d(Eigen::Translation3d(-0.2, 0.1, 0.1)));  // in the air: falls
  for (int t = 0; t < 20; ++t) w->step(0.05);
  ASSERT_GT((w->object_pose(0).translation() - start).norm(), 0.05);
  w->reset();
  EXPECT_EQ(w->time(), 0.0);
  for (int j = 0; j < 12; ++j) {
    EXPECT_EQ(w->joint_angle(j), posture[j]);
    EXPECT_EQ(w->joint_velocity(j), 0.0);
  }
  EXPECT_TRUE(w->hand_pose().isApprox(hand, 1e-12));
  EXPECT_TRUE(w->object_pose(0).isApprox(Eigen::Isometry3d(Eigen::Translation3d(start)), 1e-12));
  w->step(0.05);  // commands were cleared too
  for (int j = 0; j < 12; ++j) EXPECT_NEAR(w->joint_angle(j), posture[j], 1e-12);
  // Two runs from a reset are bit-identical.
  auto run = [&] {
    w->reset();
    w->set_object_pose(0, Eigen::Isometry3d(Eigen::Translation3d(-0.3, -0.14, 0.0)));
    w->command_velocity(0, 0.1);
    for (int t = 0; t < 20; ++t) w->step(0.05);
    return w->object_pose(0).matrix();
  };
  const Eigen::Matrix4d first = run();
  EXPECT_EQ(run(), first);
}

TEST(WorldReset, ObjectsAreCheckedAndOnlyAddedBeforeBuild) {
  auto w = make();
  EXPECT_THROW(w->add_object(cube_at(Eigen::Vector3d::Zero())), std::logic_error);
  EXPECT_THROW(w->joint_index("elbw"), std::invalid_argument);
  EXPECT_THROW(w->command_velocity(0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(w->camera_pose("right_eye"), std::invalid_argument);
  std::unique_ptr<hebbsim::SimWorld> fresh = hebbsim::make_world(kScene);
  ObjectSpec heavy = cube_at(Eigen::Vector3d::Zero());
  heavy.mass = -1;
  EXPECT_THROW(fresh->add_object(heavy), std::invalid_argument);
}

TEST(WorldHealth, ReportsABlowUpAndDoesNotHang) {
  // A valid scene whose contact is far too stiff for its step: the cube explodes off the table.
  std::ifstream in(kScene);
  std::stringstream text;
  text << in.rdbuf();
  std::string scene = text.str();
  const std::string from = "stiffness: 5000", to = "stiffness: 5.0e7";
  ASSERT_NE(scene.find(from), std::string::npos);
  scene.replace(scene.find(from), from.size(), to);
  const std::string path = testing::TempDir() + "/unstable_scene.yaml";
  std::ofstream(path) << scene;
  std::unique_ptr<hebbsim::SimWorld> w = hebbsim::make_world(path);
  w->add_object(cube_at(Eigen::Vector3d(-0.3, -0.14, -0.05 + 0.0195)));
  w->build();
  for (int t = 0; t < 40 && w->health().empty(); ++t) w->step(0.05);
  EXPECT_NE(w->health(), "");
  const double frozen = w->time();
  w->step(0.05);  // a broken world does not go on
  EXPECT_EQ(w->time(), frozen);
  w->reset();
  EXPECT_EQ(w->health(), "");
}

TEST(WorldScene, BadScenesGiveLocatedErrorsOverTable) {
  const std::vector<Row> rows = read_csv("world_bad_scenes.csv");
  ASSERT_GE(rows.size(), 6u);
  for (const Row& row : rows) {
    const std::string file = kTables + "/bad_scenes/" + row.at("file");
    try {
      hebbsim::make_world(file);
      ADD_FAILURE() << row.at("file") << " loaded without error";
    } catch (const hebbsim::ConfigError& e) {
      EXPECT_EQ(e.where().file, file);
      EXPECT_EQ(e.where().line, std::stoi(row.at("line"))) << row.at("file") << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(row.at("message")), std::string::npos)
          << row.at("file") << ": " << e.what();
    }
  }
}

TEST(WorldVisuals, DescribeRobotTableAndObjects) {
  auto w = make(
      [&](IcubWorld& world) { world.add_object(cube_at(Eigen::Vector3d(-0.3, -0.14, -0.03))); });
  const std::vector<hebbsim::Visual> v = w->visuals();
  ASSERT_GT(v.size(), 20u);
  const hebbsim::Visual& cube = v.back();
  EXPECT_EQ(cube.shape, hebbsim::Shape::Box);
  EXPECT_TRUE(cube.size.isApprox(Eigen::Vector3d::Constant(0.04)));
  EXPECT_LT((cube.pose.translation() - Eigen::Vector3d(-0.3, -0.14, -0.03)).norm(), 1e-3);
  // The hand's shapes surround the palm frame.
  int near_palm = 0;
  for (const hebbsim::Visual& s : v)
    near_palm += (s.pose.translation() - w->hand_pose().translation()).norm() < 0.06;
  EXPECT_GE(near_palm, 2);
  // The table top is there, its surface at table_top.
  bool table = false;
  for (const hebbsim::Visual& s : v)
    table =
        table || (s.shape == hebbsim::Shape::Box &&
                  std::abs(s.pose.translation().z() + 0.5 * s.size.z() - w->table_top()) < 1e-9 &&
                  s.size.x() > 0.3);
  EXPECT_TRUE(table);
}

// ---- The table's edge (rows in tests/tables/world_table_edge.csv) ----
TEST(WorldContact, ACornerUnderTheTablesEdgeLeavesBySide) {
  for (const Row& row : read_csv("world_table_edge.csv")) {
    SCOPED_TRACE(row.at("name"));
    auto w = make([&](IcubWorld& world) { world.add_object(cube_at({-0.3, 0.0, -0.03})); });
    const auto& table = w->scene().table;
    const double x_min = table.center.x() - table.size.x() / 2, x_max = x_min + table.size.x();
    const double y_min = table.center.y() - table.size.y() / 2, y_max = y_min + table.size.y();
    const std::string edge = row.at("edge");
    const Eigen::Vector2d out = edge == "x_min"   ? Eigen::Vector2d(-1, 0)
                                : edge == "x_max" ? Eigen::Vector2d(1, 0)
                                : edge == "y_min" ? Eigen::Vector2d(0, -1)
                                                  : Eigen::Vector2d(0, 1);
    // The cube flat at `yaw`; its bottom corner a furthest out, b and c beside it.
    const Eigen::Matrix3d flat =
        Eigen::AngleAxisd(std::stod(row.at("yaw")) * kDeg, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    std::vector<Eigen::Vector3d> corners;  // cube frame
    for (int i = 0; i < 8; ++i)
      corners.emplace_back(i & 1 ? 0.02 : -0.02, i & 2 ? 0.02 : -0.02, i & 4 ? 0.02 : -0.02);
    Eigen::Vector3d a = corners[0];
    for (const auto& c : corners)
      if (c.z() < 0 && (flat * c).head<2>().dot(out) > (flat * a).head<2>().dot(out)) a = c;
    const Eigen::Vector3d b(-a.x(), a.y(), a.z()), c(a.x(), -a.y(), a.z());
    // Tipped about the diagonal b-c until a is below_mm under b and c.
    const double below = std::stod(row.at("below_mm")) / 1000;
    const double angle = std::asin(below / (0.02 * std::sqrt(2.0)));
    const Eigen::Vector3d axis = (flat * (c - b)).normalized();
    Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis) * flat;
    if ((r * a).z() > (flat * a).z()) r = Eigen::AngleAxisd(-angle, axis) * flat;
    // b and c on the top, a inset_mm inside the edge.
    const double inset = std::stod(row.at("inset_mm")) / 1000;
    const Eigen::Vector2d edge_point = edge == "x_min"   ? Eigen::Vector2d(x_min + inset, -0.3)
                                       : edge == "x_max" ? Eigen::Vector2d(x_max - inset, 0.0)
                                       : edge == "y_min" ? Eigen::Vector2d(-0.3, y_min + inset)
                                                         : Eigen::Vector2d(-0.3, y_max - inset);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = r;
    pose.translation() << edge_point - (r * a).head<2>(), w->table_top() - (r * b).z();
    ASSERT_NEAR((pose * a).z(), w->table_top() - below, 1e-9);
    w->set_object_pose(0, pose);
    // The table's push on the cube, for the 40 ms in which it tips back or over the edge.
    double hardest = 0;  // N
    for (int step = 0; step <= 20; ++step) {
      if (step > 0) w->step(0.002);
      ASSERT_EQ(w->health(), "");
      for (const hebbsim::Contact& k : w->contacts())
        if (k.link == "table") hardest = std::max(hardest, k.force);
    }
    // At most a few times the cube's weight. Kicked up from under the top (before the table
    // had sides) it was 15-30 N: 30-60 times its weight, and such kicks launched cubes at 5 m/s.
    EXPECT_LT(hardest, 5 * ObjectSpec{}.mass * 9.81);  // cube_at keeps the default mass
  }
}

}  // namespace
