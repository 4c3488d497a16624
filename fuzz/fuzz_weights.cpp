// Weights files: a .npy and its sidecar, checked against a fixed network's sidecar.
#include <hebbsim/config.hpp>
#include <hebbsim/npy.hpp>

#include "fuzz_common.hpp"
#include "sidecar.hpp"

namespace {
const char* kOurs = R"({"format": "hebbsim.network_weights/1", "dtype": "float32", "shape": [2, 1],
  "layout": "W", "delays_s": [0], "rate_hz": 20, "codes": [], "rows": [{"kind": "sensor"}, 1],
  "columns": [{"joint": "j"}]})";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto p = hebbsim::fuzz::parts(data, size, 2);
  try {
    hebbsim::parse_npy(p[0], "weights.npy");
  } catch (const std::runtime_error&) {
  }
  try {
    hebbsim::networks::check_sidecar("weights.json", p[1], kOurs);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
