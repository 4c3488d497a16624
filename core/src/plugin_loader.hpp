// Finds plugin libraries on the search path, checks their handshake, and creates plugin
// objects that keep their library loaded for as long as they live.
#pragma once

#include <functional>
#include <hebbsim/plugin.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace hebbsim {

class Library;

// A library or plugin that could not be used; what() names the file and why.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One plugin of a library that passed the handshake.
struct PluginType {
  std::string name;
  Kind kind = Kind::Sensor;
  std::string description;
  std::string path;  // the library file
  std::string compiler;
  int api_version = 0;
  std::vector<ParamSpec> parameters;

  std::shared_ptr<Plugin> create() const;  // the object holds the library open

  std::shared_ptr<Library> library;
  const PluginInfo* info = nullptr;
  // A plugin the host makes itself instead of a library's (external_policy.hpp).
  std::function<std::shared_ptr<Plugin>()> made_by_host;
};

class PluginLoader {
 public:
  // The search path, in order: `cli` (--plugin-path), then $HEBBSIM_PLUGIN_PATH, then the
  // experiment's plugin_paths, then the plugins of this hebbsim (its build tree's when it
  // runs from one, else <libdir>/hebbsim/plugins beside libhebbsim).
  PluginLoader(const std::vector<std::string>& cli, const std::vector<std::string>& experiment);

  const std::vector<std::string>& search_path() const { return search_path_; }

  // Library files are libhebbsim_*.so; each may hold several plugins.
  static bool is_library_file(const std::string& path);

  // Load and check one library: its plugins. Throws PluginError naming the file.
  std::vector<PluginType> open(const std::string& path) const;
  // The first plugin NAME on the search path. Throws PluginError listing every directory
  // searched and the plugins found there (with "did you mean ...").
  PluginType find(const std::string& name) const;

  struct Scan {
    std::vector<PluginType> found;      // the first of each name, in search order
    std::vector<std::string> refused;   // one message per library that failed the checks
    std::vector<std::string> shadowed;  // a name found again further down the path
    std::vector<std::vector<std::string>> names_by_dir;  // search_path()[i]: plugins there
  };
  // Every plugin on the search path (scanned once, then remembered).
  const Scan& scan() const;

 private:
  std::vector<std::string> search_path_;
  mutable std::unique_ptr<Scan> scan_;
};

}  // namespace hebbsim
