#include "world/scene.hpp"

#include <cmath>
#include <set>

namespace hebbsim::scene {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Every key of `node` must be one of `allowed`; `required` ones must be there.
void check_keys(const Node& node, const std::string& what, const std::vector<std::string>& allowed,
                const std::vector<std::string>& required = {}) {
  if (!node.is_map()) throw ConfigError(node.where(), what + " must be a map");
  for (const auto& [key, value] : node.entries()) {
    bool known = false;
    for (const std::string& a : allowed) known = known || a == key;
    if (known) continue;
    std::string hint = closest_match(key, allowed);
    throw ConfigError(node.key_where(key),
                      "unknown key '" + key + "' in " + what +
                          (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  for (const std::string& r : required)
    if (!node.has(r)) throw ConfigError(node.where(), what + ": missing required key '" + r + "'");
}

Eigen::Vector3d vec3(const Node& node) {
  std::vector<double> v = node.as_doubles();
  if (v.size() != 3) throw ConfigError(node.where(), "expected 3 numbers [x, y, z]");
  return {v[0], v[1], v[2]};
}

Eigen::Vector2d vec2(const Node& node) {
  std::vector<double> v = node.as_doubles();
  if (v.size() != 2) throw ConfigError(node.where(), "expected 2 numbers");
  return {v[0], v[1]};
}

double positive(const Node& node, const std::string& what, bool allow_zero = false) {
  double v = node.as_double();
  if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0))
    throw ConfigError(
        node.where(),
        what + " must be " + (allow_zero ? "non-negative" : "positive") + ", found " + node.text());
  return v;
}

class ColorTable {
 public:
  explicit ColorTable(const Node* colors) {
    if (!colors) return;
    if (!colors->is_map())
      throw ConfigError(colors->where(), "colors must be a map of name: [r, g, b, a]");
    for (const auto& [name, value] : colors->entries()) named_[name] = literal(value);
  }
  Rgba operator()(const Node& node) const {
    if (node.is_scalar()) {
      auto it = named_.find(node.text());
      if (it != named_.end()) return it->second;
      std::vector<std::string> names;
      for (const auto& [n, c] : named_) names.push_back(n);
      std::string hint = closest_match(node.text(), names);
      throw ConfigError(node.where(), "unknown colour '" + node.text() + "'" +
                                          (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
    return literal(node);
  }

 private:
  static Rgba literal(const Node& node) {
    std::vector<double> v = node.as_doubles();
    if (v.size() != 3 && v.size() != 4)
      throw ConfigError(node.where(), "a colour is [r, g, b] or [r, g, b, a]");
    Rgba c{1, 1, 1, 1};
    for (size_t i = 0; i < v.size(); ++i) {
      if (v[i] < 0 || v[i] > 1)
        throw ConfigError(node.where(), "colour components must be in 0..1");
      c[i] = static_cast<float>(v[i]);
    }
    return c;
  }
  std::map<std::string, Rgba> named_;
};

// `sleep: true` (the defaults), `sleep: false`, or a map of what differs from the defaults.
Physics::Sleep parse_sleep(const Node& n) {
  Physics::Sleep s;
  if (!n.is_map()) {
    s.enabled = n.as_bool();
    return s;
  }
  check_keys(n, "physics.sleep", {"after", "speed", "spin", "margin"});
  s.enabled = true;
  if (const Node* v = n.find("after")) s.after = positive(*v, "physics.sleep.after", true);
  if (const Node* v = n.find("speed")) s.speed = positive(*v, "physics.sleep.speed");
  if (const Node* v = n.find("spin")) s.spin = positive(*v, "physics.sleep.spin");
  if (const Node* v = n.find("margin")) s.margin = positive(*v, "physics.sleep.margin", true);
  return s;
}

Physics parse_physics(const Node& n) {
  check_keys(
      n, "physics",
      {"step", "guard_period", "gravity", "contact", "arm_force_limit", "max_speed", "sleep"});
  Physics p;
  if (const Node* v = n.find("step")) p.step = positive(*v, "physics.step");
  if (const Node* v = n.find("guard_period")) p.guard_period = positive(*v, "physics.guard_period");
  if (p.guard_period < p.step)
    throw ConfigError(n.where(), "physics.guard_period must be at least physics.step");
  if (const Node* v = n.find("gravity")) p.gravity = vec3(*v);
  if (const Node* c = n.find("contact")) {
    check_keys(*c, "physics.contact",
               {"stiffness", "damping", "reference_mass", "transition_velocity"});
    if (const Node* v = c->find("stiffness")) p.stiffness = positive(*v, "contact stiffness");
    if (const Node* v = c->find("damping")) p.damping = positive(*v, "contact damping", true);
    if (const Node* v = c->find("reference_mass"))
      p.reference_mass = positive(*v, "contact reference_mass");
    if (const Node* v = c->find("transition_velocity"))
      p.transition_velocity = positive(*v, "contact transition_velocity");
  }
  if (const Node* v = n.find("arm_force_limit"))
    p.arm_force_limit = positive(*v, "arm_force_limit");
  if (const Node* v = n.find("max_speed")) p.max_speed = positive(*v, "max_speed");
  if (const Node* v = n.find("sleep")) p.sleep = parse_sleep(*v);
  return p;
}

DhLink parse_link(const Node& n, const std::set<std::string>& known_joints) {
  check_keys(n, "a chain link",
             {"joint", "a", "d", "alpha", "offset", "fixed", "limits", "mass", "com", "inertia"},
             {"joint", "a", "d", "alpha", "offset"});
  DhLink l;
  l.joint = n.at("joint").text();
  l.a = n.at("a").as_double();
  l.d = n.at("d").as_double();
  l.alpha = n.at("alpha").as_double() * kDeg;
  l.offset = n.at("offset").as_double() * kDeg;
  if (const Node* f = n.find("fixed")) {
    for (const char* key : {"limits", "mass", "com", "inertia"})
      if (n.has(key))
        throw ConfigError(n.key_where(key), std::string("a fixed link has no '") + key + "'");
    l.fixed = f->as_double() * kDeg;
    return l;
  }
  if (!known_joints.count(l.joint)) {
    std::vector<std::string> names(known_joints.begin(), known_joints.end());
    std::string hint = closest_match(l.joint, names);
    throw ConfigError(n.at("joint").where(),
                      "unknown joint '" + l.joint + "'" +
                          (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  for (const char* key : {"limits", "mass", "com", "inertia"})
    if (!n.has(key))
      throw ConfigError(n.where(), "joint '" + l.joint + "': missing required key '" + key + "'");
  std::vector<double> lim = n.at("limits").as_doubles();
  if (lim.size() != 2 || !(lim[0] < lim[1]))
    throw ConfigError(n.at("limits").where(), "limits must be [lower, upper] with lower < upper");
  l.lower = lim[0] * kDeg;
  l.upper = lim[1] * kDeg;
  l.mass = positive(n.at("mass"), "joint '" + l.joint + "': mass");
  l.com = vec3(n.at("com"));
  l.inertia = vec3(n.at("inertia"));
  const Eigen::Vector3d& I = l.inertia;
  if (I.minCoeff() <= 0 || I.x() > I.y() + I.z() || I.y() > I.x() + I.z() || I.z() > I.x() + I.y())
    throw ConfigError(n.at("inertia").where(),
                      "inertia must be positive and satisfy the triangle inequality");
  return l;
}

Part parse_part(const Node& n, const ColorTable& colors, const std::set<std::string>& links) {
  check_keys(n, "a part",
             {"link", "shape", "center", "size", "from", "to", "radius", "color", "contact"},
             {"link", "shape", "color"});
  Part p;
  p.link = n.at("link").text();
  if (!links.count(p.link)) {
    std::vector<std::string> names(links.begin(), links.end());
    std::string hint = closest_match(p.link, names);
    throw ConfigError(
        n.at("link").where(),
        "unknown link '" + p.link + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  const std::string& shape = n.at("shape").text();
  auto need = [&](const char* key) -> const Node& {
    if (!n.has(key)) throw ConfigError(n.where(), "a " + shape + " part needs '" + key + "'");
    return n.at(key);
  };
  auto forbid = [&](std::initializer_list<const char*> keys) {
    for (const char* key : keys)
      if (n.has(key))
        throw ConfigError(n.key_where(key), "a " + shape + " part has no '" + key + "'");
  };
  if (shape == "box") {
    p.shape = Shape::Box;
    p.center = vec3(need("center"));
    p.size = vec3(need("size"));
    if (p.size.minCoeff() <= 0)
      throw ConfigError(n.at("size").where(), "box size must be positive");
    forbid({"from", "to", "radius"});
  } else if (shape == "sphere") {
    p.shape = Shape::Sphere;
    p.center = vec3(need("center"));
    p.radius = positive(need("radius"), "radius");
    forbid({"from", "to", "size"});
  } else if (shape == "capsule" || shape == "cylinder") {
    p.shape = shape == "capsule" ? Shape::Capsule : Shape::Cylinder;
    p.from = vec3(need("from"));
    p.to = vec3(need("to"));
    p.radius = positive(need("radius"), "radius");
    if ((p.to - p.from).norm() < 1e-6) throw ConfigError(n.where(), "from and to must differ");
    forbid({"center", "size"});
  } else {
    throw ConfigError(n.at("shape").where(),
                      "unknown shape '" + shape + "' (one of box, sphere, capsule, cylinder)");
  }
  p.rgba = colors(n.at("color"));
  if (const Node* c = n.find("contact")) {
    p.contact = c->text();
    if (p.link == "ground")
      throw ConfigError(c->where(), "fixed parts do not collide (only robot links do)");
  }
  return p;
}

Camera parse_camera(const Node& n, const std::set<std::string>& links) {
  check_keys(
      n, "a camera",
      {"name", "link", "position", "look_at", "width", "height", "fx", "fy", "cx", "cy", "fov_y"},
      {"name", "width", "height"});
  Camera c;
  c.spec.name = n.at("name").text();
  // Pixels: an image the renderer can allocate.
  c.spec.width = static_cast<int>(n.at("width").as_int(1, 8192));
  c.spec.height = static_cast<int>(n.at("height").as_int(1, 8192));
  if (const Node* l = n.find("link")) {
    c.link = l->text();
    if (!links.count(c.link) || c.link == "ground")
      throw ConfigError(l->where(), "unknown link '" + c.link + "'");
    if (n.has("position") || n.has("look_at"))
      throw ConfigError(n.where(), "a camera is either on a link or at a position, not both");
  } else {
    if (!n.has("position") || !n.has("look_at"))
      throw ConfigError(n.where(),
                        "camera '" + c.spec.name + "' needs a link, or position and look_at");
    c.position = vec3(n.at("position"));
    c.look_at = vec3(n.at("look_at"));
    if ((c.look_at - c.position).norm() < 1e-6)
      throw ConfigError(n.where(), "look_at must differ from position");
  }
  if (const Node* f = n.find("fov_y")) {
    if (n.has("fx") || n.has("fy")) throw ConfigError(f->where(), "give either fov_y or fx, fy");
    double fov = positive(*f, "fov_y") * kDeg;
    if (fov >= M_PI) throw ConfigError(f->where(), "fov_y must be below 180 degrees");
    c.spec.fy = c.spec.fx = 0.5 * c.spec.height / std::tan(0.5 * fov);
  } else {
    for (const char* key : {"fx", "fy"})
      if (!n.has(key))
        throw ConfigError(n.where(), "camera '" + c.spec.name + "' needs fx and fy, or fov_y");
    c.spec.fx = positive(n.at("fx"), "fx");
    c.spec.fy = positive(n.at("fy"), "fy");
  }
  c.spec.cx = n.has("cx") ? n.at("cx").as_double() : 0.5 * c.spec.width;
  c.spec.cy = n.has("cy") ? n.at("cy").as_double() : 0.5 * c.spec.height;
  return c;
}

// robot.command: the arm's joints in command order, each once, with its speed limit and
// population size.
std::vector<ArmJoint> parse_command(const Node& list, const std::set<std::string>& moving) {
  if (!list.is_sequence() || list.items().empty())
    throw ConfigError(list.where(),
                      "command must be a list of {joint: NAME, max_speed: DEG_S, neurons: N}");
  std::vector<ArmJoint> out;
  for (const Node& item : list.items()) {
    check_keys(item, "a command joint", {"joint", "max_speed", "neurons"},
               {"joint", "max_speed", "neurons"});
    ArmJoint j;
    j.joint = item.at("joint").text();
    if (!moving.count(j.joint))
      throw ConfigError(item.at("joint").where(), "'" + j.joint + "' is no moving joint");
    for (const ArmJoint& other : out)
      if (other.joint == j.joint)
        throw ConfigError(item.at("joint").where(), "'" + j.joint + "' is commanded twice");
    j.max_speed = positive(item.at("max_speed"), "max_speed");
    j.neurons = static_cast<int>(item.at("neurons").as_int(1, 10000));
    out.push_back(j);
  }
  return out;
}

// robot.base: a rigid transform, 4 rows of 4.
Eigen::Matrix4d parse_base(const Node& base) {
  Eigen::Matrix4d out = Eigen::Matrix4d::Identity();
  if (!base.is_sequence() || base.items().size() != 4)
    throw ConfigError(base.where(), "base must be 4 rows of 4");
  for (int r = 0; r < 4; ++r) {
    std::vector<double> row = base.items()[r].as_doubles();
    if (row.size() != 4) throw ConfigError(base.items()[r].where(), "base must be 4 rows of 4");
    for (int c = 0; c < 4; ++c) out(r, c) = row[c];
  }
  Eigen::Matrix3d R = out.topLeftCorner<3, 3>();
  if (!(R.transpose() * R).isIdentity(1e-9) || std::abs(R.determinant() - 1) > 1e-9 ||
      !out.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)))
    throw ConfigError(base.where(), "base must be a rigid transform (rotation and translation)");
  return out;
}

// robot.chains: the arm and the head, every joint of joint_order() in one of them once, fixed
// links before the moving ones. `moving` gets the joints' names.
std::vector<Chain> parse_chains(const Node& chains, std::set<std::string>& moving) {
  std::set<std::string> known(joint_order().begin(), joint_order().end());
  check_keys(chains, "robot.chains", {"arm", "head"}, {"arm", "head"});
  std::vector<Chain> out;
  for (const auto& [name, list] : chains.entries()) {
    if (!list.is_sequence()) throw ConfigError(list.where(), "a chain is a list of links");
    Chain chain{name, {}};
    for (const Node& item : list.items()) {
      DhLink l = parse_link(item, known);
      if (!l.fixed) {
        if (!moving.insert(l.joint).second)
          throw ConfigError(item.where(), "joint '" + l.joint + "' appears twice");
      } else if (!chain.links.empty() && !chain.links.back().fixed) {
        throw ConfigError(item.where(), "fixed links must come before the moving ones");
      }
      chain.links.push_back(l);
    }
    out.push_back(chain);
  }
  for (const std::string& j : joint_order())
    if (!moving.count(j))
      throw ConfigError(chains.where(), "joint '" + j + "' is missing from the chains");
  return out;
}

// posture: every moving joint's angle (degrees), within its limits; in radians.
std::map<std::string, double> parse_posture(const Node& posture, const std::vector<Chain>& chains) {
  check_keys(posture, "posture", joint_order(), joint_order());
  std::map<std::string, double> out;
  for (const Chain& chain : chains)
    for (const DhLink& l : chain.links) {
      if (l.fixed) continue;
      const Node& v = posture.at(l.joint);
      double q = v.as_double() * kDeg;
      if (q < l.lower - 1e-12 || q > l.upper + 1e-12)
        throw ConfigError(v.where(), "posture of '" + l.joint + "' is outside its limits");
      out[l.joint] = q;
    }
  return out;
}

Table parse_table(const Node& table, const ColorTable& colors) {
  check_keys(table, "table",
             {"center", "size", "top", "thickness", "leg_radius", "color", "friction"},
             {"center", "size", "top"});
  Table t;
  t.center = vec2(table.at("center"));
  t.size = vec2(table.at("size"));
  if (t.size.minCoeff() <= 0)
    throw ConfigError(table.at("size").where(), "table size must be positive");
  t.top = table.at("top").as_double();
  if (const Node* v = table.find("thickness")) t.thickness = positive(*v, "table thickness");
  if (const Node* v = table.find("leg_radius")) t.leg_radius = positive(*v, "leg_radius");
  if (const Node* v = table.find("color")) t.rgba = colors(*v);
  if (const Node* v = table.find("friction")) t.friction = positive(*v, "table friction", true);
  return t;
}

// floor: below the table.
Floor parse_floor(const Node& floor, const Table& table, const ColorTable& colors) {
  check_keys(floor, "floor", {"z", "size", "color"}, {"z"});
  Floor f;
  f.z = floor.at("z").as_double();
  if (f.z >= table.top - table.thickness)
    throw ConfigError(floor.at("z").where(), "the floor must be below the table");
  if (const Node* v = floor.find("size")) f.size = positive(*v, "floor size");
  if (const Node* v = floor.find("color")) f.rgba = colors(*v);
  return f;
}

}  // namespace

const std::vector<std::string>& joint_order() {
  static const std::vector<std::string> names{
      "shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",    "wrist_prosup", "wrist_pitch",
      "wrist_yaw",      "neck_pitch",    "neck_roll",    "neck_yaw", "eyes_tilt",    "eyes_pan"};
  return names;
}

Scene load(const std::string& path) {
  Node root = load_experiment(path, {});  // a scene may extend another (`extends:`)
  check_keys(root, "the scene",
             {"physics", "colors", "robot", "posture", "table", "floor", "cameras"},
             {"robot", "posture", "table", "cameras"});
  Scene s;
  s.file = path;
  if (const Node* p = root.find("physics")) s.physics = parse_physics(*p);
  ColorTable colors(root.find("colors"));

  const Node& robot = root.at("robot");
  check_keys(robot, "robot", {"base", "chains", "hand", "command", "parts"},
             {"base", "chains", "hand", "parts"});
  s.base = parse_base(robot.at("base"));
  std::set<std::string> seen;  // the moving joints
  s.chains = parse_chains(robot.at("chains"), seen);
  s.hand_link = robot.at("hand").text();
  if (!seen.count(s.hand_link))
    throw ConfigError(robot.at("hand").where(), "unknown link '" + s.hand_link + "'");
  if (const Node* command = robot.find("command")) s.command = parse_command(*command, seen);
  std::set<std::string> links = seen;
  links.insert("ground");
  const Node& parts = robot.at("parts");
  if (!parts.is_sequence()) throw ConfigError(parts.where(), "parts must be a list");
  for (const Node& item : parts.items()) s.parts.push_back(parse_part(item, colors, links));

  s.posture = parse_posture(root.at("posture"), s.chains);
  s.table = parse_table(root.at("table"), colors);
  if (const Node* floor = root.find("floor")) s.floor = parse_floor(*floor, s.table, colors);

  const Node& cameras = root.at("cameras");
  if (!cameras.is_sequence()) throw ConfigError(cameras.where(), "cameras must be a list");
  for (const Node& item : cameras.items()) {
    Camera c = parse_camera(item, links);
    for (const Camera& other : s.cameras)
      if (other.spec.name == c.spec.name)
        throw ConfigError(item.where(), "camera '" + c.spec.name + "' twice");
    s.cameras.push_back(c);
  }
  return s;
}

}  // namespace hebbsim::scene
