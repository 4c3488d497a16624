#include "plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <boost/dll/import.hpp>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace hebbsim {

const char* to_string(Kind kind) {
  switch (kind) {
    case Kind::Actuator:
      return "actuator";
    case Kind::Sensor:
      return "sensor";
    case Kind::Task:
      return "task";
    case Kind::Teacher:
      return "teacher";
    case Kind::Network:
      return "network";
  }
  return "?";
}

namespace {

constexpr const char* kEntry = "hebbsim_plugin_info";
constexpr const char* kPrefix = "libhebbsim_";
constexpr const char* kSuffix = ".so";

std::vector<std::string> split_path_list(const char* list) {
  std::vector<std::string> out;
  if (!list) return out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ':'))
    if (!item.empty()) out.push_back(item);
  return out;
}

// The part of the compiler string that decides binary compatibility.
std::string stdlib_of(const std::string& compiler) {
  auto slash = compiler.find(" / ");
  return slash == std::string::npos ? compiler : compiler.substr(slash + 3);
}

std::string plugin_name_of(const fs::path& file) {
  std::string f = file.filename().string();
  if (f.rfind(kPrefix, 0) != 0 || f.size() <= std::string(kPrefix).size() + 3) return "";
  if (f.compare(f.size() - 3, 3, kSuffix) != 0) return "";
  return f.substr(std::string(kPrefix).size(), f.size() - std::string(kPrefix).size() - 3);
}

}  // namespace

std::shared_ptr<Plugin> PluginLibrary::create() const {
  Plugin* raw = info->create();
  auto lib = library;
  auto destroy = info->destroy;
  // The deleter owns a reference to the library: it is unloaded only after the last object.
  return std::shared_ptr<Plugin>(raw, [lib, destroy](Plugin* p) { destroy(p); });
}

PluginLoader::PluginLoader(const std::vector<std::string>& cli,
                           const std::vector<std::string>& experiment) {
  auto add = [this](const std::string& dir) {
    if (std::find(search_path_.begin(), search_path_.end(), dir) == search_path_.end())
      search_path_.push_back(dir);
  };
  for (const auto& d : cli) add(d);
  for (const auto& d : split_path_list(std::getenv("HEBBSIM_PLUGIN_PATH"))) add(d);
  for (const auto& d : experiment) add(d);
  add(HEBBSIM_BUILD_PLUGIN_DIR);
  // Installed plugins beside this libhebbsim, wherever the prefix was moved to.
  boost::dll::fs::error_code ec;
  auto here = boost::dll::this_line_location(ec);
  if (!ec) add((here.parent_path() / "hebbsim" / "plugins").string());
  add(HEBBSIM_INSTALL_PLUGIN_DIR);
}

std::string PluginLoader::file_name(const std::string& name) { return kPrefix + name + kSuffix; }

PluginLibrary PluginLoader::open(const std::string& path) const {
  const std::string who = "plugin library '" + path + "'";
  auto lib = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  lib->load(path, ec, boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local);
  if (ec) {
    // Boost reports only an error code; ask the dynamic loader itself for the reason.
    std::string why = ec.message();
    if (void* h = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL)) {
      dlclose(h);
    } else if (const char* e = dlerror()) {
      why = e;
    }
    throw PluginError(who + " cannot be loaded: " + why +
                      " (is it a shared library built for this machine?)");
  }
  if (!lib->has(kEntry))
    throw PluginError(who + " has no entry symbol '" + kEntry +
                      "': it is not a hebbsim plugin, or was built without HEBBSIM_PLUGIN(...)");
  auto entry = boost::dll::import_alias<const PluginInfo*()>(*lib, kEntry);
  const PluginInfo* info = entry();
  if (!info) throw PluginError(who + ": its entry symbol returned no plugin info");
  // The API version is the first field of every version of PluginInfo: check it first.
  if (info->api_version != kApiVersion)
    throw PluginError(who + " was built for hebbsim plugin API " +
                      std::to_string(info->api_version) + ", but this hebbsim speaks API " +
                      std::to_string(kApiVersion) + ": rebuild the plugin");
  if (info->plugin_size != sizeof(Plugin) || info->context_size != sizeof(Context))
    throw PluginError(who + " disagrees on the size of hebbsim::Plugin/Context (" +
                      std::to_string(info->plugin_size) + "/" + std::to_string(info->context_size) +
                      " vs " + std::to_string(sizeof(Plugin)) + "/" +
                      std::to_string(sizeof(Context)) +
                      "): built against other headers; rebuild it");
  const std::string ours = HEBBSIM_COMPILER " / " HEBBSIM_STDLIB;
  if (stdlib_of(info->compiler) != stdlib_of(ours))
    throw PluginError(who + " was built with '" + info->compiler + "', this hebbsim with '" + ours +
                      "': the C++ standard libraries are not compatible");
  if (info->kind < 0 || info->kind > static_cast<int>(Kind::Network))
    throw PluginError(who + " declares an unknown kind " + std::to_string(info->kind));

  PluginLibrary out;
  out.path = path;
  out.name = info->name;
  out.kind = static_cast<Kind>(info->kind);
  out.description = info->description;
  out.compiler = info->compiler;
  out.api_version = info->api_version;
  out.parameters = info->parameters();
  out.library = lib;
  out.info = info;
  return out;
}

PluginLibrary PluginLoader::find(const std::string& name) const {
  const std::string file = file_name(name);
  std::ostringstream searched;
  std::vector<std::string> names_seen;
  for (const auto& dir : search_path_) {
    fs::path candidate = fs::path(dir) / file;
    std::error_code ec;
    if (fs::exists(candidate, ec)) return open(candidate.string());
    std::vector<std::string> here;
    if (fs::is_directory(dir, ec)) {
      for (const auto& e : fs::directory_iterator(dir, ec)) {
        std::string n = plugin_name_of(e.path());
        if (!n.empty()) here.push_back(n);
      }
      std::sort(here.begin(), here.end());
    }
    searched << "\n  " << dir << ": ";
    if (!fs::is_directory(dir, ec)) {
      searched << "(no such directory)";
    } else if (here.empty()) {
      searched << "(no plugins)";
    } else {
      for (size_t i = 0; i < here.size(); ++i) searched << (i ? ", " : "") << here[i];
    }
    names_seen.insert(names_seen.end(), here.begin(), here.end());
  }
  std::string msg = "no plugin '" + name + "' (file " + file + ")";
  std::string near = closest_match(name, names_seen);
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  msg += "\nsearched:" + searched.str();
  throw PluginError(msg);
}

PluginLoader::Scan PluginLoader::scan() const {
  Scan out;
  std::set<std::string> seen;
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (!plugin_name_of(e.path()).empty()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::string n = plugin_name_of(f);
      if (seen.count(n)) continue;
      seen.insert(n);
      try {
        out.found.push_back(open(f.string()));
      } catch (const PluginError& e) {
        out.refused.push_back(e.what());
      }
    }
  }
  return out;
}

}  // namespace hebbsim
