// A library that claims a future API version: the loader must refuse it by name.
#include <hebbsim/plugin.hpp>

extern "C" __attribute__((visibility("default"))) const hebbsim::LibraryInfo*
hebbsim_plugin_library() {
  static const hebbsim::LibraryInfo info{hebbsim::kApiVersion + 41,
                                         hebbsim::kContract,
                                         "gcc 99 / libstdc++ cxx11-abi=1",
                                         0,
                                         nullptr,
                                         0,
                                         nullptr};
  return &info;
}
