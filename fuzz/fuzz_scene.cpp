// The scene loader: a scene file as `scene:` names it.
#include <hebbsim/config.hpp>

#include "fuzz_common.hpp"
#include "world/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path =
      hebbsim::fuzz::put("scene.yaml", std::string(reinterpret_cast<const char*>(data), size));
  try {
    hebbsim::scene::load(path);
  } catch (const hebbsim::ConfigError&) {
  }
  return 0;
}
