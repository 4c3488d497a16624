// A test double of hebbsim::World for the task and teacher tests: the iCub left arm as
// kinematics only (iKin DH, version 2, torso fixed; the posture and palm/finger boxes of
// scenes/icub_table.yaml), joints that integrate their commanded velocities within their
// limits, and cubes that the hand shoves kinematically (the hand's boxes are covered with
// small spheres that a cube may not penetrate; the cube slides, never tips or rotates;
// spheres and fixed objects never move). No dynamics: it answers "does the logic work";
// the Simbody world answers "does it work physically".
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <hebbsim/scheduler.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene_arm.hpp"

namespace hebbsim::testing {

class KinematicWorld : public SchedulerWorld {
 public:
  struct Object {
    ObjectSpec spec;
    Eigen::Isometry3d pose;
  };

  KinematicWorld() {
    names_ = {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
              "wrist_prosup",   "wrist_pitch",   "wrist_yaw",    "neck_pitch",
              "neck_roll",      "neck_yaw",      "eyes_tilt",    "eyes_pan"};
    const double lim[12][2] = {{-95.5, 5}, {0, 160.8}, {-37, 100}, {5.5, 106},
                               {-50, 50},  {-65, 10},  {-25, 25},  {-40, 30},
                               {-70, 60},  {-55, 55},  {-35, 15},  {-50, 50}};
    for (auto& l : lim) limits_.push_back({deg(l[0]), deg(l[1])});
    angles_.assign(12, 0.0);
    velocities_.assign(12, 0.0);
    initial_ = {deg(-5), deg(12),  deg(7), deg(95), deg(-15), deg(-50),
                deg(10), deg(-35), 0,      deg(10), 0,        0};
    // The palm and finger boxes in the palm frame (x along the fingers): points 1 cm apart.
    add_hand_points("palm", {-0.021, 0, 0.014}, {0.075, 0.056, 0.028});
    add_hand_points("finger", {0.045, 0, 0.010}, {0.057, 0.056, 0.020});
    reset();
  }

  // ---- Test controls ----
  double table_top_z = -0.05;
  std::vector<double> initial_;         // the posture reset() returns to (rad)
  std::vector<Contact> extra_contacts;  // reported by contacts() besides the computed ones
  std::vector<Object> objects;

  void reset() override {
    angles_ = initial_;
    std::fill(velocities_.begin(), velocities_.end(), 0.0);
    for (Object& o : objects) o.pose = o.spec.pose;
    time_ = 0;
    extra_contacts.clear();
  }
  void set_joint_angle(const std::string& joint, double rad) { angles_[joint_index(joint)] = rad; }
  // Integrate the commanded velocities for dt, then let the hand shove the cubes.
  void step(double dt) override {
    const int substeps = std::max(1, static_cast<int>(std::ceil(dt / 0.005)));
    for (int s = 0; s < substeps; ++s) {
      for (size_t j = 0; j < angles_.size(); ++j)
        angles_[j] = std::clamp(angles_[j] + velocities_[j] * dt / substeps, limits_[j].first,
                                limits_[j].second);
      shove();
    }
    time_ += dt;
  }

  // ---- World ----
  int add_object(const ObjectSpec& spec) override {
    objects.push_back({spec, spec.pose});
    return static_cast<int>(objects.size()) - 1;
  }
  const std::vector<std::string>& joint_names() const override { return names_; }
  const std::vector<ArmJoint>& arm() const override { return scene_arm(); }
  int joint_index(const std::string& name) const override {
    for (size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) return static_cast<int>(i);
    throw std::out_of_range("no joint " + name);
  }
  double joint_angle(int joint) const override { return angles_.at(joint); }
  double joint_velocity(int joint) const override { return velocities_.at(joint); }
  std::pair<double, double> joint_limits(int joint) const override { return limits_.at(joint); }
  void command_velocity(int joint, double rad_per_s) override { velocities_.at(joint) = rad_per_s; }

  Eigen::Isometry3d hand_pose() const override { return chain(angles_).back(); }
  Eigen::MatrixXd hand_jacobian(const std::vector<int>& joints) const override {
    // Geometric Jacobian: arm joint k (0..6) is DH row 3 + k; it turns about the z axis of
    // the frame before that row.
    const std::vector<Eigen::Isometry3d> frames = chain(angles_);
    const Eigen::Vector3d p = frames.back().translation();
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(6, joints.size());
    for (size_t c = 0; c < joints.size(); ++c) {
      if (joints[c] > 6) continue;  // head joints do not move the hand
      const Eigen::Isometry3d& f = frames[3 + joints[c]];
      const Eigen::Vector3d z = f.linear().col(2);
      j.block<3, 1>(0, c) = z.cross(p - f.translation());
      j.block<3, 1>(3, c) = z;
    }
    return j;
  }
  const std::vector<CameraSpec>& cameras() const override { return cameras_; }
  Eigen::Isometry3d camera_pose(const std::string&) const override {
    throw std::logic_error("KinematicWorld has no cameras");
  }
  std::vector<std::string> object_names() const override {
    std::vector<std::string> out;
    for (const Object& o : objects) out.push_back(o.spec.name);
    return out;
  }
  Eigen::Isometry3d object_pose(int object) const override { return objects.at(object).pose; }
  void set_object_pose(int object, const Eigen::Isometry3d& pose) override {
    objects.at(object).pose = pose;
  }
  std::vector<Contact> contacts() const override {
    std::vector<Contact> out = extra_contacts;
    const Eigen::Isometry3d hand = hand_pose();
    for (size_t i = 0; i < objects.size(); ++i) {
      const Object& o = objects[i];
      if (!o.spec.collides) continue;
      for (const auto& [link, points] : hand_points_) {
        bool touching = false;
        for (const Eigen::Vector3d& p : points)
          touching = touching || distance(o, hand * p) < kPointRadius + 1e-3;
        if (touching) out.push_back({static_cast<int>(i), link, 1.0});
      }
    }
    return out;
  }
  std::vector<Visual> visuals() const override {
    std::vector<Visual> out;
    for (const Object& o : objects) out.push_back({o.spec.shape, o.spec.size, o.spec.rgba, o.pose});
    return out;
  }
  const Image& render(const std::string&) const override {
    throw std::logic_error("KinematicWorld does not render");
  }
  double time() const override { return time_; }

