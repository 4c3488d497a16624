// Running the iCub world (world/icub_world.hpp) and reading it back: stepping under the joint
// and force limits, sleeping objects, joints, poses, contacts, visuals. Building it is in
// icub_world_build.cpp.
#include "world/icub_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>

#include "world/simtk_eigen.hpp"

namespace hebbsim {
namespace world {

namespace {

// Robot spheres closer to the table than this are watched by the force limit (covers the
// distance a link moves in one guard period at any plausible speed).
constexpr double kGuardMargin = 0.01;
// rad/s: smaller changes of a joint's rate are not worth re-prescribing (see prescribe()).
constexpr double kRateTolerance = 1e-4;

}  // namespace

void IcubWorld::require_built(const char* what) const {
  if (!built_)
    throw std::logic_error(std::string("World::") + what + " before the world was built");
}

void IcubWorld::check_joint(int joint) const {
  if (joint < 0 || joint >= static_cast<int>(joint_names_.size()))
    throw std::out_of_range("no joint " + std::to_string(joint) + " (there are " +
                            std::to_string(joint_names_.size()) + ")");
}

void IcubWorld::check_object(int object) const {
  if (object < 0 || object >= static_cast<int>(objects_.size()))
    throw std::out_of_range("no object " + std::to_string(object) + " (there are " +
                            std::to_string(objects_.size()) + ")");
}

const SimTK::State& IcubWorld::object_state() const {
  require_built("state");
  return integrator_->getState();
}

void IcubWorld::reset() {
  require_built("reset");
  for (size_t j = 0; j < joints_.size(); ++j) angles_[j] = scene_.posture.at(joints_[j].name);
  std::fill(rates_.begin(), rates_.end(), 0.0);
  links_.set_angles(angles_);
  links_.set_rates(rates_);
  SimTK::State s = default_objects_;
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i) {
    objects_[i].static_pose = objects_[i].spec.pose;
    if (objects_[i].contact_index >= 0 && !contact_->bodies()[objects_[i].contact_index].dynamic)
      contact_->bodies()[objects_[i].contact_index].pose = to_simtk(objects_[i].spec.pose);
    place_object(s, i, objects_[i].spec.pose);
  }
  s.setTime(0);
  object_system_.realize(s, SimTK::Stage::Velocity);
  integrator_->initialize(s);
  asleep_ = false;
  at_rest_s_ = 0;
  time_ = 0;
  std::fill(commanded_.begin(), commanded_.end(), 0.0);
  health_.clear();
}

void IcubWorld::place_object(SimTK::State& s, int object, const Eigen::Isometry3d& pose) {
  Object& o = objects_[object];
  if (!o.mobod.isEmptyHandle()) {
    o.mobod.setQToFitTransform(s, to_simtk(pose));
    o.mobod.setUToFitVelocity(s, SimTK::SpatialVec(Vec3(0), Vec3(0)));
  }
}

void IcubWorld::prescribe(const std::vector<double>& rates, double h) {
  // Changing a rate restarts the objects' integrator (their forces are computed again), so
  // rates that differ from the held ones (the robot's u) by less than kRateTolerance are not
  // re-prescribed, as long as the held ones still stop at the joint limits and a joint that
  // should stand still does. Rates equal to the held ones never are: that would change
  // nothing but restart the integrator (a rate clamped to a limit can overshoot it by a
  // rounding error: q + ((lower - q) / h) * h < lower).
  bool same = true;
  for (size_t j = 0; j < rates.size() && same; ++j) {
    const double q = angles_[j], held = rates_[j];
    same = rates[j] == held ||
           (std::abs(rates[j] - held) < kRateTolerance && (rates[j] == 0) == (held == 0) &&
            q + held * h <= joints_[j].upper && q + held * h >= joints_[j].lower);
  }
  if (same) return;
  rates_ = rates;
  links_.set_rates(rates_);
  robot_changed(SimTK::Stage::Velocity);
}

void IcubWorld::robot_changed(SimTK::Stage stage) {
  if (asleep_) return;  // waking restarts the integrator anyway
  const SimTK::State& s = integrator_->getAdvancedState();
  s.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);  // the contact forces
  integrator_->reinitialize(stage, false);
}

