// Penalty contact between the robot's collision spheres, the objects, the table top and
// the floor, as one Simbody custom force on the objects. The robot and the objects live in
// two Simbody systems (world/icub_world.hpp): a query takes the objects' state and reads the
// robot's links from the kinematics the world keeps (world/link_kinematics.hpp).
//
// Why not Simbody's CompliantContactSubsystem: it has no sphere-box tracker, and a cube as
// a triangle mesh goes through the elastic-foundation model, whose stiffness depends on the
// tessellation and which costs far more per step. The shapes here are few and simple
// (spheres, boxes, upright cylinders, two planes), so exact closest-point tests are cheap:
// box corners and cylinder rim points against the planes, sphere against box / cylinder /
// sphere / plane, corners and rim points inside another box or cylinder.
//
// Model per contact point: normal force f = max(0, k*depth + c*depth_rate), friction
// -mu*f*v_t/max(|v_t|, v_eps) (Coulomb, viscous below v_eps), mu = sqrt(mu_a*mu_b).
#pragma once

#include <simbody/Simbody.h>

#include <hebbsim/world.hpp>
#include <string>
#include <vector>

#include "world/link_kinematics.hpp"

namespace hebbsim::world {

// Stiffness and damping are for a body of reference_mass and scale with the (lighter)
// moving body's mass, so that every object has the same contact frequencies: stable at
// the step whatever its mass, with the same sink depth at rest (about 0.05 mm).
struct ContactParams {
  double stiffness = 5000;            // N/m
  double damping = 10;                // N s/m
  double reference_mass = 0.1;        // kg
  double transition_velocity = 0.01;  // m/s
};

// A collision sphere on a robot link (kinematically driven: it pushes, it is not pushed).
struct RobotSphere {
  SimTK::MobilizedBodyIndex body;  // in the robot system
  SimTK::Vec3 center;              // in the body frame
  double radius = 0;
  std::string name;  // "palm", "finger", ...
};

// An object as the contact model sees it.
struct Body {
  Shape shape = Shape::Box;
  SimTK::Vec3 half{0.02, 0.02, 0.02};  // box half extents; sphere: x = radius; cylinder:
                                       // x = y = radius, z = half height (along local z)
  double friction = 0.5;
  bool dynamic = false;            // a free Simbody body; otherwise fixed at `pose`
  double mass = 0;                 // kg, dynamic bodies
  SimTK::MobilizedBodyIndex body;  // dynamic bodies, in the objects system
  SimTK::Transform pose;           // fixed objects only
};

// The table top: a plane at height `top` over a rectangle (x, y limits).
struct TablePlane {
  double top = 0, thickness = 0.03, x_min = 0, x_max = 0, y_min = 0, y_max = 0, friction = 0.5;
};

// Who touches whom: `object` against another object, a robot sphere, the table or floor.
struct ContactPoint {
  enum class Other { Object, Robot, Table, Floor };
  int object = -1;  // the body pushed along +normal
  Other other_kind = Other::Table;
  int other = -1;           // object index or robot sphere index
  SimTK::Vec3 point;        // ground frame
  SimTK::Vec3 normal;       // unit, from the other towards `object`
  double depth = 0;         // m
  double normal_force = 0;  // N, >= 0
  double stiffness = 0;     // N/m, of this contact (see ContactParams)
  SimTK::Vec3 force;        // on `object` (the other gets -force), ground frame
};

// A robot sphere on or just above the table (for the arm's force limit, not a force).
struct RobotTableContact {
  int sphere = -1;
  SimTK::Vec3 point;
  double depth = 0;  // < 0: a gap
};

class ContactModel {
 public:
  // `robot`: the robot's link poses and velocities, kept current by the world.
  ContactModel(const LinkKinematics& robot, const SimTK::SimbodyMatterSubsystem& objects,
               ContactParams params, TablePlane table, double floor_z, double floor_friction);

