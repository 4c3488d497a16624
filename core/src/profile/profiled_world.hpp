// The world as plugins see it in a profiled run: every call forwarded to the real world,
// its CPU time charged to "world queries" (render() to "render"), so that a plugin's own
// part is what it computes itself.
#pragma once

#include <hebbsim/world.hpp>

#include "profile/profile.hpp"

namespace hebbsim {

class ProfiledWorld : public World {
 public:
  ProfiledWorld(World& world, Profile& profile)
      : w_(world),
        p_(&profile),
        queries_(profile.part("world queries")),
        render_(profile.part("render")) {}

  int add_object(const ObjectSpec& spec) override { return q(), w_.add_object(spec); }
  const std::vector<std::string>& joint_names() const override { return q(), w_.joint_names(); }
  const std::vector<ArmJoint>& arm() const override { return q(), w_.arm(); }
  int joint_index(const std::string& name) const override { return q(), w_.joint_index(name); }
  double joint_angle(int joint) const override { return q(), w_.joint_angle(joint); }
  double joint_velocity(int joint) const override { return q(), w_.joint_velocity(joint); }
  std::pair<double, double> joint_limits(int joint) const override {
    return q(), w_.joint_limits(joint);
  }
  void command_velocity(int joint, double rad_per_s) override {
    q(), w_.command_velocity(joint, rad_per_s);
  }
  std::pair<Eigen::Vector3d, Eigen::Vector3d> joint_axis(int joint) const override {
    return q(), w_.joint_axis(joint);
  }
  Eigen::Isometry3d hand_pose() const override { return q(), w_.hand_pose(); }
  Eigen::MatrixXd hand_jacobian(const std::vector<int>& joints) const override {
    return q(), w_.hand_jacobian(joints);
  }
  HandAt hand_at(const std::vector<int>& joints, const std::vector<double>& angles) const override {
    return q(), w_.hand_at(joints, angles);
  }
  const std::vector<CameraSpec>& cameras() const override { return q(), w_.cameras(); }
  Eigen::Isometry3d camera_pose(const std::string& camera) const override {
    return q(), w_.camera_pose(camera);
  }
  std::vector<std::string> object_names() const override { return q(), w_.object_names(); }
  Eigen::Isometry3d object_pose(int object) const override { return q(), w_.object_pose(object); }
  void set_object_pose(int object, const Eigen::Isometry3d& pose) override {
    q(), w_.set_object_pose(object, pose);
  }
  std::vector<Contact> contacts() const override { return q(), w_.contacts(); }
  std::vector<Visual> visuals() const override { return q(), w_.visuals(); }
  const Image& render(const std::string& camera) const override {
    ProfileScope scope(p_, render_);
    return w_.render(camera);
  }
  const Image& render_coloured(const std::string& camera, const ColourRule& rule) const override {
    ProfileScope scope(p_, render_);
    return w_.render_coloured(camera, rule);
  }
  double time() const override { return q(), w_.time(); }

 private:
  // A scope charging the rest of the full expression to "world queries".
  ProfileScope q() const { return ProfileScope(p_, queries_); }

  World& w_;
  Profile* p_;
  int queries_, render_;
};

}  // namespace hebbsim