std::vector<double> IcubWorld::guarded_rates(double h) const {
  std::vector<double> rates = commanded_;
  auto clamp_to_limits = [&] {
    for (size_t j = 0; j < joints_.size(); ++j) {
      const double q = angles_[j];
      rates[j] = std::clamp(rates[j], (joints_[j].lower - q) / h, (joints_[j].upper - q) / h);
    }
  };
  clamp_to_limits();

  // Force limit, as a torque-limited servo would have it: no robot sphere may sink deeper
  // into the table or an object than the depth at which its contact force reaches the
  // limit. Each sphere near or in contact gives a half-space g.u <= b in joint-velocity
  // space (g: the sphere's approach speed per joint rate; b: the depth left over h).
  const double limit = scene_.physics.arm_force_limit;
  struct HalfSpace {
    Eigen::VectorXd g;
    double b;
  };
  std::vector<HalfSpace> limits;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> axes;  // joint axes, when first needed
  auto add = [&](int sphere, const Vec3& point, const Vec3& into, double depth, double max_depth) {
    const std::vector<int>& chain = body_chain_.at(contact_->robot()[sphere].body);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<long>(joints_.size()));
    if (axes.empty())
      for (int j = 0; j < static_cast<int>(joints_.size()); ++j) axes.push_back(joint_axis(j));
    for (int j : chain)
      g[j] = axes[j].second.cross(from_simtk(point) - axes[j].first).dot(from_simtk(into));
    if (g.squaredNorm() > 1e-12) limits.push_back({g, (max_depth - depth) / h});
  };
  std::vector<ContactPoint> points;
  contact_->robot_touches(object_state(), points);
  for (const ContactPoint& c : points)
    add(c.other, c.point, c.normal, c.depth, limit / c.stiffness);
  std::vector<RobotTableContact> table;
  contact_->robot_on_table(kGuardMargin, table);
  for (const RobotTableContact& c : table)
    add(c.sphere, c.point, Vec3(0, 0, -1), c.depth, limit / contact_->stiffness());
  if (limits.empty()) return rates;

  Eigen::Map<Eigen::VectorXd> u(rates.data(), static_cast<long>(rates.size()));
  for (int sweep = 0; sweep < 8; ++sweep) {
    bool changed = false;
    for (const HalfSpace& l : limits) {
      const double excess = l.g.dot(u) - l.b;
      if (excess <= 0) continue;
      u -= l.g * (excess / l.g.squaredNorm());
      changed = true;
    }
    if (!changed) break;
  }
  clamp_to_limits();
  return rates;
}

void IcubWorld::step(double dt) {
  require_built("step");
  if (!(dt >= 0) || !std::isfinite(dt)) throw std::invalid_argument("World::step: bad dt");
  if (!health_.empty()) return;  // a broken state stays put until the next reset
  const double guard = scene_.physics.guard_period;
  const double end = time_ + dt;
  try {
    while (time_ < end - 1e-9) {
      const double h = std::min(guard, end - time_);
      prescribe(guarded_rates(h), h);
      if (asleep_ && robot_may_reach(h)) wake_objects();
      advance(time_ + h);
      health_ = check_health();
      if (!health_.empty()) return;
      if (scene_.physics.sleep.enabled && !asleep_) settle(h);
    }
  } catch (const std::exception& e) {
    health_ = std::string("the physics failed: ") + e.what();
  }
}

