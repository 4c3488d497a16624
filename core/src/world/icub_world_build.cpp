// Building the iCub world (world/icub_world.hpp): the robot's bodies from the scene's DH
// chains, the contact model with the spheres covering the robot, the objects. Running it and
// reading it back are in icub_world.cpp.
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "world/icub_world.hpp"
#include "world/simtk_eigen.hpp"

namespace hebbsim {
namespace world {

namespace {

Eigen::Isometry3d dh(double a, double d, double alpha, double theta) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(a, 0, d));  // Tz(d) Tx(a) commute
  T.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return T;
}

// A frame at `center` whose z axis runs from `from` to `to` (capsules, cylinders).
Eigen::Isometry3d segment_frame(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = 0.5 * (from + to);
  X.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (to - from).normalized())
          .toRotationMatrix();
  return X;
}

// Mass properties in the body frame from a centre of mass and principal moments given in
// the root frame at the reference posture (X_ref = the body's pose there).
SimTK::MassProperties mass_properties(double mass, const Eigen::Vector3d& com_ref,
                                      const Eigen::Vector3d& moments,
                                      const Eigen::Isometry3d& X_ref) {
  const Eigen::Vector3d c = X_ref.inverse() * com_ref;
  const Eigen::Matrix3d R = X_ref.linear().transpose();
  Eigen::Matrix3d I = R * moments.asDiagonal() * R.transpose();
  I += mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() -
               c * c.transpose());  // about the body origin
  SimTK::Mat33 M;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) M(r, k) = 0.5 * (I(r, k) + I(k, r));
  return SimTK::MassProperties(mass, to_simtk(c), SimTK::Inertia(M));
}

SimTK::MassProperties object_mass(const ObjectSpec& spec) {
  const double m = spec.mass;
  if (spec.shape == Shape::Sphere) {
    const double r = spec.size.x();
    return SimTK::MassProperties(m, Vec3(0), SimTK::Inertia(0.4 * m * r * r));
  }
  const Eigen::Vector3d& s = spec.size;
  if (spec.shape == Shape::Cylinder) {  // solid, radius s.x, height s.z
    const double r2 = s.x() * s.x(), side = m / 12 * (3 * r2 + s.z() * s.z());
    return SimTK::MassProperties(m, Vec3(0), SimTK::Inertia(side, side, m / 2 * r2));
  }
  return SimTK::MassProperties(m, Vec3(0),
                               SimTK::Inertia(m / 12 * (s.y() * s.y() + s.z() * s.z()),
                                              m / 12 * (s.x() * s.x() + s.z() * s.z()),
                                              m / 12 * (s.x() * s.x() + s.y() * s.y())));
}

// Collision spheres covering a part, in the part's own frame (z along capsules), spaced
// at most one radius apart so that the surface between them dips by under 14 % of r.
std::vector<std::pair<Eigen::Vector3d, double>> cover_with_spheres(const scene::Part& part) {
  std::vector<std::pair<Eigen::Vector3d, double>> out;
  auto spread = [](double half_span, double r) {
    std::vector<double> at;
    const double room = std::max(0.0, half_span - r);
    const int n = room <= 0 ? 1 : static_cast<int>(std::ceil(2 * room / r)) + 1;
    for (int i = 0; i < n; ++i) at.push_back(n == 1 ? 0.0 : -room + 2 * room * i / (n - 1));
    return at;
  };
  switch (part.shape) {
    case Shape::Sphere:
      out.push_back({Eigen::Vector3d::Zero(), part.radius});
      break;
    case Shape::Capsule:
    case Shape::Cylinder: {
      const double half = 0.5 * (part.to - part.from).norm();
      for (double z : spread(half + part.radius, part.radius))
        out.push_back({Eigen::Vector3d(0, 0, z), part.radius});
      break;
    }
    case Shape::Box: {
      const Eigen::Vector3d h = 0.5 * part.size;
      const double r = h.minCoeff();
      for (double x : spread(h.x(), r))
        for (double y : spread(h.y(), r))
          for (double z : spread(h.z(), r)) out.push_back({Eigen::Vector3d(x, y, z), r});
      break;
    }
  }
  return out;
}

}  // namespace

IcubWorld::IcubWorld(scene::Scene scene)
    : scene_(std::move(scene)),
      joint_names_(scene::joint_order()),
      robot_matter_(robot_system_),
      object_matter_(object_system_),
      forces_(object_system_) {
  commanded_.assign(joint_names_.size(), 0.0);
  for (const scene::Camera& c : scene_.cameras) camera_specs_.push_back(c.spec);
}

