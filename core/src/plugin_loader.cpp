#include "plugin_loader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <hebbsim/config.hpp>
#include <hebbsim/layouts.hpp>
#include <hebbsim/library.hpp>
#include <map>
#include <sstream>

#include "text.hpp"

namespace fs = std::filesystem;

namespace hebbsim {

namespace {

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

std::string hex(std::uint64_t v) {
  std::ostringstream s;
  s << std::hex << v;
  return s.str();
}

// The plugins that come with this hebbsim: the build tree's when this runtime is the build
// tree's, else the installed ones beside it (wherever the prefix was moved to).
std::string own_plugin_dir() {
  boost::dll::fs::error_code ec;
  const auto here = boost::dll::this_line_location(ec);
  if (ec) return HEBBSIM_BUILD_PLUGIN_DIR;
  std::error_code fec;
  const fs::path dir = fs::weakly_canonical(here.parent_path().string(), fec);
  if (dir == fs::weakly_canonical(HEBBSIM_BUILD_LIB_DIR, fec)) return HEBBSIM_BUILD_PLUGIN_DIR;
  return (dir / HEBBSIM_INSTALL_PLUGIN_SUBDIR).string();
}

}  // namespace

std::shared_ptr<Plugin> PluginType::create() const {
  if (made_by_host) return made_by_host();
  Plugin* raw = nullptr;
  try {
    raw = info->create();
  } catch (const std::exception& e) {
    throw PluginError("plugin '" + name + "' (" + path + ") failed to create: " + e.what());
  } catch (...) {
    throw PluginError("plugin '" + name + "' (" + path +
                      ") failed to create (a non-standard exception)");
  }
  if (!raw) throw PluginError("plugin '" + name + "' (" + path + ") created no object");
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
  add(own_plugin_dir());
}

bool PluginLoader::is_library_file(const std::string& path) {
  const std::string f = fs::path(path).filename().string();
  return f.size() > std::string(kPrefix).size() + 3 && f.rfind(kPrefix, 0) == 0 &&
         f.compare(f.size() - 3, 3, kSuffix) == 0;
}

namespace {

// " (holding plugins a, b)" for a refusal, or "" when the library names none readable.
std::string held_plugins(const LibraryInfo& info) {
  if (info.count < 1 || info.count > 1000 || !info.plugins) return "";
  std::string names;
  for (int i = 0; i < info.count; ++i)
    if (const char* n = info.plugins[i].name; n && *n)
      names += (names.empty() ? "" : ", ") + printable(std::string(n).substr(0, 80));
  return names.empty() ? "" : " (holding plugins " + names + ")";
}

// The SDK types (hebbsim/layouts.hpp) whose size or alignment the library saw otherwise:
// "ArmSolver 320/8 (here 312/8); ...", or "". A type the library does not know it cannot hold.
std::string layouts_changed(const LibraryInfo& info) {
  if (info.layout_count < 0 || info.layout_count > 10000 ||
      (info.layout_count > 0 && !info.layouts))
    return "its table of layouts is damaged";
  std::string changed;
  for (const TypeLayout& ours : kSdkLayouts)
    for (int i = 0; i < info.layout_count; ++i) {
      const TypeLayout& theirs = info.layouts[i];
      if (!theirs.name || std::strcmp(theirs.name, ours.name) != 0) continue;
      if (theirs.size != ours.size || theirs.align != ours.align)
        changed += fmt::format("{}{} {}/{} (here {}/{})", changed.empty() ? "" : "; ", ours.name,
                               theirs.size, theirs.align, ours.size, ours.align);
    }
  return changed;
}

// The handshake with a loaded library: its plugins, checked. Throws PluginError.
std::vector<PluginType> handshake(const Library& lib, const std::string& path) {
  const std::string who = "plugin library '" + path + "'";
  using Entry = const LibraryInfo* (*)();
  const auto entry = reinterpret_cast<Entry>(lib.symbol(kEntrySymbol));
  if (!entry)
    throw PluginError(who + " has no entry symbol '" + kEntrySymbol +
                      "': it is not a hebbsim plugin library (register a plugin with "
                      "HEBBSIM_PLUGIN and link hebbsim::plugin)");
  const LibraryInfo* info = entry();
  if (!info) throw PluginError(who + ": its entry point returned nothing");
  // The API version and contract come first in every version of LibraryInfo.
  if (info->api_version != kApiVersion)
    throw PluginError(who + " was built for hebbsim plugin API " +
                      std::to_string(info->api_version) + ", but this hebbsim speaks API " +
                      std::to_string(kApiVersion) + ": rebuild the plugin");
  // From here on the library's LibraryInfo is laid out as ours: what it holds can be named.
  const std::string holding = held_plugins(*info);
  if (info->contract != kContract)
    throw PluginError(who + holding + " was built against other hebbsim headers (contract " +
                      hex(info->contract) + ", this hebbsim " + hex(kContract) +
                      "): its virtual functions or structs may differ; rebuild it");
  const std::string ours = HEBBSIM_COMPILER " / " HEBBSIM_STDLIB;
  if (!info->compiler || stdlib_of(info->compiler) != stdlib_of(ours))
    throw PluginError(who + holding + " was built with '" +
                      (info->compiler ? info->compiler : "?") + "', this hebbsim with '" + ours +
                      "': the C++ standard libraries are not compatible");
  if (const std::string changed = layouts_changed(*info); !changed.empty())
    throw PluginError(who + holding +
                      " was built against SDK types laid out otherwise (size/alignment): " +
                      changed + "; rebuild it");
  if (info->count < 1 || !info->plugins) throw PluginError(who + " registers no plugin");

  std::vector<PluginType> out;
  for (int i = 0; i < info->count; ++i) {
    const PluginInfo& p = info->plugins[i];
    const std::string which = who + ", plugin #" + std::to_string(i + 1);
    if (!p.name || !*p.name) throw PluginError(which + " has no name");
    if (!p.create || !p.destroy || !p.parameters)
      throw PluginError(which + " ('" + p.name + "') lacks create, destroy or parameters");
    if (p.kind < 0 || p.kind >= kKinds)
      throw PluginError(which + " ('" + p.name + "') declares an unknown kind " +
                        std::to_string(p.kind));
    PluginType t;
    t.name = p.name;
    t.kind = static_cast<Kind>(p.kind);
    t.description = p.description ? p.description : "";
    t.path = path;
    t.compiler = info->compiler;
    t.api_version = info->api_version;
    try {
      t.parameters = p.parameters();
    } catch (...) {
      throw PluginError(which + " ('" + p.name + "') failed to list its parameters");
    }
    t.info = &p;
    out.push_back(std::move(t));
  }
  return out;
}

// The handshake runs the library's code: tried in the child process first (library.hpp).
void handshake_in_child(const Library& trial) { handshake(trial, trial.path()); }

// A library as Library::open_all gave it: its plugins, or PluginError naming the file.
std::vector<PluginType> plugins_of(const Library::Opened& opened, const std::string& path) {
  if (opened.refused)
    throw PluginError("plugin library '" + path + "' " + opened.refused->message());
  std::vector<PluginType> types = handshake(*opened.library, path);
  for (PluginType& t : types) t.library = opened.library;
  return types;
}

}  // namespace

std::vector<PluginType> PluginLoader::open(const std::string& path) const {
  return plugins_of(Library::open_all({path}, handshake_in_child).front(), path);
}

const PluginLoader::Scan& PluginLoader::scan() const {
  if (scan_) return *scan_;
  scan_ = std::make_unique<Scan>();
  Scan& out = *scan_;
  std::map<std::string, std::string> first;  // plugin name -> library that has it
  for (const auto& dir : search_path_) {
    out.names_by_dir.emplace_back();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (is_library_file(e.path().string())) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    const std::vector<Library::Opened> opened = Library::open_all(files, handshake_in_child);
    for (size_t i = 0; i < files.size(); ++i) {
      std::vector<PluginType> types;
      try {
        types = plugins_of(opened[i], files[i]);
      } catch (const PluginError& e) {
        out.refused.push_back(e.what());
        continue;
      }
      for (PluginType& t : types) {
        out.names_by_dir.back().push_back(t.name);
        if (auto it = first.find(t.name); it != first.end()) {
          out.shadowed.push_back("plugin '" + t.name + "' of " + t.path + " is shadowed by " +
                                 it->second + ", earlier on the search path");
          continue;
        }
        first[t.name] = t.path;
        out.found.push_back(std::move(t));
      }
    }
    std::sort(out.names_by_dir.back().begin(), out.names_by_dir.back().end());
  }
  return out;
}

PluginType PluginLoader::find(const std::string& name) const {
  const Scan& s = scan();
  for (const PluginType& t : s.found)
    if (t.name == name) return t;
  std::ostringstream searched;
  std::vector<std::string> names_seen;
  for (size_t i = 0; i < search_path_.size(); ++i) {
    const std::string& dir = search_path_[i];
    const std::vector<std::string>& here = s.names_by_dir[i];
    std::error_code ec;
    searched << "\n  " << dir << ": ";
    if (!fs::is_directory(dir, ec)) {
      searched << "(no such directory)";
    } else if (here.empty()) {
      searched << "(no plugins)";
    } else {
      for (size_t k = 0; k < here.size(); ++k) searched << (k ? ", " : "") << here[k];
    }
    names_seen.insert(names_seen.end(), here.begin(), here.end());
  }
  std::string msg = "no plugin '" + name + "'";
  std::string near = closest_match(name, names_seen);
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  msg += "\nsearched:" + searched.str();
  for (const std::string& r : s.refused) msg += "\nrefused: " + r;
  throw PluginError(msg);
}

}  // namespace hebbsim
