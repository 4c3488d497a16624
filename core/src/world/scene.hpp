// The scene file (scenes/icub_table.yaml) as plain data, checked on load: unknown keys,
// missing fields and bad values are ConfigErrors at their FILE:LINE:COL.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <hebbsim/config.hpp>
#include <hebbsim/world.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hebbsim::scene {

// One standard-DH link: Rz(theta + offset) Tz(d) Tx(a) Rx(alpha); angles in rad.
struct DhLink {
  std::string joint;
  double a = 0, d = 0, alpha = 0, offset = 0;
  std::optional<double> fixed;  // welded at this angle (the torso)
  double lower = 0, upper = 0;  // joint limits, rad
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // root frame, reference posture
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  // principal moments about the com
};

struct Chain {
  std::string name;
  std::vector<DhLink> links;
};

// A shape on a link, in the root frame at the reference posture (all joints at 0).
struct Part {
  std::string link;  // a joint name, or "ground"
  Shape shape = Shape::Box;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // box, sphere
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    // box: full extents
  Eigen::Vector3d from = Eigen::Vector3d::Zero(),
                  to = Eigen::Vector3d::Zero();  // capsule, cylinder
  double radius = 0;
  Rgba rgba{1, 1, 1, 1};
  std::string contact;  // contact name ("palm", ...); empty: visual only
};

struct Camera {
  CameraSpec spec;
  std::string link;  // camera on a link (its DH frame), or fixed:
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), look_at = -Eigen::Vector3d::UnitX();
};

struct Physics {
  double step = 0.001;
  double guard_period = 0.002;
  Eigen::Vector3d gravity{0, 0, -9.81};
  double stiffness = 5000, damping = 10, reference_mass = 0.1, transition_velocity = 0.01;
  double arm_force_limit = 8;
  double max_speed = 5;
  // Objects at rest and out of the robot's reach stop being integrated until something may
  // touch them (docs/world.md). A sleeping object keeps its pose exactly, where an
  // integrated one creeps by micrometres: `sleep: false` gives the results of before.
  struct Sleep {
    bool enabled = true;
    double after = 0.05;    // s that every free object must stay slower than below
    double speed = 1e-3;    // m/s, of each free object's origin
    double spin = 1e-2;     // rad/s
    double margin = 0.002;  // m: a robot sphere this close to a free object wakes the objects
  } sleep;
};

struct Table {
  Eigen::Vector2d center{-0.3, 0}, size{0.4, 0.7};
  double top = -0.05, thickness = 0.03, leg_radius = 0.02, friction = 0.5;
  Rgba rgba{0.6, 0.45, 0.3, 1};
};

struct Floor {
  double z = -0.6, size = 3.0;
  Rgba rgba{0.45, 0.45, 0.47, 1};
};

struct Scene {
  std::string file;
  Physics physics;
  Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
  std::vector<Chain> chains;
  std::string hand_link;
  std::vector<Part> parts;
  std::map<std::string, double> posture;  // joint -> rad
  Table table;
  Floor floor;
  std::vector<Camera> cameras;
  std::vector<ArmJoint> command;  // robot.command: the arm as commanded (may be empty)
};

// Parse and check a scene file. Throws ConfigError located in the file.
Scene load(const std::string& path);

// The joints the world exposes, in this order (see hebbsim/world.hpp).
const std::vector<std::string>& joint_order();

}  // namespace hebbsim::scene
