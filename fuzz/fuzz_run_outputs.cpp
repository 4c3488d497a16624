// What sweep and report read of a finished run: status.json, summary.json, attempts.csv.
#include <hebbsim/config.hpp>

#include "fuzz_common.hpp"
#include "run_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto p = hebbsim::fuzz::parts(data, size, 3);
  hebbsim::fuzz::put("status.json", p[0]);
  hebbsim::fuzz::put("summary.json", p[1]);
  hebbsim::fuzz::put("attempts.csv", p[2]);
  try {
    hebbsim::checked_phase_counts(hebbsim::fuzz::scratch());
  } catch (const std::runtime_error&) {
  }
  return 0;
}
