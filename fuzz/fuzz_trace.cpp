// The device trace parser (plugins/sensors/device/trace_format.hpp): what `device: trace`
// and `hebbsim teach --trace FILE` read.
#include <hebbsim/config.hpp>

#include "trace_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)hebbsim::devices::parse_trace(std::string(reinterpret_cast<const char*>(data), size),
                                        "device_trace.csv");
  } catch (const hebbsim::ConfigError&) {
  }
  return 0;
}
