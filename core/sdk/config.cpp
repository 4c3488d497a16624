#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <hebbsim/config.hpp>
#include <hebbsim/files.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace hebbsim {

std::string Location::str() const {
  if (file.empty()) return "<unknown>";
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ConfigError::ConfigError(Location where, const std::string& message)
    : std::runtime_error(where.str() + ": error: " + message),
      where_(std::move(where)),
      message_(message) {}

ConfigError::~ConfigError() = default;

Node Node::scalar(std::string text, Location where) {
  Node n;
  n.type_ = Type::Scalar;
  n.text_ = std::move(text);
  n.where_ = std::move(where);
  return n;
}

namespace {
const char* type_name(Node::Type t) {
  switch (t) {
    case Node::Type::Null:
      return "nothing";
    case Node::Type::Scalar:
      return "a scalar";
    case Node::Type::Sequence:
      return "a list";
    case Node::Type::Map:
      return "a map";
  }
  return "?";
}
}  // namespace

const std::string& Node::text() const {
  if (type_ != Type::Scalar)
    throw ConfigError(where_, std::string("expected a scalar, found ") + type_name(type_));
  return text_;
}

double Node::as_double() const {
  const std::string& s = text();
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(begin, &end);
  if (s.empty() || end != begin + s.size() || errno == ERANGE || !std::isfinite(v))
    throw ConfigError(where_, "expected a finite number, found '" + s + "'");
  return v;
}

long long Node::as_int() const {
  const std::string& s = text();
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(begin, &end, 10);
  if (s.empty() || end != begin + s.size() || errno == ERANGE)
    throw ConfigError(where_, "expected an integer, found '" + s + "'");
  return v;
}

long long Node::as_int(long long min, long long max) const {
  long long v = 0;
  try {
    v = as_int();
  } catch (const ConfigError&) {
    // Out of 64 bits is out of range too: say the range, not only "not an integer".
    throw ConfigError(where_, "expected an integer in [" + std::to_string(min) + ", " +
                                  std::to_string(max) + "], found '" + text() + "'");
  }
  if (v < min || v > max)
    throw ConfigError(where_, "must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                                  "], not " + std::to_string(v));
  return v;
}

std::uint64_t Node::as_uint64() const {
  const std::string& s = text();
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  // strtoull accepts "-1" (and wraps it): only digits are a seed.
  if (s.empty() || !std::all_of(s.begin(), s.end(), ::isdigit) || end != s.c_str() + s.size() ||
      errno == ERANGE)
    throw ConfigError(where_,
                      "expected a whole number in [0, 18446744073709551615], found '" + s + "'");
  return v;
}

bool Node::as_bool() const {
  std::string s = text();
  std::transform(s.begin(), s.end(), s.begin(), ::tolower);
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  throw ConfigError(where_, "expected true or false, found '" + text_ + "'");
}

std::vector<double> Node::as_doubles() const {
  if (is_scalar()) return {as_double()};
  if (!is_sequence())
    throw ConfigError(where_, std::string("expected a list of numbers, found ") + type_name(type_));
  std::vector<double> out;
  for (const Node& item : items_) out.push_back(item.as_double());
  return out;
}

void Node::push_back(Node item) {
  if (type_ == Type::Null) type_ = Type::Sequence;
  items_.push_back(std::move(item));
}

const Node* Node::find(const std::string& key) const {
  for (const auto& [k, v] : entries_)
    if (k == key) return &v;
  return nullptr;
}

bool Node::has(const std::string& key) const { return find(key) != nullptr; }

const Node& Node::at(const std::string& key) const {
  if (!is_map())
    throw ConfigError(where_, "expected a map with key '" + key + "', found " + type_name(type_));
  const Node* n = find(key);
  if (!n) throw ConfigError(where_, "missing required key '" + key + "'");
  return *n;
}

Node& Node::operator[](const std::string& key) {
  if (type_ == Type::Null) type_ = Type::Map;
  for (auto& [k, v] : entries_)
    if (k == key) return v;
  entries_.emplace_back(key, Node{});
  key_wheres_.push_back(where_);
  return entries_.back().second;
}

void Node::erase(const std::string& key) {
  for (size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].first == key) {
      entries_.erase(entries_.begin() + static_cast<long>(i));
      key_wheres_.erase(key_wheres_.begin() + static_cast<long>(i));
      return;
    }
  }
}

Location Node::key_where(const std::string& key) const {
  for (size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].first == key) return key_wheres_[i];
  return where_;
}

