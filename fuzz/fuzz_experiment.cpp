// The experiment loader: a file, a base it may extend (base.yaml), and one --set.
#include <hebbsim/config.hpp>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto p = hebbsim::fuzz::parts(data, size, 3);
  hebbsim::fuzz::put("base.yaml", p[1]);
  const std::string main = hebbsim::fuzz::put("main.yaml", p[0]);
  try {
    const hebbsim::Node n = hebbsim::load_experiment(main, {p[2]});
    n.to_yaml();
  } catch (const hebbsim::ConfigError&) {
  }
  return 0;
}
