#include <algorithm>
#include <climits>
#include <cmath>
#include <hebbsim/params.hpp>
#include <sstream>

namespace hebbsim {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Double:
      return "double";
    case ParamType::String:
      return "string";
    case ParamType::Doubles:
      return "list of doubles";
    case ParamType::Strings:
      return "list of strings";
    case ParamType::Path:
      return "path";
    case ParamType::Any:
      return "any";
  }
  return "?";
}

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The range an Int is checked against: its own, within 32 bits.
ParamSpec int_range(const ParamSpec& spec) {
  ParamSpec s = spec;
  if (!(s.min >= INT_MIN)) s.min = INT_MIN, s.min_open = false;
  if (!(s.max <= INT_MAX)) s.max = INT_MAX, s.max_open = false;
  return s;
}

void check_range(const ParamSpec& spec, const Node& value, double v, const std::string& what) {
  const bool low = spec.min_open ? !(v > spec.min) : !(v >= spec.min);
  const bool high = spec.max_open ? !(v < spec.max) : !(v <= spec.max);
  if (low || high)
    throw ConfigError(value.where(),
                      what + " must be " + spec.range_text() + ", not " + value.text());
}

std::string describe(const Node& n) {
  if (n.is_scalar()) return "'" + n.text() + "'";
  return n.is_null() ? "nothing" : n.is_map() ? "a map" : "a list";
}

void check_type(const ParamSpec& spec, const Node& value, const std::string& owner) {
  const std::string what = "parameter '" + spec.name + "' of " + owner;
  auto fail = [&](const std::string& expected) {
    throw ConfigError(value.where(), what + " must be " + expected);
  };
  switch (spec.type) {
    case ParamType::Bool:
      try {
        value.as_bool();
      } catch (const ConfigError&) {
        fail("true or false, not " + describe(value));
      }
      break;
    case ParamType::Int: {
      long long v = 0;
      try {
        v = value.as_int();
      } catch (const ConfigError&) {
        fail("an integer, not " + describe(value));
      }
      check_range(int_range(spec), value, static_cast<double>(v), what);
      break;
    }
    case ParamType::Double: {
      double v = 0;
      try {
        v = value.as_double();
      } catch (const ConfigError&) {
        fail("a finite number, not " + describe(value));
      }
      check_range(spec, value, v, what);
      break;
    }
    case ParamType::String:
      if (!value.is_scalar()) fail("a string");
      break;
    case ParamType::Path:
      if (!value.is_scalar()) fail("a path (a string)");
      break;
    case ParamType::Doubles:
      if (!value.is_sequence()) fail("a list of numbers");
      for (const Node& i : value.items()) check_range(spec, i, i.as_double(), what);
      break;
    case ParamType::Strings:
      if (!value.is_sequence()) fail("a list of strings");
      for (const Node& i : value.items())
        if (!i.is_scalar()) throw ConfigError(i.where(), what + " must be a list of strings");
      break;
    case ParamType::Any:
      break;
  }
}

}  // namespace

std::string ParamSpec::range_text() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max)
    return std::string("in ") + (min_open ? "(" : "[") + number_text(min) + ", " +
           number_text(max) + (max_open ? ")" : "]");
  if (has_min) return (min_open ? "> " : ">= ") + number_text(min);
  if (has_max) return (max_open ? "< " : "<= ") + number_text(max);
  return "";
}

Params::Params(const std::vector<ParamSpec>& specs, const Node& given, const std::string& owner) {
  if (!given.is_null() && !given.is_map())
    throw ConfigError(given.where(), "the parameters of " + owner + " must be a map");
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  for (const auto& [key, value] : given.entries()) {
    const std::string& name = key;  // a structured binding cannot be captured before C++20
    auto spec = std::find_if(specs.begin(), specs.end(),
                             [&](const ParamSpec& s) { return s.name == name; });
    if (spec == specs.end()) {
      std::string msg = "unknown parameter '" + key + "' for " + owner;
      std::string near = closest_match(key, names);
      if (!near.empty())
        msg += "; did you mean '" + near + "'?";
      else if (!names.empty()) {
        msg += " (it takes:";
        for (const auto& n : names) msg += " " + n;
        msg += ")";
      } else {
        msg += " (it takes none)";
      }
      throw ConfigError(given.key_where(key), msg);
    }
    check_type(*spec, value, owner);
  }
  values_ = Node::of_type(Node::Type::Map, given.where());
  for (const auto& spec : specs) {
    if (const Node* v = given.find(spec.name)) {
      values_[spec.name] = *v;
      given_.push_back(spec.name);
    } else if (spec.required()) {
      throw ConfigError(given.where(), "missing required parameter '" + spec.name + "' for " +
                                           owner + " (" + spec.doc + ")");
    } else {
      values_[spec.name] =
          parse_yaml_string(spec.default_yaml, "<default of " + owner + "." + spec.name + ">");
      check_type(spec, values_[spec.name], owner);
    }
  }
}

const Node& Params::node(const std::string& name) const {
  const Node* n = values_.find(name);
  if (!n) throw std::logic_error("parameter '" + name + "' was not declared");
  return *n;
}

bool Params::get_bool(const std::string& name) const { return node(name).as_bool(); }
long long Params::get_int(const std::string& name) const { return node(name).as_int(); }
double Params::get_double(const std::string& name) const { return node(name).as_double(); }
const std::string& Params::get_string(const std::string& name) const { return node(name).text(); }
std::vector<double> Params::get_doubles(const std::string& name) const {
  return node(name).as_doubles();
}

std::vector<std::string> Params::get_strings(const std::string& name) const {
  std::vector<std::string> out;
  for (const Node& i : node(name).items()) out.push_back(i.text());
  return out;
}

std::string Params::get_path(const std::string& name) const {
  const Node& n = node(name);
  if (n.text().empty()) return "";
  if (given(name)) return resolve_path(n);
  // A default is relative to where the experiment runs, not to a "<default ...>" text.
  return resolve_path(Node::scalar(n.text(), {"<default>", 0, 0}));
}

Location Params::where(const std::string& name) const {
  return given(name) ? node(name).where() : values_.where();
}

bool Params::given(const std::string& name) const {
  return std::find(given_.begin(), given_.end(), name) != given_.end();
}

void Params::fail(const std::string& name, const std::string& message) const {
  throw ConfigError(node(name).where(), "parameter '" + name + "': " + message);
}

}  // namespace hebbsim
