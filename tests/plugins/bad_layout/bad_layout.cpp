// A library of the right API version and contract whose SDK saw ArmSolver one field larger
// (a plugin built against older headers holding one by value): refused naming the type and
// the plugin it holds, before anything of it is constructed.
#include <hebbsim/layouts.hpp>
#include <hebbsim/plugin.hpp>

namespace {
const hebbsim::PluginInfo kPlugins[] = {{static_cast<int>(hebbsim::Kind::Teacher), "stale_teacher",
                                         "built against older headers", nullptr, nullptr, nullptr}};
const hebbsim::TypeLayout kLayouts[] = {
    {"Bus", sizeof(hebbsim::Bus), alignof(hebbsim::Bus)},
    {"ArmSolver", sizeof(hebbsim::ArmSolver) + 8, alignof(hebbsim::ArmSolver)}};
}  // namespace

extern "C" __attribute__((visibility("default"))) const hebbsim::LibraryInfo*
hebbsim_plugin_library() {
  static const hebbsim::LibraryInfo info{hebbsim::kApiVersion,
                                         hebbsim::kContract,
                                         HEBBSIM_COMPILER " / " HEBBSIM_STDLIB,
                                         1,
                                         kPlugins,
                                         2,
                                         kLayouts};
  return &info;
}