void Node::merge(const Node& overlay) {
  if (is_map() && overlay.is_map()) {
    for (size_t i = 0; i < overlay.entries_.size(); ++i) {
      const auto& [k, v] = overlay.entries_[i];
      bool existed = has(k);
      Node& mine = (*this)[k];
      if (existed && mine.is_map() && v.is_map()) {
        mine.merge(v);
      } else {
        mine = v;
      }
      // The key's location is where it was last written.
      for (size_t j = 0; j < entries_.size(); ++j)
        if (entries_[j].first == k) key_wheres_[j] = overlay.key_wheres_[i];
    }
    return;
  }
  *this = overlay;
}

namespace {

void emit(YAML::Emitter& out, const Node& n) {
  switch (n.type()) {
    case Node::Type::Null:
      out << YAML::Null;
      break;
    case Node::Type::Scalar:
      out << n.text();
      break;
    case Node::Type::Sequence: {
      bool flat = std::all_of(n.items().begin(), n.items().end(),
                              [](const Node& i) { return i.is_scalar(); });
      if (flat) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const Node& i : n.items()) emit(out, i);
      out << YAML::EndSeq;
      break;
    }
    case Node::Type::Map:
      out << YAML::BeginMap;
      for (const auto& [k, v] : n.entries()) {
        out << YAML::Key << k << YAML::Value;
        emit(out, v);
      }
      out << YAML::EndMap;
      break;
  }
}

// yaml-cpp's tree shares aliased nodes; ours copies them. The limits count what the copy
// holds, so that an alias bomb stops at its first line instead of filling the memory.
struct Converter {
  std::string file;
  std::size_t values = 0;
  std::size_t scalar_bytes = 0;  // copied so far: aliases of one long scalar count each time
  Location at(const YAML::Mark& m) const { return {file, m.line + 1, m.column + 1}; }

