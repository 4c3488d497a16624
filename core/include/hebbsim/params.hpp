// Declared plugin parameters: each plugin lists its keys; the loader checks a config
// node against the list (unknown keys, wrong types, missing required keys are errors)
// before the plugin sees it.
#pragma once

#include <hebbsim/config.hpp>
#include <hebbsim/export.hpp>
#include <limits>
#include <string>
#include <vector>

namespace hebbsim {

// Path: a file or directory, relative to the YAML file that wrote it (config.resolved.yaml
// holds it absolute, so that it loads again from anywhere).
enum class ParamType { Bool, Int, Double, String, Doubles, Strings, Path, Any };
HEBBSIM_API const char* to_string(ParamType type);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  std::string default_yaml;  // YAML text of the default; empty means required
  std::string doc;
  // The numbers allowed (Int, Double, every item of Doubles), checked by the loader at the
  // value's FILE:LINE:COL; an open end excludes the bound itself. An Int without a range is
  // any 32-bit int, so that a plugin's int never truncates it.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;

  bool required() const { return default_yaml.empty(); }
  // Ranges, chained onto a spec: {"gain", ParamType::Double, "2", "..."}.above(0)
  ParamSpec in(double lo, double hi) const { return bounded(lo, false, hi, false); }  // [lo, hi]
  ParamSpec at_least(double lo) const { return bounded(lo, false, max, max_open); }
  ParamSpec above(double lo) const { return bounded(lo, true, max, max_open); }
  ParamSpec at_most(double hi) const { return bounded(min, min_open, hi, false); }
  ParamSpec below(double hi) const { return bounded(min, min_open, hi, true); }
  HEBBSIM_API std::string range_text() const;  // "> 0", "in [0, 1)", ... ("" without a range)

 private:
  ParamSpec bounded(double lo, bool lo_open, double hi, bool hi_open) const {
    ParamSpec s = *this;
    s.min = lo, s.min_open = lo_open, s.max = hi, s.max_open = hi_open;
    return s;
  }
};

// A plugin's validated parameters: every declared key has a value (given or default).
class HEBBSIM_API Params {
 public:
  Params() = default;
  // Checks `given` (a map or null) against `specs`; throws ConfigError at the offending key.
  Params(const std::vector<ParamSpec>& specs, const Node& given, const std::string& owner);

  bool get_bool(const std::string& name) const;
  long long get_int(const std::string& name) const;
  double get_double(const std::string& name) const;
  const std::string& get_string(const std::string& name) const;
  std::vector<double> get_doubles(const std::string& name) const;
  std::vector<std::string> get_strings(const std::string& name) const;
  // A Path parameter made absolute (relative to the file that wrote it); "" stays "".
  std::string get_path(const std::string& name) const;
  // Any value (nested maps, lists of maps): the plugin reads it itself, with locations.
  const Node& node(const std::string& name) const;
  bool given(const std::string& name) const;  // set in the config, not defaulted
  // Where a parameter was written; for a default, where the plugin's instance was.
  Location where(const std::string& name) const;

  // Throw a ConfigError located at parameter `name` (for range checks in plugins).
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;

 private:
  Node values_;
  std::vector<std::string> given_;
};

}  // namespace hebbsim
