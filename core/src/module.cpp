#include "module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <hebbsim/config.hpp>
#include <hebbsim/library.hpp>
#include <map>
#include <memory>
#include <stdexcept>

namespace hebbsim {

void* module_symbol(const std::string& library, const char* symbol) {
  // Never unloaded: objects from them outlive calls.
  static std::map<std::string, std::shared_ptr<Library>> loaded;
  std::shared_ptr<Library>& module = loaded[library];
  if (!module) {
    Dl_info self{};
    dladdr(reinterpret_cast<void*>(&module_symbol), &self);
    const std::filesystem::path here = std::filesystem::path(self.dli_fname).parent_path();
    try {
      module = Library::open((here / library).string());
    } catch (const ConfigError& e) {
      throw std::runtime_error(e.what());
    }
  }
  void* address = module->symbol(symbol);
  if (!address) throw std::runtime_error("no " + std::string(symbol) + " in " + library);
  return address;
}

}  // namespace hebbsim