IcubWorld::~IcubWorld() = default;

int IcubWorld::add_object(const ObjectSpec& spec) {
  if (built_) throw std::logic_error("add_object('" + spec.name + "') after the world was built");
  if (spec.shape == Shape::Capsule)
    throw std::invalid_argument("object '" + spec.name +
                                "': only boxes, spheres and cylinders are supported");
  const bool bad_size = spec.shape == Shape::Box        ? !(spec.size.minCoeff() > 0)
                        : spec.shape == Shape::Cylinder ? !(spec.size.x() > 0 && spec.size.z() > 0)
                                                        : !(spec.size.x() > 0);
  if (bad_size) throw std::invalid_argument("object '" + spec.name + "': size must be positive");
  if (!spec.fixed && spec.collides && !(spec.mass > 0))
    throw std::invalid_argument("object '" + spec.name + "': a free object needs a positive mass");
  if (!(spec.friction >= 0))
    throw std::invalid_argument("object '" + spec.name + "': friction must be >= 0");
  for (const Object& o : objects_)
    if (o.spec.name == spec.name)
      throw std::invalid_argument("object '" + spec.name + "' added twice");
  Object o;
  o.spec = spec;
  o.static_pose = spec.pose;
  objects_.push_back(o);
  return static_cast<int>(objects_.size()) - 1;
}

IcubWorld::RobotFrames IcubWorld::build_robot() {
  const int n_joints = static_cast<int>(joint_names_.size());
  joints_.resize(n_joints);
  joint_body_.resize(n_joints);
  angles_.assign(n_joints, 0.0);
  rates_.assign(n_joints, 0.0);
  std::vector<LinkKinematics::Link> links(1);  // Ground's first
  RobotFrames robot;
  robot.reference["ground"] = Eigen::Isometry3d::Identity();
  robot.body_of["ground"] = SimTK::GroundIndex;
  std::map<MobilizedBodyIndex, std::vector<int>> joints_moving;  // body -> joints, base first
  for (const scene::Chain& chain : scene_.chains) {
    Eigen::Isometry3d prefix(scene_.base);  // base and welded links, into the first joint's parent
    SimTK::MobilizedBody* parent = &robot_matter_.updGround();
    Eigen::Isometry3d parent_ref = Eigen::Isometry3d::Identity();
    std::vector<int> upstream;
    for (const scene::DhLink& l : chain.links) {
      if (l.fixed) {
        prefix = prefix * dh(l.a, l.d, l.alpha, *l.fixed + l.offset);
        continue;
      }
      const int j = joint_index(l.joint);
      const Eigen::Isometry3d X_PF = prefix * Eigen::AngleAxisd(l.offset, Eigen::Vector3d::UnitZ());
      const Eigen::Isometry3d link = dh(l.a, l.d, l.alpha, 0.0);  // F (after the rotation) to body
      const Eigen::Isometry3d ref = parent_ref * X_PF * link;
      SimTK::Body::Rigid body(mass_properties(l.mass, l.com, l.inertia, ref));
      Joint& joint = joints_[j];
      joint.name = l.joint;
      joint.lower = l.lower;
      joint.upper = l.upper;
      joint.mobod =
          SimTK::MobilizedBody::Pin(*parent, to_simtk(X_PF), body, to_simtk(link.inverse()));
      joint_body_[j] = joint.mobod.getMobilizedBodyIndex();
      links.resize(joint_body_[j] + 1);
      links[joint_body_[j]] = {parent->getMobilizedBodyIndex(), j, to_simtk(X_PF),
                               ~to_simtk(link.inverse())};
      upstream.push_back(j);
      joints_moving[joint_body_[j]] = upstream;
      robot.reference[l.joint] = ref;
      robot.body_of[l.joint] = joint_body_[j];
      parent = &joint.mobod;
      parent_ref = ref;
      prefix = Eigen::Isometry3d::Identity();
    }
  }
  links_ = LinkKinematics(std::move(links));
  scratch_links_ = links_;
  hand_body_ = robot.body_of.at(scene_.hand_link);
  hand_chain_ = joints_moving.at(hand_body_);
  body_chain_ = joints_moving;
  return robot;
}