  void count(const YAML::Node& y, int depth) {
    if (++values > kMaxYamlValues)
      throw ConfigError(at(y.Mark()), "more than " + std::to_string(kMaxYamlValues) +
                                          " values (aliases expand to too much)");
    if (depth > kMaxYamlDepth)
      throw ConfigError(at(y.Mark()),
                        "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
  }
  const std::string& scalar(const YAML::Node& y) {
    if (y.Scalar().size() > kMaxYamlScalar)
      throw ConfigError(at(y.Mark()), "a scalar of " + std::to_string(y.Scalar().size()) +
                                          " bytes (at most " + std::to_string(kMaxYamlScalar) +
                                          ")");
    scalar_bytes += y.Scalar().size();
    if (scalar_bytes > kMaxYamlScalarBytes)
      throw ConfigError(at(y.Mark()), "more than " + std::to_string(kMaxYamlScalarBytes) +
                                          " bytes of values (aliases expand to too much)");
    return y.Scalar();
  }

  Node convert(const YAML::Node& y, int depth = 0) {
    count(y, depth);
    switch (y.Type()) {
      case YAML::NodeType::Scalar:
        return Node::scalar(scalar(y), at(y.Mark()));
      case YAML::NodeType::Sequence: {
        Node seq = Node::of_type(Node::Type::Sequence, at(y.Mark()));
        for (const auto& item : y) seq.push_back(convert(item, depth + 1));
        return seq;
      }
      case YAML::NodeType::Map: {
        Node map = Node::of_type(Node::Type::Map, at(y.Mark()));
        for (const auto& kv : y) {
          if (!kv.first.IsScalar())
            throw ConfigError(at(kv.first.Mark()),
                              "a key must be a plain value, not a list or map");
          const std::string& key = scalar(kv.first);
          if (map.has(key)) throw ConfigError(at(kv.first.Mark()), "duplicate key '" + key + "'");
          map[key] = convert(kv.second, depth + 1);
          map.set_key_where(key, at(kv.first.Mark()));
        }
        return map;
      }
      default: {
        Node n;
        n.set_where(at(y.Mark()));
        return n;
      }
    }
  }
};

Node parse(const std::string& text, const std::string& name) {
  if (text.size() > kMaxYamlBytes)
    throw ConfigError({name, 0, 0}, "more than " + std::to_string(kMaxYamlBytes) + " bytes");
  try {
    return Converter{name}.convert(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    throw ConfigError({name, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

Node load_with_extends(const std::string& path, const Location& asked_at,
                       const std::string& asked_name, std::vector<std::string>& stack) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(fs::absolute(path), ec);
  std::string key = canonical.string();
  if (std::find(stack.begin(), stack.end(), key) != stack.end()) {
    std::string chain;
    for (const auto& s : stack) chain += fs::path(s).filename().string() + " -> ";
    throw ConfigError(asked_at, "extends cycle: " + chain + fs::path(key).filename().string());
  }
  // A missing file is named where it was asked for; anything else that is not a regular
  // file (a device, a FIFO, a directory) is refused by parse_yaml_file, naming the path.
  if (!fs::exists(canonical))
    throw ConfigError(asked_at, "cannot open file '" + path + "'" +
                                    (asked_at.line > 0 ? " (extends: " + asked_name + ")" : ""));
  Node file = parse_yaml_file(path);
  if (file.is_null()) file = Node::of_type(Node::Type::Map, {path, 1, 1});
  if (!file.is_map()) throw ConfigError(file.where(), "an experiment file must be a map of keys");
  const Node* ext = file.find("extends");
  if (!ext) ext = file.find("include");
  if (!ext) return file;

  stack.push_back(key);
  std::vector<const Node*> bases;
  if (ext->is_sequence()) {
    for (const Node& i : ext->items()) bases.push_back(&i);
  } else {
    bases.push_back(ext);
  }
  Node merged = Node::of_type(Node::Type::Map, file.where());
  for (const Node* base : bases) {
    if (base->text().find('\0') != std::string::npos)
      throw ConfigError(base->where(), "extends: a file name cannot contain a NUL byte");
    merged.merge(load_with_extends(resolve_path(*base), base->where(), base->text(), stack));
  }
  stack.pop_back();
  Node own = file;
  own.erase("extends");
  own.erase("include");
  merged.merge(own);
  return merged;
}

}  // namespace

Node Node::of_type(Type type, Location where) {
  Node n;
  n.type_ = type;
  n.where_ = std::move(where);
  return n;
}

void Node::set_key_where(const std::string& key, Location where) {
  for (size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].first == key) key_wheres_[i] = std::move(where);
}

std::string Node::to_yaml() const {
  YAML::Emitter out;
  emit(out, *this);
  return std::string(out.c_str()) + "\n";
}

Node parse_yaml_string(const std::string& text, const std::string& name) {
  return parse(text, name);
}

Node parse_yaml_file(const std::string& path) {
  return parse(read_file(path, kMaxYamlBytes), path);
}

void apply_override(Node& root, const std::string& assignment) {
  const Location where{"<command line: --set " + assignment + ">", 0, 0};
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(where, "expected --set path.to.key=value");
  std::string path = assignment.substr(0, eq);
  Node value = parse(assignment.substr(eq + 1), where.file);
  value.set_where(where);
  Node* at = &root;
  std::stringstream ss(path);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(ss, part, '.')) {
    parts.push_back(part);
    if (parts.size() > static_cast<size_t>(kMaxYamlDepth))
      throw ConfigError(where, "the path has more than " + std::to_string(kMaxYamlDepth) +
                                   " levels: no experiment nests that deep");
  }
  for (size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].empty()) throw ConfigError(where, "empty key in '" + path + "'");
    if (!at->is_map() && !at->is_null())
      throw ConfigError(where, "'" + parts[i - 1] + "' is not a map, cannot set '" + path + "'");
    const bool created = !at->has(parts[i]);
    Node& next = (*at)[parts[i]];
    if (created) next.set_where(where);  // a map the path makes: its errors are the --set's
    at->set_key_where(parts[i], where);
    if (i + 1 == parts.size()) {
      next.merge(value);
      if (!value.is_map()) next = value;
    }
    at = &next;
  }
}

Node load_experiment(const std::string& path, const std::vector<std::string>& overrides) {
  std::vector<std::string> stack;
  Node root = load_with_extends(path, {path, 0, 0}, path, stack);
  for (const std::string& o : overrides) apply_override(root, o);
  return root;
}

Location location_of(const std::string& file, const std::string& text, std::size_t offset) {
  Location at{file, 1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++at.line, at.column = 1;
    else
      ++at.column;
  }
  return at;
}

std::string resolve_path(const Node& node) {
  fs::path p(node.text());
  if (p.is_absolute()) return p.string();
  const std::string& file = node.where().file;
  fs::path base =
      (file.empty() || file[0] == '<') ? fs::current_path() : fs::path(file).parent_path();
  return fs::absolute(base / p).lexically_normal().string();
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_d = std::max(2, static_cast<int>(word.size()) / 3) + 1;
  for (const auto& c : candidates) {
    int d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace hebbsim