 private:
  static constexpr double kPointRadius = 0.006;
  static double deg(double d) { return d * M_PI / 180; }

  void add_hand_points(const std::string& link, const Eigen::Vector3d& centre,
                       const Eigen::Vector3d& size) {
    std::vector<Eigen::Vector3d> points;
    const Eigen::Vector3d inner = size - Eigen::Vector3d::Constant(2 * kPointRadius);
    Eigen::Vector3i n;
    for (int k = 0; k < 3; ++k)
      n[k] = std::max(1, static_cast<int>(std::ceil(inner[k] / 0.01)) + 1);
    for (int a = 0; a < n[0]; ++a)
      for (int b = 0; b < n[1]; ++b)
        for (int c = 0; c < n[2]; ++c) {
          Eigen::Vector3d f(n[0] > 1 ? double(a) / (n[0] - 1) - 0.5 : 0,
                            n[1] > 1 ? double(b) / (n[1] - 1) - 0.5 : 0,
                            n[2] > 1 ? double(c) / (n[2] - 1) - 0.5 : 0);
          points.push_back(centre + inner.cwiseProduct(f));
        }
    hand_points_.emplace_back(link, points);
  }

  // Base, then the frame after each DH row (3 torso rows held at 0, then the 7 arm rows).
  static std::vector<Eigen::Isometry3d> chain(const std::vector<double>& q) {
    static const double dh[10][4] = {
        {0.032, 0, 90, 0},       {0, -0.0055, 90, -90}, {0.0233647, -0.1433, -90, 105},
        {0, 0.10774, -90, 90},   {0, 0, 90, -90},       {0.015, 0.15228, -90, 75},
        {-0.015, 0, 90, 0},      {0, 0.1413, 90, -90},  {0, 0, 90, 90},
        {0.0625, -0.02598, 0, 0}};
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
    std::vector<Eigen::Isometry3d> frames{t};
    for (int k = 0; k < 10; ++k) {
      const double theta = (k < 3 ? 0.0 : q[k - 3]) + deg(dh[k][3]);
      Eigen::Isometry3d row = Eigen::Isometry3d::Identity();
      row.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
      row.translate(Eigen::Vector3d(dh[k][0], 0, dh[k][1]));
      row.rotate(Eigen::AngleAxisd(deg(dh[k][2]), Eigen::Vector3d::UnitX()));
      t = t * row;
      frames.push_back(t);
    }
    return frames;
  }

  // Distance from a point to an object's surface (boxes axis-aligned in their own frame).
  static double distance(const Object& o, const Eigen::Vector3d& p) {
    const Eigen::Vector3d local = o.pose.inverse() * p;
    if (o.spec.shape == Shape::Sphere) return local.norm() - o.spec.size.x();
    const Eigen::Vector3d outside =
        (local.cwiseAbs() - o.spec.size / 2).cwiseMax(Eigen::Vector3d::Zero());
    return outside.norm();
  }

  // A movable box that a hand point overlaps is moved horizontally out of it (the table
  // is infinite here: the tasks judge "off the table" themselves).
  void shove() {
    const Eigen::Isometry3d hand = hand_pose();
    for (Object& o : objects) {
      if (o.spec.fixed || !o.spec.collides || o.spec.shape != Shape::Box) continue;
      for (const auto& [link, points] : hand_points_)
        for (const Eigen::Vector3d& local : points) shove(o, hand * local);
    }
  }
  void shove(Object& o, const Eigen::Vector3d& h) {
    const double radius = kPointRadius;
    const Eigen::Vector3d c = o.pose.translation();
    const Eigen::Vector3d half = o.spec.size / 2;
    if (h.z() > c.z() + half.z() + radius || h.z() < c.z() - half.z()) return;
    // The point's circle at the height of the cube's side against the square.
    const double above = h.z() - c.z() - half.z();
    const double r = above > 0 ? std::sqrt(std::max(0.0, radius * radius - above * above)) : radius;
    const Eigen::Vector2d d = h.head<2>() - c.head<2>();
    const Eigen::Vector2d nearest = d.cwiseMax(-half.head<2>()).cwiseMin(half.head<2>());
    const Eigen::Vector2d gap = d - nearest;
    Eigen::Vector2d shift = Eigen::Vector2d::Zero();
    if (gap.norm() > 1e-9) {
      if (gap.norm() < r) shift = -gap / gap.norm() * (r - gap.norm());
    } else {  // inside the square: out along the shallower axis
      const Eigen::Vector2d depth = half.head<2>() - d.cwiseAbs();
      const int axis = depth.x() < depth.y() ? 0 : 1;
      shift[axis] = -(depth[axis] + r) * (d[axis] >= 0 ? 1 : -1);
    }
    o.pose.translation().head<2>() += shift;
  }

  std::vector<std::string> names_;
  std::vector<std::pair<double, double>> limits_;
  std::vector<double> angles_, velocities_;
  std::vector<CameraSpec> cameras_;
  std::vector<std::pair<std::string, std::vector<Eigen::Vector3d>>> hand_points_;
  double time_ = 0;
};

}  // namespace hebbsim::testing
