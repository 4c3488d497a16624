#include "world/contact.hpp"

#include <algorithm>
#include <cmath>

namespace hebbsim::world {

using SimTK::Transform;
using SimTK::Vec3;

namespace {

Vec3 corner(const Vec3& half, int i) {
  return {(i & 1) ? half[0] : -half[0], (i & 2) ? half[1] : -half[1], (i & 4) ? half[2] : -half[2]};
}

// A cylinder touches planes and boxes at points on its two rims, kRim per rim (30 degrees
// apart: the rim polygon lies within 3.4 % of the radius of the circle).
constexpr int kRim = 12;

Vec3 rim_point(const Vec3& half, int i) {
  const double a = 2 * M_PI * (i % kRim) / kRim;
  return {half[0] * std::cos(a), half[0] * std::sin(a), i < kRim ? -half[2] : half[2]};
}

// The points of a box or cylinder that are tested against planes and other bodies.
int hull_points(const Body& b) { return b.shape == Shape::Cylinder ? 2 * kRim : 8; }
Vec3 hull_point(const Body& b, int i) {
  return b.shape == Shape::Cylinder ? rim_point(b.half, i) : corner(b.half, i);
}

// A rim point carries the share of a box corner that makes a cylinder standing on kRim
// points as stiff as a box on 4: the same contact frequencies, stable at the step (on 12
// full points a resting cup rocks itself over) and the same sink depth.
constexpr double kRimShare = 4.0 / kRim;
void share(ContactPoint& c) {
  c.normal_force *= kRimShare;
  c.stiffness *= kRimShare;
  c.force *= kRimShare;
}

// Whether point `l` (body frame) is inside a box or cylinder: the depth to its nearest face
// and that face's outward normal (body frame).
bool inside(const Body& b, const Vec3& l, double& depth, Vec3& outward) {
  const Vec3& h = b.half;
  if (b.shape == Shape::Cylinder) {
    const double rho = std::hypot(l[0], l[1]);
    const double side = h[0] - rho, cap = h[2] - std::abs(l[2]);
    if (side <= 0 || cap <= 0) return false;
    if (side < cap && rho > 1e-12) {
      depth = side;
      outward = Vec3(l[0] / rho, l[1] / rho, 0);
    } else {
      depth = cap;
      outward = Vec3(0, 0, l[2] >= 0 ? 1 : -1);
    }
    return true;
  }
  int axis = -1;
  double least = SimTK::Infinity;
  for (int j = 0; j < 3; ++j) {
    const double room = h[j] - std::abs(l[j]);
    if (room <= 0) return false;
    if (room < least) least = room, axis = j;
  }
  outward = Vec3(0);
  outward[axis] = l[axis] >= 0 ? 1 : -1;
  depth = least;
  return true;
}

}  // namespace

ContactModel::ContactModel(const LinkKinematics& robot,
                           const SimTK::SimbodyMatterSubsystem& objects, ContactParams params,
                           TablePlane table, double floor_z, double floor_friction)
    : robot_links_(robot),
      object_matter_(objects),
      params_(params),
      table_(table),
      floor_z_(floor_z),
      floor_friction_(floor_friction) {}

ContactModel::Kin ContactModel::kinematics_of_body(const SimTK::State& objects, int index) const {
  const Body& b = bodies_[index];
  if (!b.dynamic) return {b.pose, SimTK::SpatialVec(Vec3(0), Vec3(0))};
  const SimTK::MobilizedBody& m = object_matter_.getMobilizedBody(b.body);
  return {m.getBodyTransform(objects), m.getBodyVelocity(objects)};
}

void ContactModel::set_robot(std::vector<RobotSphere> spheres) {
  robot_ = std::move(spheres);
  groups_.clear();
  for (int s = 0; s < static_cast<int>(robot_.size()); ++s) {
    if (groups_.empty() || groups_.back().body != robot_[s].body)
      groups_.push_back({robot_[s].body, s, 0, Vec3(0), 0});
    groups_.back().count++;
  }
  for (Group& g : groups_) {
    Vec3 sum(0);
    for (int s = g.first; s < g.first + g.count; ++s) sum += robot_[s].center;
    g.center = sum / g.count;
    for (int s = g.first; s < g.first + g.count; ++s)
      g.radius = std::max(g.radius, (robot_[s].center - g.center).norm() + robot_[s].radius);
  }
}

double ContactModel::reach(int index) const {
  const Body& b = bodies_[index];
  return b.shape == Shape::Sphere ? b.half[0] : b.half.norm();
}

bool ContactModel::may_touch(const Group& g, const Transform& X, int index, const Kin& kin,
                             double margin) const {
  return !((X * g.center - kin.X.p()).norm() > g.radius + reach(index) + margin);  // NaN: test them
}

bool ContactModel::robot_near_dynamic(const SimTK::State& objects, double margin) const {
  for (int i = 0; i < static_cast<int>(bodies_.size()); ++i) {
    if (!bodies_[i].dynamic) continue;
    const Kin kin = kinematics_of_body(objects, i);
    for (const Group& g : groups_) {
      const Transform& X = robot_links_.pose(g.body);
      if (!may_touch(g, X, i, kin, margin)) continue;
      for (int s = g.first; s < g.first + g.count; ++s) {
        const Vec3 center = X * robot_[s].center;
        if ((center - kin.X.p()).norm() > robot_[s].radius + reach(i) + margin) continue;
        ContactPoint c;  // within the bounds: near if the sphere grown by margin touches
        if (bodies_[i].shape == Shape::Sphere ||
            sphere_touches(center, robot_[s].radius + margin, i, kin, c))
          return true;
      }
    }
  }
  return false;
}

Vec3 ContactModel::velocity_at(const Kin& k, const Vec3& p) {
  return k.V[1] + k.V[0] % (p - k.X.p());
}

Vec3 ContactModel::sphere_center(int sphere) const {
  return robot_links_.pose(robot_[sphere].body) * robot_[sphere].center;
}

double ContactModel::scale(int a, int b) const {
  double mass = SimTK::Infinity;
  for (int i : {a, b})
    if (i >= 0 && bodies_[i].dynamic) mass = std::min(mass, bodies_[i].mass);
  return std::isfinite(mass) ? mass / params_.reference_mass : 1.0;
}

void ContactModel::finish(ContactPoint& c, const Vec3& v_rel, double mu) const {
  const double vn = ~v_rel * c.normal;
  const double s = scale(c.object, c.other_kind == ContactPoint::Other::Object ? c.other : -1);
  c.stiffness = s * params_.stiffness;
  c.normal_force = std::max(0.0, c.stiffness * c.depth - s * params_.damping * vn);
  const Vec3 vt = v_rel - vn * c.normal;
  const double speed = vt.norm();
  c.force = c.normal_force * c.normal -
            (mu * c.normal_force / std::max(speed, params_.transition_velocity)) * vt;
}

void ContactModel::planes(const SimTK::State& objects, int index,
                          std::vector<ContactPoint>& out) const {
  const Body& b = bodies_[index];
  const Kin k = kinematics_of_body(objects, index);
  const double mu_table = std::sqrt(b.friction * table_.friction);
  const double mu_floor = std::sqrt(b.friction * floor_friction_);
  auto touch = [&](const Vec3& p, double bottom, ContactPoint::Other kind) {
    const bool table = kind == ContactPoint::Other::Table;
    const double plane = table ? table_.top : floor_z_;
    const double depth = plane - bottom;
    if (depth <= 0) return;
    // The table is a slab: a point outside it is free (an object below its edge falls on).
    if (table && (depth > table_.thickness || p[0] < table_.x_min || p[0] > table_.x_max ||
                  p[1] < table_.y_min || p[1] > table_.y_max))
      return;
    ContactPoint c;
    c.object = index;
    c.other_kind = kind;
    c.point = Vec3(p[0], p[1], plane);
    c.normal = Vec3(0, 0, 1);
    c.depth = depth;
    // A point inside the slab leaves it by the nearest face. Near a side that is the side:
    // a corner that hung over the edge below the top and comes back meets the table's side,
    // never the top from millimetres under it (that kick launched cubes at 5 m/s).
    if (table) {
      const double sides[4] = {p[0] - table_.x_min, table_.x_max - p[0], p[1] - table_.y_min,
                               table_.y_max - p[1]};
      const int nearest = static_cast<int>(std::min_element(sides, sides + 4) - sides);
      if (sides[nearest] < depth) {
        const int axis = nearest / 2;
        const double outward = nearest % 2 == 0 ? -1.0 : 1.0;
        c.depth = sides[nearest];
        c.normal = Vec3(0, 0, 0);
        c.normal[axis] = outward;
        c.point = Vec3(p[0], p[1], bottom);
        c.point[axis] = axis == 0 ? (outward < 0 ? table_.x_min : table_.x_max)
                                  : (outward < 0 ? table_.y_min : table_.y_max);
      }
    }
    finish(c, velocity_at(k, c.point), table ? mu_table : mu_floor);
    if (b.shape == Shape::Cylinder) share(c);
    out.push_back(c);
  };
  if (b.shape == Shape::Sphere) {
    const Vec3& p = k.X.p();
    for (auto kind : {ContactPoint::Other::Table, ContactPoint::Other::Floor})
      touch(p, p[2] - b.half[0], kind);
    return;
  }
  for (int i = 0; i < hull_points(b); ++i) {
    const Vec3 p = k.X * hull_point(b, i);
    for (auto kind : {ContactPoint::Other::Table, ContactPoint::Other::Floor}) touch(p, p[2], kind);
  }
}

bool ContactModel::sphere_touches(const Vec3& center, double radius, int index, const Kin& kin,
                                  ContactPoint& c) const {
  const Body& b = bodies_[index];
  if (b.shape == Shape::Sphere) {
    const Vec3 d = kin.X.p() - center;
    const double dist = d.norm();
    c.depth = radius + b.half[0] - dist;
    if (c.depth <= 0 || dist < 1e-12) return false;
    c.normal = d / dist;
    c.point = kin.X.p() - b.half[0] * c.normal;
  } else if (b.shape == Shape::Cylinder) {
    const Vec3 l = ~kin.X * center;  // sphere centre in the cylinder frame
    const double rho = std::hypot(l[0], l[1]);
    const double scale = rho > b.half[0] ? b.half[0] / rho : 1.0;
    const Vec3 q(l[0] * scale, l[1] * scale, std::clamp(l[2], -b.half[2], b.half[2]));
    const Vec3 gap = l - q;
    const double dist = gap.norm();
    Vec3 outward, surface = q;  // cylinder frame
    if (dist > 1e-12) {
      c.depth = radius - dist;
      if (c.depth <= 0) return false;
      outward = gap / dist;
    } else {  // the centre is inside: leave through the nearest face
      double least = 0;
      inside(b, l, least, outward);
      surface = outward[2] != 0 ? Vec3(l[0], l[1], outward[2] * b.half[2])
                                : Vec3(outward[0] * b.half[0], outward[1] * b.half[0], l[2]);
      c.depth = radius + least;
    }
    c.normal = -(kin.X.R() * outward);
    c.point = kin.X * surface;
  } else {
    const Vec3 l = ~kin.X * center;  // sphere centre in the box frame
    Vec3 q;
    for (int i = 0; i < 3; ++i) q[i] = std::clamp(l[i], -b.half[i], b.half[i]);
    const Vec3 gap = l - q;
    const double dist = gap.norm();
    Vec3 outward;  // box frame, out of the box towards the sphere
    if (dist > 1e-12) {
      c.depth = radius - dist;
      if (c.depth <= 0) return false;
      outward = gap / dist;
    } else {  // the centre is inside: leave through the nearest face
      int axis = 0;
      double least = SimTK::Infinity;
      for (int i = 0; i < 3; ++i) {
        const double room = b.half[i] - std::abs(l[i]);
        if (room < least) least = room, axis = i;
      }
      outward = Vec3(0);
      outward[axis] = l[axis] >= 0 ? 1 : -1;
      q[axis] = outward[axis] * b.half[axis];
      c.depth = radius + least;
    }
    c.normal = -(kin.X.R() * outward);
    c.point = kin.X * q;
  }
  return true;
}

template <class SphereKin>
void ContactModel::sphere_against(const Vec3& center, double radius, SphereKin&& sphere_kin,
                                  int index, const Kin& kin, ContactPoint::Other kind, int other,
                                  double mu, std::vector<ContactPoint>& out) const {
  ContactPoint c;
  c.object = index;
  c.other_kind = kind;
  c.other = other;
  if (!sphere_touches(center, radius, index, kin, c)) return;
  finish(c, velocity_at(kin, c.point) - velocity_at(sphere_kin(), c.point), mu);
  out.push_back(c);
}

void ContactModel::hull_against_hull(int a, const Kin& ka, int b, const Kin& kb,
                                     std::vector<ContactPoint>& out) const {
  const double mu = std::sqrt(bodies_[a].friction * bodies_[b].friction);
  for (int i = 0; i < hull_points(bodies_[a]); ++i) {
    const Vec3 p = ka.X * hull_point(bodies_[a], i);
    double depth = 0;
    Vec3 outward;
    if (!inside(bodies_[b], ~kb.X * p, depth, outward)) continue;
    ContactPoint c;
    c.object = a;
    c.other_kind = ContactPoint::Other::Object;
    c.other = b;
    c.point = p;
    c.normal = kb.X.R() * outward;
    c.depth = depth;
    finish(c, velocity_at(ka, p) - velocity_at(kb, p), mu);
    if (bodies_[a].shape == Shape::Cylinder) share(c);
    out.push_back(c);
  }
}

void ContactModel::evaluate(const SimTK::State& objects, std::vector<ContactPoint>& out) const {
  out.clear();
  const int n = static_cast<int>(bodies_.size());
  std::vector<Kin> kin;
  kin.reserve(bodies_.size());
  for (int i = 0; i < n; ++i) kin.push_back(kinematics_of_body(objects, i));
  // A link's pose always, its velocity only once one of its spheres touches an object.
  std::vector<Kin> robot_kin;
  std::vector<bool> moving_known(groups_.size(), false);
  if (n > 0)
    for (const Group& g : groups_)
      robot_kin.push_back({robot_links_.pose(g.body), SimTK::SpatialVec(Vec3(0), Vec3(0))});
  for (int i = 0; i < n; ++i) {
    if (bodies_[i].dynamic) planes(objects, i, out);
    const Body& b = bodies_[i];
    for (size_t g = 0; g < groups_.size(); ++g) {
      Kin& kg = robot_kin[g];
      if (!may_touch(groups_[g], kg.X, i, kin[i])) continue;
      auto link_kin = [&]() -> const Kin& {
        if (!moving_known[g]) kg.V = robot_links_.velocity(groups_[g].body);
        moving_known[g] = true;
        return kg;
      };
      for (int s = groups_[g].first; s < groups_[g].first + groups_[g].count; ++s)
        sphere_against(kg.X * robot_[s].center, robot_[s].radius, link_kin, i, kin[i],
                       ContactPoint::Other::Robot, s, b.friction, out);
    }
    for (int j = i + 1; j < n; ++j) {
      if (!bodies_[i].dynamic && !bodies_[j].dynamic) continue;
      const bool si = bodies_[i].shape == Shape::Sphere, sj = bodies_[j].shape == Shape::Sphere;
      const double mu = std::sqrt(bodies_[i].friction * bodies_[j].friction);
      if (si) {
        // j pushed by sphere i along +normal.
        sphere_against(
            kin[i].X.p(), bodies_[i].half[0], [&]() -> const Kin& { return kin[i]; }, j, kin[j],
            ContactPoint::Other::Object, i, mu, out);
      } else if (sj) {
        sphere_against(
            kin[j].X.p(), bodies_[j].half[0], [&]() -> const Kin& { return kin[j]; }, i, kin[i],
            ContactPoint::Other::Object, j, mu, out);
      } else {
        hull_against_hull(i, kin[i], j, kin[j], out);
        hull_against_hull(j, kin[j], i, kin[i], out);
      }
    }
  }
}

void ContactModel::robot_touches(const SimTK::State& objects,
                                 std::vector<ContactPoint>& out) const {
  out.clear();
  for (int i = 0; i < static_cast<int>(bodies_.size()); ++i) {
    const Kin kin = kinematics_of_body(objects, i);
    for (const Group& g : groups_) {
      const Transform& X = robot_links_.pose(g.body);
      if (!may_touch(g, X, i, kin)) continue;
      for (int s = g.first; s < g.first + g.count; ++s) {
        ContactPoint c;
        c.object = i;
        c.other_kind = ContactPoint::Other::Robot;
        c.other = s;
        if (!sphere_touches(X * robot_[s].center, robot_[s].radius, i, kin, c)) continue;
        c.stiffness = scale(i, -1) * params_.stiffness;
        out.push_back(c);
      }
    }
  }
}

void ContactModel::robot_on_table(double margin, std::vector<RobotTableContact>& out) const {
  out.clear();
  for (const Group& g : groups_) {
    const Transform& X = robot_links_.pose(g.body);
    if ((X * g.center)[2] - g.radius > table_.top + margin) continue;
    for (int s = g.first; s < g.first + g.count; ++s) {
      const Vec3 c = X * robot_[s].center;
      const double depth = table_.top - (c[2] - robot_[s].radius);
      if (depth <= -margin || depth > table_.thickness + robot_[s].radius) continue;
      if (c[0] < table_.x_min || c[0] > table_.x_max || c[1] < table_.y_min || c[1] > table_.y_max)
        continue;
      out.push_back({s, Vec3(c[0], c[1], table_.top), depth});
    }
  }
}

void ContactModel::apply(const SimTK::State& objects,
                         SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
  std::vector<ContactPoint> contacts;
  evaluate(objects, contacts);
  auto push = [&](int index, const Vec3& point, const Vec3& force) {
    const Body& b = bodies_[index];
    if (!b.dynamic) return;
    const Vec3 origin = object_matter_.getMobilizedBody(b.body).getBodyTransform(objects).p();
    body_forces[b.body] += SimTK::SpatialVec((point - origin) % force, force);
  };
  for (const ContactPoint& c : contacts) {
    push(c.object, c.point, c.force);
    if (c.other_kind == ContactPoint::Other::Object) push(c.other, c.point, -c.force);
  }
}

}  // namespace hebbsim::world
