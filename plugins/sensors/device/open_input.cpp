// Opens device_input.so beside this plugin on first use (see CMakeLists.txt).
#include <dlfcn.h>

#include <filesystem>

#include "backend.hpp"

namespace hebbsim::devices {
namespace {

using Open = Backend* (*)(const std::string&, const Params&);

Open input_library(const Params& params) {
  static Open open = nullptr;  // the library stays loaded: its backends live in it
  if (open) return open;
  Dl_info self{};
  dladdr(reinterpret_cast<void*>(&input_library), &self);
  const std::filesystem::path path =
      std::filesystem::path(self.dli_fname).parent_path() / "device_input.so";
  void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library) params.fail("device", "cannot load " + path.string() + ": " + dlerror());
  open = reinterpret_cast<Open>(dlsym(library, "hebbsim_open_input"));
  if (!open) params.fail("device", "no hebbsim_open_input in " + path.string());
  return open;
}

}  // namespace

std::unique_ptr<Backend> open_input(const std::string& kind, const Params& params) {
  return std::unique_ptr<Backend>(input_library(params)(kind, params));
}

}  // namespace hebbsim::devices
