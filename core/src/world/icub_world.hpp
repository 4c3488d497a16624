// SimWorld on Simbody: the iCub upper body (left arm and head from the iKin DH tables,
// torso welded), a table, the objects tasks add, cameras. See docs/world.md.
//
// Control: every joint is driven kinematically at the commanded velocity (the paper
// commands joint velocities, and the real iCub's velocity loop tracks them closely): its
// angle advances by rate * step, exactly as a prescribed Motion::Steady would under the
// semi-explicit Euler step. The arm is not pushed back by what it touches; instead it is
// force-limited like a torque-limited servo: a link pressing on the table or an object with
// more than physics.arm_force_limit stops moving further into it (it may still slide along
// it). Joint limits stop a joint exactly at the limit. Objects are free bodies integrated
// with fixed-step semi-explicit Euler under gravity and penalty contact (world/contact.hpp).
//
// Two Simbody systems: the robot (its model only: its motion is prescribed, so nothing in it
// is integrated, and LinkKinematics computes its link poses and velocities from the angles
// and rates as Simbody's realization would) and the free objects (integrated). The objects
// feel the robot only through contact, so they move exactly as in one system holding both,
// and each step is spared the robot's dynamics (articulated-body inertias and accelerations
// of every link).
#pragma once

#include <simbody/Simbody.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim_world.hpp"
#include "world/contact.hpp"
#include "world/link_kinematics.hpp"
#include "world/scene.hpp"

namespace hebbsim::world {

class IcubWorld : public SimWorld {
 public:
  explicit IcubWorld(scene::Scene scene);
  ~IcubWorld() override;

  int add_object(const ObjectSpec& spec) override;

  const std::vector<std::string>& joint_names() const override { return joint_names_; }
  const std::vector<ArmJoint>& arm() const override { return scene_.command; }
  int joint_index(const std::string& name) const override;
  double joint_angle(int joint) const override;
  double joint_velocity(int joint) const override;
  std::pair<double, double> joint_limits(int joint) const override;
  void command_velocity(int joint, double rad_per_s) override;
  std::pair<Eigen::Vector3d, Eigen::Vector3d> joint_axis(int joint) const override;

  Eigen::Isometry3d hand_pose() const override;
  Eigen::MatrixXd hand_jacobian(const std::vector<int>& joints) const override;
  HandAt hand_at(const std::vector<int>& joints, const std::vector<double>& angles) const override;
  const std::vector<CameraSpec>& cameras() const override { return camera_specs_; }
  Eigen::Isometry3d camera_pose(const std::string& camera) const override;

  std::vector<std::string> object_names() const override;
  Eigen::Isometry3d object_pose(int object) const override;
  void set_object_pose(int object, const Eigen::Isometry3d& pose) override;
  std::vector<Contact> contacts() const override;

  std::vector<Visual> visuals() const override;
  double time() const override;

  void build() override;
  void reset() override;
  void step(double dt) override;
  std::string health() const override;

  // ---- For tests and tools ----
  const scene::Scene& scene() const { return scene_; }
  // The robot's collision spheres now: centre (world) and radius, with their names.
  struct SphereNow {
    Eigen::Vector3d center;
    double radius;
    std::string name;
  };
  std::vector<SphereNow> robot_spheres() const;
  double table_top() const { return scene_.table.top; }
  // Set joint angles directly (rad, clamped to the limits), at rest; for tests.
  void set_joint_angles(const std::vector<double>& angles);
  // Whether the free objects sleep now (physics.sleep: held, not integrated).
  bool objects_asleep() const { return asleep_; }
  // Whether the link poses and velocities the guards, contact and pose queries read are, to
  // the bit, the ones Simbody realizes from the same angles and rates (and the joints' fixed
  // frames its own).
  bool link_kinematics_is_simbodys() const;

 private:
  struct Joint {
    std::string name;
    double lower = 0, upper = 0;
    SimTK::MobilizedBody::Pin mobod;  // in the robot system
  };
  struct PartOnBody {
    scene::Part part;
    SimTK::MobilizedBodyIndex body;  // Ground for fixed parts
    Eigen::Isometry3d in_body;       // pose of the shape (z along capsules) in the body frame
  };
  struct Object {
    ObjectSpec spec;
    int contact_index = -1;            // in contact_->bodies(), -1 when it does not collide
    SimTK::MobilizedBody::Free mobod;  // valid for free, colliding objects (objects system)
    Eigen::Isometry3d static_pose = Eigen::Isometry3d::Identity();  // for the others
  };

