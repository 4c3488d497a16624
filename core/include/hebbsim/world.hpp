// The simulated world as plugins see it: the iCub upper body at a table, objects that
// tasks add, cameras. Frame: the iCub root frame (origin at the waist, x backward,
// y to the robot's right, z up), metres and radians throughout.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <hebbsim/export.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hebbsim {

using Rgba = std::array<float, 4>;

enum class Shape { Box, Sphere, Cylinder, Capsule };

// A drawable primitive in world coordinates. Box: size = full extents; Sphere: size.x =
// radius; Cylinder and Capsule: size.x = radius, size.z = length along the local z axis.
struct Visual {
  Shape shape = Shape::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  Rgba rgba{1, 1, 1, 1};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// An object a task adds before the world is built.
struct ObjectSpec {
  std::string name;
  Shape shape = Shape::Box;                // Box, Sphere or Cylinder (upright along its local z)
  Eigen::Vector3d size{0.04, 0.04, 0.04};  // as Visual::size
  Rgba rgba{1, 0, 0, 1};
  double mass = 0.1;     // kg; ignored when fixed
  bool fixed = false;    // static: does not move, still collides
  bool collides = true;  // false: visual only (a target marker, a distractor)
  double friction = 0.5;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // where a reset puts it
};

// A pinhole camera with no distortion; optical axis along the camera frame's z.
struct CameraSpec {
  std::string name;
  int width = 320;
  int height = 240;
  double fx = 257.34, fy = 257.34, cx = 160, cy = 120;
};

// 8-bit RGB, rows top to bottom.
struct Image {
  // Columns [x0, x1) and rows [y0, y1), clipped to the image.
  struct Box {
    int x0 = 0, y0 = 0, x1 = INT_MAX, y1 = INT_MAX;
  };
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  // From World::render_coloured: every pixel outside this box is one its rule calls
  // uncoloured, so a reader of coloured pixels need look only inside. The whole image unless
  // the renderer knows better.
  Box coloured_within;
  const std::uint8_t* pixel(int x, int y) const { return &rgb[3 * (y * width + x)]; }
};

// What the pixel counters call a coloured pixel (pixel_counter.hpp, docs/vision.md). A pixel
// is of colour c when its channel c is at least min_value and exceeds each other channel more
// than `dominance` times (in steps of 1/64, so that the test is integer arithmetic). Shading
// scales all channels alike, so the ratio test holds on dark and bright faces; greys, white,
// black and skin tones fail it.
struct ColourRule {
  int min_value = 50;
  double dominance = 2.0;

  // c beats o when 64 c > dominance_64() o.
  int dominance_64() const { return static_cast<int>(std::lround(64 * dominance)); }
  bool coloured(int r, int g, int b) const {
    const int m = std::max(r, std::max(g, b));
    const int mid = std::max(std::min(r, g), std::min(std::max(r, g), b));
    return m >= min_value && 64 * m > dominance_64() * mid;
  }
};

// One joint of the arm as it is commanded (the scene's robot.command; paper Table II): the
// channels of every arm command are these joints, in this order.
struct ArmJoint {
  std::string joint;     // the world joint
  double max_speed = 0;  // deg/s: the command's range
  int neurons = 0;       // the population a network codes its velocity with
};

struct Contact {
  int object = -1;     // object id
  std::string link;    // robot link touching it ("palm", "finger", "forearm", ...) or "table"
  double force = 0.0;  // normal force, N
};

// Plugins see the world through Context: every plugin may query it (`const World&`); only
// what Context::edit_world allows changes it (tasks placing objects, actuators commanding
// joints).
class HEBBSIM_API World {
 public:
  virtual ~World();

  // ---- Building (only during plugin configure, before the first attempt) ----
  virtual int add_object(const ObjectSpec& spec) = 0;  // returns the object id

  // ---- Joints: arm (7), neck (3), eyes (2); see scenes/icub_table.yaml ----
  virtual const std::vector<std::string>& joint_names() const = 0;
  // The arm's command layout, declared once by the scene (empty: the world has none).
  virtual const std::vector<ArmJoint>& arm() const = 0;
  virtual int joint_index(const std::string& name) const = 0;           // throws when unknown
  virtual double joint_angle(int joint) const = 0;                      // rad
  virtual double joint_velocity(int joint) const = 0;                   // rad/s
  virtual std::pair<double, double> joint_limits(int joint) const = 0;  // rad
  // Velocity to hold from the next physics step on; clamped at the joint limits.
  virtual void command_velocity(int joint, double rad_per_s) = 0;
  // A joint's rotation axis now: a point on it and its unit direction, world frame
  // (for controllers such as the gaze that need more than the hand's Jacobian).
  virtual std::pair<Eigen::Vector3d, Eigen::Vector3d> joint_axis(int /*joint*/) const {
    throw std::logic_error("this world does not report joint axes");
  }

  // ---- Kinematics ----
  virtual Eigen::Isometry3d hand_pose() const = 0;  // palm frame in world
  // 6 x n geometric Jacobian of the palm (rows: linear, angular) for the given joints.
  virtual Eigen::MatrixXd hand_jacobian(const std::vector<int>& joints) const = 0;
  // The palm's pose and Jacobian (as hand_jacobian) were `joints` at `angles` (rad), every
  // other joint as now; nothing moves. For planners that search joint space (inverse
  // kinematics) before they command anything.
  struct HandAt {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    Eigen::MatrixXd jacobian;
  };
  virtual HandAt hand_at(const std::vector<int>& /*joints*/,
                         const std::vector<double>& /*angles*/) const {
    throw std::logic_error("this world has no forward kinematics (hand_at)");
  }
  virtual const std::vector<CameraSpec>& cameras() const = 0;
  virtual Eigen::Isometry3d camera_pose(const std::string& camera) const = 0;

  // ---- Objects ----
  virtual std::vector<std::string> object_names() const = 0;  // index = object id
  virtual Eigen::Isometry3d object_pose(int object) const = 0;
  virtual void set_object_pose(int object, const Eigen::Isometry3d& pose) = 0;  // at rest
  virtual std::vector<Contact> contacts() const = 0;

  // ---- Rendering ----
  virtual std::vector<Visual> visuals() const = 0;  // everything, in world coordinates
  // The camera's view now; valid until the next render() of this world.
  virtual const Image& render(const std::string& camera) const = 0;
  // The same view for a reader of coloured pixels only (the pixel counters): each pixel that
  // `rule` calls coloured in render(camera) is the same here, and every other pixel is one it
  // calls uncoloured. A world may leave out what can show no coloured pixel (the renderer
  // draws only around what can, and says where in Image::coloured_within), which is faster;
  // by default it renders everything.
  virtual const Image& render_coloured(const std::string& camera, const ColourRule& rule) const {
    (void)rule;
    return render(camera);
  }

  // ---- Time ----
  virtual double time() const = 0;  // seconds since the attempt's reset
};

}  // namespace hebbsim
