#include "module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <stdexcept>

namespace hebbsim {

void* module_symbol(const std::string& library, const char* symbol) {
  static std::map<std::string, void*> handles;  // never closed: objects from them outlive calls
  void*& handle = handles[library];
  if (!handle) {
    Dl_info self{};
    dladdr(reinterpret_cast<void*>(&module_symbol), &self);
    const std::filesystem::path here = std::filesystem::path(self.dli_fname).parent_path();
    handle = dlopen((here / library).c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle)
      throw std::runtime_error("cannot load " + (here / library).string() + ": " + dlerror());
  }
  void* address = dlsym(handle, symbol);
  if (!address) throw std::runtime_error("no " + std::string(symbol) + " in " + library);
  return address;
}

}  // namespace hebbsim
