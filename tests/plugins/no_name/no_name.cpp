// A library whose plugin has no name: refused, not a crash.
#include <hebbsim/plugin.hpp>

namespace {
const hebbsim::PluginInfo kPlugins[] = {{1, nullptr, "nameless", nullptr, nullptr, nullptr}};
}

extern "C" __attribute__((visibility("default"))) const hebbsim::LibraryInfo*
hebbsim_plugin_library() {
  static const hebbsim::LibraryInfo info{hebbsim::kApiVersion,
                                         hebbsim::kContract,
                                         HEBBSIM_COMPILER " / " HEBBSIM_STDLIB,
                                         1,
                                         kPlugins,
                                         0,
                                         nullptr};
  return &info;
}
