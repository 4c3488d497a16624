// Opens device_input.so beside this plugin on first use (see CMakeLists.txt), through the
// SDK's one door for libraries.
#include <dlfcn.h>

#include <filesystem>
#include <hebbsim/library.hpp>

#include "backend.hpp"

namespace hebbsim::devices {
namespace {

using Open = Backend* (*)(const std::string&, const Params&);

Open input_library(const Params& params) {
  static std::shared_ptr<Library> library;  // stays loaded: its backends live in it
  if (!library) {
    Dl_info self{};
    dladdr(reinterpret_cast<void*>(&input_library), &self);
    const std::string path =
        (std::filesystem::path(self.dli_fname).parent_path() / "device_input.so").string();
    try {
      library = Library::open(path);
    } catch (const ConfigError& e) {
      params.fail("device", e.message() + " (" + path + ")");
    }
  }
  const auto open = reinterpret_cast<Open>(library->symbol("hebbsim_open_input"));
  if (!open) params.fail("device", "no hebbsim_open_input in " + library->path());
  return open;
}

}  // namespace

std::unique_ptr<Backend> open_input(const std::string& kind, const Params& params) {
  return std::unique_ptr<Backend>(input_library(params)(kind, params));
}

}  // namespace hebbsim::devices