  // Each robot link's pose at all joints 0 and its body, by link name ("ground" too).
  struct RobotFrames {
    std::map<std::string, Eigen::Isometry3d> reference;
    std::map<std::string, SimTK::MobilizedBodyIndex> body_of;
  };

  // build()'s steps: the robot (one Pin per DH joint, rotating about the previous frame's z
  // axis); the contact model (table, floor, the spheres covering the robot's parts); the
  // objects' bodies in it.
  RobotFrames build_robot();
  void build_contact(const RobotFrames& robot);
  void build_objects();
  void require_built(const char* what) const;
  void check_joint(int joint) const;
  void check_object(int object) const;
  const SimTK::State& object_state() const;
  Eigen::Isometry3d body_pose(SimTK::MobilizedBodyIndex body) const;
  // A joint's origin and axis in ground, its parent body being at X_GP.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> joint_axis_under(int joint,
                                                               const SimTK::Transform& X_GP) const;
  Eigen::MatrixXd hand_jacobian(const std::vector<int>& joints, const LinkKinematics& links) const;
  // The velocities to prescribe over the next `h` seconds: commands, stopped at the joint
  // limits and by the arm's force limit.
  std::vector<double> guarded_rates(double h) const;
  void prescribe(const std::vector<double>& rates, double h);
  // The objects' derivatives depend on the robot through contact: recompute them.
  void robot_changed(SimTK::Stage stage);
  // The objects and the robot to time t, one integrator step at a time, so that each step
  // of the objects starts from contact with the robot where it is then.
  void advance(double t);
  void advance_robot(double h);
  void place_object(SimTK::State& state, int object, const Eigen::Isometry3d& pose);
  // physics.sleep: whether a robot link may come near a free object within the next h; after
  // a guard period, counting how long the free objects have been at rest and putting them to
  // sleep; waking them, from where they lie, at rest.
  bool robot_may_reach(double h) const;
  void settle(double h);
  void sleep_objects();
  void wake_objects();
  std::string check_health() const;

  scene::Scene scene_;
  std::vector<std::string> joint_names_;
  std::vector<CameraSpec> camera_specs_;
  std::vector<Object> objects_;
  std::vector<double> commanded_;
  bool built_ = false;

  // The robot's Simbody model: its Pins (joints_) and the fixed frames LinkKinematics copies;
  // never realized in a run, only to check LinkKinematics against it.
  SimTK::MultibodySystem robot_system_;
  SimTK::SimbodyMatterSubsystem robot_matter_;
  // The robot's motion: joint angles (rad) and prescribed rates (rad/s), per joint, and the
  // link poses and velocities every query and contact reads, kept from them.
  std::vector<double> angles_, rates_;
  LinkKinematics links_;
  SimTK::MultibodySystem object_system_;
  SimTK::SimbodyMatterSubsystem object_matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::unique_ptr<ContactModel> contact_;
  std::vector<Joint> joints_;
  std::vector<SimTK::MobilizedBodyIndex> joint_body_;  // per joint
  std::vector<int> hand_chain_;                        // joints moving the palm, base first
  std::map<SimTK::MobilizedBodyIndex, std::vector<int>> body_chain_;  // joints moving a body
  std::string health_;
  SimTK::MobilizedBodyIndex hand_body_;
  std::vector<PartOnBody> parts_;
  std::vector<SimTK::MobilizedBodyIndex> camera_body_;              // invalid for fixed cameras
  std::unique_ptr<SimTK::SemiExplicitEulerIntegrator> integrator_;  // the objects'
  bool free_objects_ = false;  // if not, nothing is integrated (the integrator is not stepped)
  double time_ = 0;
  bool asleep_ = false;      // the free objects are held, not integrated (physics.sleep)
  double at_rest_s_ = 0;     // how long they have all been slower than physics.sleep's limits
  double robot_extent_ = 0;  // m: every robot sphere lies this close to the base origin
  SimTK::State default_robot_, default_objects_;
  mutable LinkKinematics scratch_links_;  // hand_at's: the robot at other joint angles
};

}  // namespace hebbsim::world
