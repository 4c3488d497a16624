// A plugin that claims a future API version: the loader must refuse it by name.
#include <hebbsim/plugin.hpp>

namespace {
const hebbsim::PluginInfo* future_info() {
  static const hebbsim::PluginInfo info{
      hebbsim::kApiVersion + 41, "gcc 99", 1, 1, 0, "bad_abi", "", nullptr, nullptr, nullptr};
  return &info;
}
}  // namespace

BOOST_DLL_ALIAS(future_info, hebbsim_plugin_info)
