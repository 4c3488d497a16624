// The parent's side of the dataset reader alone (record/demo_stream.hpp, load_demos.cpp):
// what a child sends back, decoded and checked, as if the child had been corrupted. Runs in
// this process with coverage, thousands of times faster than fuzz_demos.
#include <hebbsim/config.hpp>

#include "record/demos.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)hebbsim::demos_from_stream("demos.h5",
                                     std::string(reinterpret_cast<const char*>(data), size),
                                     std::uint64_t(64) << 20);
  } catch (const hebbsim::ConfigError&) {
  }
  return 0;
}
