// The entry point of a plugin library (hebbsim::plugin, a static library every plugin
// links): the list of what HEBBSIM_PLUGIN registered in this library, and the contract the
// library was compiled against, and the layout of the SDK types it holds by value.
#include <hebbsim/layouts.hpp>
#include <hebbsim/plugin.hpp>
#include <vector>

namespace hebbsim::detail {
namespace {

struct Registry {
  std::vector<PluginInfo> plugins;
  LibraryInfo info{0, 0, "", 0, nullptr, kSdkLayoutCount, kSdkLayouts};
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

bool add_plugin(const PluginInfo& plugin, int api_version, std::uint64_t contract,
                const char* compiler) {
  Registry& r = registry();
  // Files of one library compiled against different headers: report the first one's
  // contract unless they disagree, then report none (the loader refuses it).
  if (r.plugins.empty()) {
    r.info.api_version = api_version;
    r.info.contract = contract;
    r.info.compiler = compiler;
  } else if (r.info.contract != contract) {
    r.info.contract = 0;
  }
  r.plugins.push_back(plugin);
  r.info.count = static_cast<int>(r.plugins.size());
  r.info.plugins = r.plugins.data();
  return true;
}

}  // namespace hebbsim::detail

extern "C" __attribute__((visibility("default"))) const hebbsim::LibraryInfo*
hebbsim_plugin_library() {
  return &hebbsim::detail::registry().info;
}