void IcubWorld::advance(double t) {
  const double step = scene_.physics.step;
  while (time_ < t) {
    const double t0 = time_;
    if (free_objects_ && !asleep_) {
      integrator_->stepTo(t);  // one step (a restarted integrator returns once at t0)
      time_ = integrator_->getTime();
    } else {  // nothing to integrate: time moves as the fixed-step integrator would move it
      time_ = t <= t0 + 1.001 * step ? t : t0 + step;
    }
    advance_robot(time_ - t0);
  }
}

// The robot's angles after a step of h (0 when the integrator did not advance): q + h*u,
// as the semi-explicit Euler step of a Pin with prescribed u computes it.
void IcubWorld::advance_robot(double h) {
  if (h == 0) return;
  for (size_t j = 0; j < joints_.size(); ++j) angles_[j] += h * rates_[j];
  links_.set_angles(angles_);
  // Forces computed during the step saw the robot where it was.
  if (!asleep_) integrator_->getAdvancedState().invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
}

bool IcubWorld::link_kinematics_is_simbodys() const {
  SimTK::State s = default_robot_;
  for (size_t j = 0; j < joints_.size(); ++j) {
    joints_[j].mobod.setOneQ(s, 0, angles_[j]);
    joints_[j].mobod.setOneU(s, 0, rates_[j]);
  }
  robot_system_.realize(s, SimTK::Stage::Velocity);
  for (MobilizedBodyIndex b(1); b < links_.size(); ++b) {
    const SimTK::MobilizedBody& m = robot_matter_.getMobilizedBody(b);
    const Transform &X = m.getBodyTransform(s), &X_PF = m.getDefaultInboardFrame();
    const SimTK::SpatialVec& V = m.getBodyVelocity(s);
    if (std::memcmp(&X, &links_.pose(b), sizeof X) != 0 ||
        std::memcmp(&V, &links_.velocity(b), sizeof V) != 0 ||
        std::memcmp(&X_PF, &links_.link(b).X_PF, sizeof X_PF) != 0)
      return false;
  }
  return true;
}

bool IcubWorld::robot_may_reach(double h) const {
  // No robot point moves faster than the sum of the joint rates times its distance from the
  // farthest joint axis (at most 2 * robot_extent_).
  double rates = 0;
  for (const double rate : rates_) rates += std::abs(rate);
  const double travel = rates * 2 * robot_extent_ * h;
  return contact_->robot_near_dynamic(object_state(), scene_.physics.sleep.margin + travel);
}

void IcubWorld::settle(double h) {
  if (!free_objects_) return;
  const scene::Physics::Sleep& rule = scene_.physics.sleep;
  const SimTK::State& s = object_state();
  bool slow = true;
  for (const Object& o : objects_)
    if (!o.mobod.isEmptyHandle())
      slow = slow && o.mobod.getBodyOriginVelocity(s).norm() < rule.speed &&
             o.mobod.getBodyAngularVelocity(s).norm() < rule.spin;
  at_rest_s_ = slow ? at_rest_s_ + h : 0;
  if (at_rest_s_ >= rule.after - 1e-9 && !robot_may_reach(scene_.physics.guard_period))
    sleep_objects();
}

void IcubWorld::sleep_objects() {
  SimTK::State s = object_state();
  for (const Object& o : objects_)  // held still, as they are (their residual creep stops)
    if (!o.mobod.isEmptyHandle()) o.mobod.setUToFitVelocity(s, SimTK::SpatialVec(Vec3(0), Vec3(0)));
  integrator_->initialize(s);
  asleep_ = true;
}

void IcubWorld::wake_objects() {
  SimTK::State s = object_state();
  s.setTime(time_);
  integrator_->initialize(s);
  asleep_ = false;
  at_rest_s_ = 0;
}