void IcubWorld::build_contact(const RobotFrames& robot) {
  const scene::Physics& ph = scene_.physics;
  world::TablePlane table;
  table.top = scene_.table.top;
  table.thickness = scene_.table.thickness;
  table.x_min = scene_.table.center.x() - 0.5 * scene_.table.size.x();
  table.x_max = scene_.table.center.x() + 0.5 * scene_.table.size.x();
  table.y_min = scene_.table.center.y() - 0.5 * scene_.table.size.y();
  table.y_max = scene_.table.center.y() + 0.5 * scene_.table.size.y();
  table.friction = scene_.table.friction;
  contact_ = std::make_unique<ContactModel>(
      links_, object_matter_,
      ContactParams{ph.stiffness, ph.damping, ph.reference_mass, ph.transition_velocity}, table,
      scene_.floor.z, scene_.table.friction);

  std::vector<RobotSphere> spheres;
  for (const scene::Part& part : scene_.parts) {
    const Eigen::Isometry3d shape_ref =
        part.shape == Shape::Capsule || part.shape == Shape::Cylinder
            ? segment_frame(part.from, part.to)
            : Eigen::Isometry3d(Eigen::Translation3d(part.center));
    PartOnBody p{part, robot.body_of.at(part.link),
                 robot.reference.at(part.link).inverse() * shape_ref};
    parts_.push_back(p);
    if (part.contact.empty()) continue;
    for (const auto& [center, radius] : cover_with_spheres(part))
      spheres.push_back(
          {p.body, to_simtk(Eigen::Vector3d(p.in_body * center)), radius, part.contact});
  }
  // Every point of a sphere is within robot_extent_ of the base origin (each DH link moves
  // its frame's origin by sqrt(a^2 + d^2)), so within 2 * robot_extent_ of any joint axis.
  double chain_length = 0, sphere_reach = 0;
  for (const scene::Chain& c : scene_.chains) {
    double length = 0;
    for (const scene::DhLink& l : c.links) length += std::hypot(l.a, l.d);
    chain_length = std::max(chain_length, length);
  }
  for (const RobotSphere& s : spheres)
    sphere_reach = std::max(sphere_reach, s.center.norm() + s.radius);
  robot_extent_ = chain_length + sphere_reach;
  contact_->set_robot(std::move(spheres));
}

void IcubWorld::build_objects() {
  for (Object& o : objects_) {
    if (!o.spec.collides) continue;
    Body b;
    b.shape = o.spec.shape;
    const Eigen::Vector3d& size = o.spec.size;
    b.half = o.spec.shape == Shape::Sphere     ? Vec3(size.x())
             : o.spec.shape == Shape::Cylinder ? Vec3(size.x(), size.x(), 0.5 * size.z())
                                               : to_simtk(Eigen::Vector3d(0.5 * size));
    b.friction = o.spec.friction;
    b.dynamic = !o.spec.fixed;
    b.mass = o.spec.mass;
    if (b.dynamic) {
      o.mobod = SimTK::MobilizedBody::Free(object_matter_.updGround(), Transform(),
                                           SimTK::Body::Rigid(object_mass(o.spec)), Transform());
      b.body = o.mobod.getMobilizedBodyIndex();
    } else {
      b.pose = to_simtk(o.spec.pose);
    }
    o.contact_index = static_cast<int>(contact_->bodies().size());
    contact_->bodies().push_back(b);
  }
  SimTK::Force::Custom(forces_, new ContactForce(*contact_));
}

void IcubWorld::build() {
  if (built_) throw std::logic_error("World::build called twice");
  const scene::Physics& ph = scene_.physics;
  SimTK::Force::Gravity(forces_, object_matter_, to_simtk(ph.gravity));
  const RobotFrames robot = build_robot();
  build_contact(robot);
  build_objects();
  for (const scene::Camera& c : scene_.cameras)
    camera_body_.push_back(c.link.empty() ? MobilizedBodyIndex() : robot.body_of.at(c.link));

  robot_system_.realizeTopology();
  default_robot_ = robot_system_.getDefaultState();
  object_system_.realizeTopology();
  default_objects_ = object_system_.getDefaultState();
  integrator_ = std::make_unique<SimTK::SemiExplicitEulerIntegrator>(object_system_, ph.step);
  integrator_->setAllowInterpolation(false);
  integrator_->setReturnEveryInternalStep(true);      // the robot advances between steps
  free_objects_ = object_matter_.getNumBodies() > 1;  // more than Ground
  built_ = true;
  reset();
}

}  // namespace world
}  // namespace hebbsim
