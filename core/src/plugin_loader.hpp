// Finds plugin libraries, checks their ABI handshake, and creates plugin objects that
// keep their library loaded for as long as they live.
#pragma once

#include <hebbsim/plugin.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace boost::dll {
class shared_library;
}

namespace hebbsim {

// A library that could not be used; what() names the file and why.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A loaded library that passed the handshake.
struct PluginLibrary {
  std::string path;
  std::string name;
  Kind kind = Kind::Sensor;
  std::string description;
  std::string compiler;
  int api_version = 0;
  std::vector<ParamSpec> parameters;

  std::shared_ptr<Plugin> create() const;  // the object holds the library open

  std::shared_ptr<boost::dll::shared_library> library;
  const PluginInfo* info = nullptr;
};

class PluginLoader {
 public:
  // The search path, in order: `cli` (--plugin-path), then $HEBBSIM_PLUGIN_PATH, then the
  // experiment's plugin_paths, then the build and install directories.
  PluginLoader(const std::vector<std::string>& cli, const std::vector<std::string>& experiment);

  const std::vector<std::string>& search_path() const { return search_path_; }

  // The file name a plugin NAME is looked for under: libhebbsim_NAME.so.
  static std::string file_name(const std::string& name);

  // Load and check one library. Throws PluginError naming the file.
  PluginLibrary open(const std::string& path) const;
  // The first libhebbsim_NAME.so on the search path. Throws PluginError listing every
  // directory searched and what was found there (with "did you mean ...").
  PluginLibrary find(const std::string& name) const;

  struct Scan {
    std::vector<PluginLibrary> found;
    std::vector<std::string> refused;  // one message per library that failed the checks
  };
  // Every plugin library on the search path (the first of each name wins).
  Scan scan() const;

 private:
  std::vector<std::string> search_path_;
};

}  // namespace hebbsim