std::string IcubWorld::check_health() const {
  const SimTK::State& s = object_state();
  auto finite = [](const auto& values, int n) {
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(values[i])) return false;
    return true;
  };
  const int joints = static_cast<int>(joints_.size());
  if (!finite(angles_, joints) || !finite(s.getQ(), s.getNQ()))
    return "NaN in the joint/object positions at t=" + std::to_string(time_);
  if (!finite(rates_, joints) || !finite(s.getU(), s.getNU()))
    return "NaN in the velocities at t=" + std::to_string(time_);
  for (const Object& o : objects_) {
    if (o.mobod.isEmptyHandle()) continue;
    const double speed = o.mobod.getBodyOriginVelocity(s).norm();
    if (speed > scene_.physics.max_speed) {
      std::ostringstream msg;
      msg << "blow-up: object '" << o.spec.name << "' moves at " << speed << " m/s (limit "
          << scene_.physics.max_speed << ") at t=" << time_;
      return msg.str();
    }
  }
  return "";
}

std::string IcubWorld::health() const { return health_; }

double IcubWorld::time() const {
  require_built("time");
  return time_;
}

int IcubWorld::joint_index(const std::string& name) const {
  for (size_t i = 0; i < joint_names_.size(); ++i)
    if (joint_names_[i] == name) return static_cast<int>(i);
  std::string hint = closest_match(name, joint_names_);
  throw std::invalid_argument("unknown joint '" + name + "'" +
                              (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
}

double IcubWorld::joint_angle(int joint) const {
  check_joint(joint);
  require_built("joint_angle");
  return angles_[joint];
}

double IcubWorld::joint_velocity(int joint) const {
  check_joint(joint);
  require_built("joint_velocity");
  return rates_[joint];
}

std::pair<double, double> IcubWorld::joint_limits(int joint) const {
  check_joint(joint);
  if (!built_) {
    for (const scene::Chain& c : scene_.chains)
      for (const scene::DhLink& l : c.links)
        if (!l.fixed && l.joint == joint_names_[joint]) return {l.lower, l.upper};
  }
  return {joints_[joint].lower, joints_[joint].upper};
}

void IcubWorld::command_velocity(int joint, double rad_per_s) {
  check_joint(joint);
  if (!std::isfinite(rad_per_s))
    throw std::invalid_argument("command_velocity(" + joint_names_[joint] +
                                "): not a finite number");
  commanded_[joint] = rad_per_s;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> IcubWorld::joint_axis(int joint) const {
  check_joint(joint);
  require_built("joint_axis");
  return joint_axis_under(joint, links_.pose(links_.link(joint_body_[joint]).parent));
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> IcubWorld::joint_axis_under(
    int joint, const Transform& X_GP) const {
  const Transform X_GF = X_GP * links_.link(joint_body_[joint]).X_PF;
  return {from_simtk(X_GF.p()), from_simtk(Vec3(X_GF.z()))};
}

Eigen::Isometry3d IcubWorld::body_pose(MobilizedBodyIndex body) const {
  require_built("body_pose");
  return from_simtk(links_.pose(body));
}

Eigen::Isometry3d IcubWorld::hand_pose() const { return body_pose(hand_body_); }

Eigen::MatrixXd IcubWorld::hand_jacobian(const std::vector<int>& joints) const {
  require_built("hand_jacobian");
  return hand_jacobian(joints, links_);
}

Eigen::MatrixXd IcubWorld::hand_jacobian(const std::vector<int>& joints,
                                         const LinkKinematics& links) const {
  const Eigen::Vector3d p = from_simtk(links.pose(hand_body_).p());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, static_cast<long>(joints.size()));
  for (size_t k = 0; k < joints.size(); ++k) {
    check_joint(joints[k]);
    if (std::find(hand_chain_.begin(), hand_chain_.end(), joints[k]) == hand_chain_.end()) continue;
    const MobilizedBodyIndex parent = links_.link(joint_body_[joints[k]]).parent;
    const auto [origin, axis] = joint_axis_under(joints[k], links.pose(parent));
    J.block<3, 1>(0, static_cast<long>(k)) = axis.cross(p - origin);
    J.block<3, 1>(3, static_cast<long>(k)) = axis;
  }
  return J;
}

World::HandAt IcubWorld::hand_at(const std::vector<int>& joints,
                                 const std::vector<double>& angles) const {
  if (joints.size() != angles.size()) throw std::invalid_argument("hand_at: one angle per joint");
  require_built("hand_at");
  std::vector<double> q = angles_;
  for (size_t k = 0; k < joints.size(); ++k) {
    check_joint(joints[k]);
    if (!std::isfinite(angles[k]))
      throw std::invalid_argument("hand_at(" + joint_names_[joints[k]] + "): not a finite angle");
    q[joints[k]] = angles[k];
  }
  scratch_links_.set_angles(q);
  return {from_simtk(scratch_links_.pose(hand_body_)), hand_jacobian(joints, scratch_links_)};
}

Eigen::Isometry3d IcubWorld::camera_pose(const std::string& camera) const {
  for (size_t i = 0; i < scene_.cameras.size(); ++i) {
    const scene::Camera& c = scene_.cameras[i];
    if (c.spec.name != camera) continue;
    if (camera_body_.size() > i && camera_body_[i].isValid()) return body_pose(camera_body_[i]);
    // Fixed camera: z towards the target, x to the image's right (z x up), y down.
    const Eigen::Vector3d z = (c.look_at - c.position).normalized();
    Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
    if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitY();
    x.normalize();
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear().col(0) = x;
    X.linear().col(1) = z.cross(x);
    X.linear().col(2) = z;
    X.translation() = c.position;
    return X;
  }
  throw std::invalid_argument("no camera '" + camera + "' in the scene");
}

std::vector<std::string> IcubWorld::object_names() const {
  std::vector<std::string> names;
  for (const Object& o : objects_) names.push_back(o.spec.name);
  return names;
}

Eigen::Isometry3d IcubWorld::object_pose(int object) const {
  check_object(object);
  const Object& o = objects_[object];
  if (!o.mobod.isEmptyHandle()) return from_simtk(o.mobod.getBodyTransform(object_state()));
  return o.static_pose;
}

void IcubWorld::set_object_pose(int object, const Eigen::Isometry3d& pose) {
  check_object(object);
  require_built("set_object_pose");
  Object& o = objects_[object];
  o.static_pose = pose;
  if (asleep_ && o.contact_index >= 0) wake_objects();  // it may touch them now
  if (o.mobod.isEmptyHandle()) {
    if (o.contact_index >= 0) contact_->bodies()[o.contact_index].pose = to_simtk(pose);
    return;
  }
  SimTK::State& s = integrator_->updAdvancedState();
  place_object(s, object, pose);
  object_system_.realize(s, SimTK::Stage::Velocity);
  integrator_->reinitialize(SimTK::Stage::Position, false);
}

std::vector<Contact> IcubWorld::contacts() const {
  std::vector<ContactPoint> points;
  contact_->evaluate(object_state(), points);
  std::vector<int> object_of(contact_->bodies().size(), -1);
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i)
    if (objects_[i].contact_index >= 0) object_of[objects_[i].contact_index] = i;
  std::vector<Contact> out;
  auto add = [&](int object, const std::string& link, double force) {
    for (Contact& c : out)
      if (c.object == object && c.link == link) {
        c.force += force;
        return;
      }
    out.push_back({object, link, force});
  };
  for (const ContactPoint& c : points) {
    const int object = object_of[c.object];
    switch (c.other_kind) {
      case ContactPoint::Other::Robot:
        add(object, contact_->robot()[c.other].name, c.normal_force);
        break;
      case ContactPoint::Other::Table:
        add(object, "table", c.normal_force);
        break;
      case ContactPoint::Other::Floor:
        add(object, "floor", c.normal_force);
        break;
      case ContactPoint::Other::Object:
        add(object, objects_[object_of[c.other]].spec.name, c.normal_force);
        add(object_of[c.other], objects_[object].spec.name, c.normal_force);
        break;
    }
  }
  return out;
}

std::vector<Visual> IcubWorld::visuals() const {
  std::vector<Visual> out;
  for (const PartOnBody& p : parts_) {
    Visual v;
    v.shape = p.part.shape;
    v.rgba = p.part.rgba;
    v.pose = body_pose(p.body) * p.in_body;
    switch (p.part.shape) {
      case Shape::Box:
        v.size = p.part.size;
        break;
      case Shape::Sphere:
        v.size = Eigen::Vector3d::Constant(p.part.radius);
        break;
      case Shape::Capsule:
      case Shape::Cylinder:
        v.size = {p.part.radius, p.part.radius, (p.part.to - p.part.from).norm()};
        break;
    }
    out.push_back(v);
  }
  const scene::Table& t = scene_.table;
  Visual top;
  top.shape = Shape::Box;
  top.rgba = t.rgba;
  top.size = {t.size.x(), t.size.y(), t.thickness};
  top.pose = Eigen::Translation3d(t.center.x(), t.center.y(), t.top - 0.5 * t.thickness);
  out.push_back(top);
  const double leg_top = t.top - t.thickness, leg_length = leg_top - scene_.floor.z;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      Visual leg;
      leg.shape = Shape::Cylinder;
      leg.rgba = t.rgba;
      leg.size = {t.leg_radius, t.leg_radius, leg_length};
      leg.pose = Eigen::Translation3d(t.center.x() + sx * (0.5 * t.size.x() - 2 * t.leg_radius),
                                      t.center.y() + sy * (0.5 * t.size.y() - 2 * t.leg_radius),
                                      leg_top - 0.5 * leg_length);
      out.push_back(leg);
    }
  Visual floor;
  floor.shape = Shape::Box;
  floor.rgba = scene_.floor.rgba;
  floor.size = {scene_.floor.size, scene_.floor.size, 0.01};
  floor.pose = Eigen::Translation3d(t.center.x(), 0, scene_.floor.z - 0.005);
  out.push_back(floor);
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i) {
    const ObjectSpec& spec = objects_[i].spec;
    Visual v;
    v.shape = spec.shape;
    v.rgba = spec.rgba;
    v.size = spec.shape == Shape::Sphere ? Eigen::Vector3d::Constant(spec.size.x())
             : spec.shape == Shape::Cylinder
                 ? Eigen::Vector3d(spec.size.x(), spec.size.x(), spec.size.z())
                 : spec.size;
    v.pose = built_ ? object_pose(i) : spec.pose;
    out.push_back(v);
  }
  return out;
}

std::vector<IcubWorld::SphereNow> IcubWorld::robot_spheres() const {
  std::vector<SphereNow> out;
  for (int s = 0; s < static_cast<int>(contact_->robot().size()); ++s)
    out.push_back({from_simtk(contact_->sphere_center(s)), contact_->robot()[s].radius,
                   contact_->robot()[s].name});
  return out;
}

void IcubWorld::set_joint_angles(const std::vector<double>& angles) {
  require_built("set_joint_angles");
  if (angles.size() != joints_.size())
    throw std::invalid_argument("set_joint_angles: one angle per joint");
  for (size_t j = 0; j < joints_.size(); ++j)
    angles_[j] = std::clamp(angles[j], joints_[j].lower, joints_[j].upper);
  std::fill(rates_.begin(), rates_.end(), 0.0);
  std::fill(commanded_.begin(), commanded_.end(), 0.0);
  links_.set_angles(angles_);
  links_.set_rates(rates_);
  robot_changed(SimTK::Stage::Position);
}

}  // namespace world

std::unique_ptr<SimWorld> make_world(const std::string& scene_file) {
  return std::make_unique<world::IcubWorld>(scene::load(scene_file));
}

}  // namespace hebbsim