  // Spheres of one body must be consecutive.
  void set_robot(std::vector<RobotSphere> spheres);
  std::vector<Body>& bodies() { return bodies_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<RobotSphere>& robot() const { return robot_; }

  // Every touching pair (the objects realized to Velocity).
  void evaluate(const SimTK::State& objects, std::vector<ContactPoint>& out) const;
  // The robot's spheres in objects, as evaluate() finds them, but geometry only: depth,
  // point, normal and stiffness, no forces.
  void robot_touches(const SimTK::State& objects, std::vector<ContactPoint>& out) const;
  // Robot spheres over the table top closer to it than `margin` (or in it).
  void robot_on_table(double margin, std::vector<RobotTableContact>& out) const;
  // Whether a robot sphere is within `margin` of a dynamic body.
  bool robot_near_dynamic(const SimTK::State& objects, double margin) const;
  double stiffness() const { return params_.stiffness; }
  // Add the contact forces to the dynamic bodies (the objects system's body forces).
  void apply(const SimTK::State& objects, SimTK::Vector_<SimTK::SpatialVec>& body_forces) const;

  SimTK::Vec3 sphere_center(int sphere) const;

 private:
  struct Kin {
    SimTK::Transform X;
    SimTK::SpatialVec V;  // angular, linear (of the body origin), ground frame
  };
  Kin kinematics_of_body(const SimTK::State& objects, int index) const;
  // The robot's spheres grouped by body, with a bounding sphere to skip far-away bodies.
  struct Group {
    SimTK::MobilizedBodyIndex body;
    int first = 0, count = 0;
    SimTK::Vec3 center;  // body frame
    double radius = 0;
  };
  // The radius of body `index`'s bounding sphere.
  double reach(int index) const;
  // Whether a link's spheres (group g, its link at X) can reach body `index`, or come within
  // `margin` of it: bounding spheres.
  bool may_touch(const Group& g, const SimTK::Transform& X, int index, const Kin& kin,
                 double margin = 0) const;
  static SimTK::Vec3 velocity_at(const Kin& k, const SimTK::Vec3& p);
  // Fill depth_rate-dependent force fields of `c` from the relative velocity.
  void finish(ContactPoint& c, const SimTK::Vec3& v_rel, double mu) const;
  // Stiffness scale of a contact of body `a` with body `b` (-1: robot, table, floor).
  double scale(int a, int b) const;
  void planes(const SimTK::State& objects, int index, std::vector<ContactPoint>& out) const;
  // Whether a sphere touches body `index`; if so, c's depth, normal (towards the body) and
  // point.
  bool sphere_touches(const SimTK::Vec3& center, double radius, int index, const Kin& kin,
                      ContactPoint& c) const;
  // The contact of a sphere with body `index`, if they touch; sphere_kin() gives the
  // kinematics of the sphere's body, asked for only then.
  template <class SphereKin>
  void sphere_against(const SimTK::Vec3& center, double radius, SphereKin&& sphere_kin, int index,
                      const Kin& kin, ContactPoint::Other kind, int other, double mu,
                      std::vector<ContactPoint>& out) const;
  // Corners (rim points) of box (cylinder) a inside box or cylinder b.
  void hull_against_hull(int a, const Kin& ka, int b, const Kin& kb,
                         std::vector<ContactPoint>& out) const;

  const LinkKinematics& robot_links_;
  const SimTK::SimbodyMatterSubsystem& object_matter_;
  ContactParams params_;
  TablePlane table_;
  double floor_z_;
  double floor_friction_;
  std::vector<RobotSphere> robot_;
  std::vector<Group> groups_;
  std::vector<Body> bodies_;
};

// The custom force handing the contact forces to the objects system. It reads the robot
// where it is when the objects' forces are computed (the world keeps the two in step).
class ContactForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit ContactForce(const ContactModel& model) : model_(model) {}
  void calcForce(const SimTK::State& objects, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    model_.apply(objects, body_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const ContactModel& model_;
};

}  // namespace hebbsim::world
