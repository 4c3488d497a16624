// A plugin whose create() returns no object: an experiment using it is refused at load.
#include <hebbsim/plugin.hpp>

namespace {
const hebbsim::PluginInfo kPlugins[] = {
    {static_cast<int>(hebbsim::Kind::Task), "null_create", "creates nothing",
     []() -> hebbsim::Plugin* { return nullptr; }, [](hebbsim::Plugin*) {},
     []() { return std::vector<hebbsim::ParamSpec>{}; }}};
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
