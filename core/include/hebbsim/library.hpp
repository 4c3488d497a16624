// Shared libraries loaded through one door: plugin libraries, the runtime's modules and a
// plugin's own backends. The file is opened as every input is (files.hpp: a regular file
// after links, at most kMaxLibraryBytes), its ELF structure is checked against its size — a
// cut or damaged library is refused with the reason, never handed to the dynamic loader,
// which dies of SIGBUS or SIGSEGV on one — then loaded once in a child process (damage no
// check sees, a constructor that crashes, take only the child down; one child for every
// library opened together), and at last here with
// RTLD_NOW: a missing symbol is an error now, not a crash at its first call.
#pragma once

#include <cstdint>
#include <functional>
#include <hebbsim/config.hpp>
#include <hebbsim/export.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hebbsim {

inline constexpr std::uint64_t kMaxLibraryBytes = std::uint64_t(1) << 30;

class HEBBSIM_API Library {
 public:
  // Throws ConfigError naming the file and why it cannot be loaded. `trial`, when given, runs
  // in the child process too, on the library loaded there: what a caller will run of the
  // library's code at once (a plugin library's handshake), so that a crash there is a refusal.
  using Trial = std::function<void(const Library&)>;
  static std::shared_ptr<Library> open(const std::string& path, const Trial& trial = {});
  // Several libraries as open() loads each, all tried in one child process (a child per
  // library costs a fork each: 0.65 s per hebbsim start under ASan for the 18 plugins). In
  // the order of `paths`: the library, or why it was refused (the ConfigError open throws).
  struct Opened {
    std::shared_ptr<Library> library;
    std::optional<ConfigError> refused;
  };
  static std::vector<Opened> open_all(const std::vector<std::string>& paths,
                                      const Trial& trial = {});
  // Never unloads it (dlclose): what a library made may outlive the handle (a plugin's
  // objects, what its dependencies keep for the process: Mesa, SDL2, libhdf5), and a leak
  // checker at exit names in its reports only libraries still loaded (scripts/lsan.supp).
  ~Library();
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;

  void* symbol(const char* name) const;  // nullptr when it has none
  const std::string& path() const { return path_; }
  // The trial's view of the library in the child process (never unloaded there).
  static Library in_child(std::string path, void* handle) {
    return Library(std::move(path), handle);
  }

 private:
  Library(std::string path, void* handle) : path_(std::move(path)), handle_(handle) {}
  std::string path_;
  void* handle_;
};

}  // namespace hebbsim
