// The device trace parser (plugins/sensors/device/trace_format.hpp): what `device: trace`
// and `hebbsim teach --trace FILE` read; and the teach session above its rows
// (core/src/teach/session_trace.hpp), what `hebbsim replay TRACE` reads.
#include <hebbsim/config.hpp>

#include "teach/session_trace.hpp"
#include "trace_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)hebbsim::devices::parse_trace(text, "device_trace.csv");
  } catch (const hebbsim::ConfigError&) {
  }
  try {
    (void)hebbsim::read_session(text, "device_trace.csv");
  } catch (const hebbsim::ConfigError&) {
  }
  return 0;
}
