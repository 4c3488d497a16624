#include <algorithm>
#include <hebbsim/params.hpp>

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
    case ParamType::Int:
      try {
        value.as_int();
      } catch (const ConfigError&) {
        fail("an integer, not " + describe(value));
      }
      break;
    case ParamType::Double:
      try {
        value.as_double();
      } catch (const ConfigError&) {
        fail("a number, not " + describe(value));
      }
      break;
    case ParamType::String:
      if (!value.is_scalar()) fail("a string");
      break;
    case ParamType::Path:
      if (!value.is_scalar()) fail("a path (a string)");
      break;
    case ParamType::Doubles:
      if (!value.is_sequence()) fail("a list of numbers");
      value.as_doubles();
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

Params::Params(const std::vector<ParamSpec>& specs, const Node& given, const std::string& owner) {
  if (!given.is_null() && !given.is_map())
    throw ConfigError(given.where(), "the parameters of " + owner + " must be a map");
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  for (const auto& [key, value] : given.entries()) {
    auto spec =
        std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; });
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
