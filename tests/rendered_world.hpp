// A test double of hebbsim::World for the renderer and the sensors: a settable list of
// visuals, cameras at settable poses, and joints at settable angles; rendered with the real
// (core-internal) renderer. No physics: the parts of World a sensor test does not need
// throw. hebbsim/testing.hpp's FakeWorld is the installed one, without a renderer.
#pragma once

#include <hebbsim/scheduler.hpp>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/renderer.hpp"
#include "scene_arm.hpp"

namespace hebbsim::testing {

// The left eye of the scene: 320 x 240, fx = fy = 257.34, cx = 160, cy = 120.
inline CameraSpec left_eye_spec() {
  CameraSpec eye;
  eye.name = "left_eye";
  return eye;
}

class RenderedWorld : public SchedulerWorld {
 public:
  RenderedWorld() {
    joint_names_ = {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
                    "wrist_prosup",   "wrist_pitch",   "wrist_yaw",    "neck_pitch",
                    "neck_roll",      "neck_yaw",      "eyes_tilt",    "eyes_pan"};
    angles_.assign(joint_names_.size(), 0.0);
    add_camera(left_eye_spec(), Eigen::Isometry3d::Identity());
  }

  // ---- Test controls ----
  std::vector<Visual> scene;
  void add_camera(const CameraSpec& spec, const Eigen::Isometry3d& pose) {
    cameras_.push_back(spec);
    poses_[spec.name] = pose;
  }
  void set_camera_pose(const std::string& camera, const Eigen::Isometry3d& pose) {
    poses_.at(camera) = pose;
  }
  void set_joint_angle(const std::string& joint, double rad) { angles_[joint_index(joint)] = rad; }

  // ---- World ----
  int add_object(const ObjectSpec& spec) override {
    Visual visual;
    visual.shape = spec.shape;
    visual.size = spec.shape == Shape::Sphere ? Eigen::Vector3d(spec.size.x(), 0, 0) : spec.size;
    visual.rgba = spec.rgba;
    visual.pose = spec.pose;
    scene.push_back(visual);
    return static_cast<int>(scene.size()) - 1;
  }
  const std::vector<std::string>& joint_names() const override { return joint_names_; }
  const std::vector<ArmJoint>& arm() const override { return arm_; }
  int joint_index(const std::string& name) const override {
    for (size_t i = 0; i < joint_names_.size(); ++i)
      if (joint_names_[i] == name) return static_cast<int>(i);
    throw std::out_of_range("no joint " + name);
  }
  double joint_angle(int joint) const override { return angles_.at(joint); }
  double joint_velocity(int) const override { return 0.0; }
  std::pair<double, double> joint_limits(int) const override { return {-3.2, 3.2}; }
  void command_velocity(int, double) override { unsupported("command_velocity"); }
  Eigen::Isometry3d hand_pose() const override { unsupported("hand_pose"); }
  Eigen::MatrixXd hand_jacobian(const std::vector<int>&) const override {
    unsupported("hand_jacobian");
  }
  const std::vector<CameraSpec>& cameras() const override { return cameras_; }
  Eigen::Isometry3d camera_pose(const std::string& camera) const override {
    return poses_.at(camera);
  }
  std::vector<std::string> object_names() const override {
    std::vector<std::string> names;
    for (size_t i = 0; i < scene.size(); ++i) names.push_back("visual" + std::to_string(i));
    return names;
  }
  Eigen::Isometry3d object_pose(int object) const override { return scene.at(object).pose; }
  void set_object_pose(int object, const Eigen::Isometry3d& pose) override {
    scene.at(object).pose = pose;
  }
  std::vector<Contact> contacts() const override { return {}; }
  std::vector<Visual> visuals() const override { return scene; }
  const Image& render(const std::string& camera) const override {
    for (const CameraSpec& spec : cameras_)
      if (spec.name == camera) return renderer_.render(scene, spec, poses_.at(camera));
    throw std::out_of_range("no camera " + camera);
  }
  double time() const override { return 0.0; }
  void reset() override {}  // nothing moves by itself here
  void step(double) override {}

 private:
  [[noreturn]] static void unsupported(const char* what) {
    throw std::logic_error(std::string("RenderedWorld has no ") + what);
  }
  std::vector<std::string> joint_names_;
  std::vector<ArmJoint> arm_ = scene_arm();
  std::vector<double> angles_;
  std::vector<CameraSpec> cameras_;
  std::map<std::string, Eigen::Isometry3d> poses_;
  mutable Renderer renderer_;
};

// Helpers for placing things in front of a camera at the identity pose (camera frame =
// world frame: x right, y down, z forward).
inline Visual box_at(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, Rgba rgba) {
  Visual v;
  v.shape = Shape::Box;
  v.size = size;
  v.rgba = rgba;
  v.pose.translation() = centre;
  return v;
}

inline Visual sphere_at(const Eigen::Vector3d& centre, double radius, Rgba rgba) {
  Visual v;
  v.shape = Shape::Sphere;
  v.size = {radius, 0, 0};
  v.rgba = rgba;
  v.pose.translation() = centre;
  return v;
}

}  // namespace hebbsim::testing
