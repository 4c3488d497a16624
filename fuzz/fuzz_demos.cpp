// The dataset reader as `hebbsim replay` runs it (record/load_demos.cpp): the file through
// the door, libhdf5 in a child process with memory and time limits, what the child sends
// back decoded and checked value by value. A finding is this process (hebbsim) crashing,
// hanging, leaking or exhausting memory; a child libhdf5 kills is the reader's refusal.
#include <hebbsim/config.hpp>

#include "fuzz_common.hpp"
#include "record/demos.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path =
      hebbsim::fuzz::put("demos.h5", std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)hebbsim::open_demos(path);
  } catch (const hebbsim::ConfigError&) {
  }
  return 0;
}
