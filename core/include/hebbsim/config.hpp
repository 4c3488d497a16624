// Experiment configuration tree: YAML values that remember where they came from,
// so every error can say FILE:LINE:COL.
#pragma once

#include <cstdint>
#include <hebbsim/export.hpp>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace hebbsim {

struct HEBBSIM_API Location {
  std::string file;  // "<command line>" for --set overrides
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based
  std::string str() const;
};

// Every user-facing configuration problem. what() is "FILE:LINE:COL: error: message".
class HEBBSIM_API ConfigError : public std::runtime_error {
 public:
  ConfigError(Location where, const std::string& message);
  // Out of line: the vtable lives in libhebbsim, not in the plugin that threw, so the
  // exception survives the plugin library being unloaded while it is in flight.
  ~ConfigError() override;
  const Location& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  Location where_;
  std::string message_;
};

// A YAML value: null, scalar, sequence or map. Maps keep the order of their keys.
class HEBBSIM_API Node {
 public:
  enum class Type { Null, Scalar, Sequence, Map };

  Node() = default;
  static Node scalar(std::string text, Location where = {});
  static Node of_type(Type type, Location where = {});  // an empty sequence or map

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::Null; }
  bool is_scalar() const { return type_ == Type::Scalar; }
  bool is_sequence() const { return type_ == Type::Sequence; }
  bool is_map() const { return type_ == Type::Map; }
  const Location& where() const { return where_; }
  void set_where(Location where) { where_ = std::move(where); }

  // Scalars. Throw ConfigError (at this node) when the text is not of that type. Numbers are
  // finite; integers are read at 64 bits, and narrowed only through a range.
  const std::string& text() const;
  double as_double() const;
  long long as_int() const;
  long long as_int(long long min, long long max) const;  // "must be in [min, max]" otherwise
  std::uint64_t as_uint64() const;                       // 0 to 2^64 - 1, no sign
  bool as_bool() const;
  std::vector<double> as_doubles() const;  // a sequence of numbers (or one number)

  // Sequences.
  const std::vector<Node>& items() const { return items_; }
  void push_back(Node item);

  // Maps.
  bool has(const std::string& key) const;
  const Node& at(const std::string& key) const;  // throws ConfigError naming the key
  const Node* find(const std::string& key) const;
  Node& operator[](const std::string& key);  // inserts a null node when absent
  void erase(const std::string& key);
  const std::vector<std::pair<std::string, Node>>& entries() const { return entries_; }
  // Location of a key itself (for "unknown key" errors).
  Location key_where(const std::string& key) const;
  void set_key_where(const std::string& key, Location where);

  // Deep-merge `overlay` into this node: maps merge key by key, anything else replaces.
  void merge(const Node& overlay);

  // YAML text of this node (block style), for config.resolved.yaml.
  std::string to_yaml() const;

 private:
  Type type_ = Type::Null;
  Location where_;
  std::string text_;
  std::vector<Node> items_;
  std::vector<std::pair<std::string, Node>> entries_;
  std::vector<Location> key_wheres_;
};

// What a YAML text may hold: parsing refuses more, at the place it is exceeded (an alias
// bomb, a file that never ends, nesting that would exhaust the stack).
inline constexpr std::size_t kMaxYamlBytes = 4 << 20;
inline constexpr std::size_t kMaxYamlScalar = 64 << 10;  // bytes of one scalar
inline constexpr int kMaxYamlDepth = 64;
inline constexpr std::size_t kMaxYamlValues = 200000;         // values after expanding aliases
inline constexpr std::size_t kMaxYamlScalarBytes = 16 << 20;  // all scalars, aliases expanded

// Parse one YAML file (no `extends:` handling). Syntax errors become ConfigError.
HEBBSIM_API Node parse_yaml_file(const std::string& path);
HEBBSIM_API Node parse_yaml_string(const std::string& text, const std::string& name);

// Load an experiment: follows `extends:` (a path or a list of paths, relative to the
// file), detects cycles, merges base first, then applies `--set a.b.c=value` overrides.
HEBBSIM_API Node load_experiment(const std::string& path,
                                 const std::vector<std::string>& overrides = {});

// One `--set a.b.c=value` (the value is YAML) applied to `root`, making maps on the way.
HEBBSIM_API void apply_override(Node& root, const std::string& assignment);

// Where byte `offset` of `text` (the contents of `file`) is: for parsers that report an
// offset (JSON), so that their errors read FILE:LINE:COL too.
HEBBSIM_API Location location_of(const std::string& file, const std::string& text,
                                 std::size_t offset);

// A path written in the config, made absolute relative to the file that wrote it.
HEBBSIM_API std::string resolve_path(const Node& node);

// "did you mean ..." helper: the closest candidate within a small edit distance, or "".
HEBBSIM_API std::string closest_match(const std::string& word,
                                      const std::vector<std::string>& candidates);

}  // namespace hebbsim
