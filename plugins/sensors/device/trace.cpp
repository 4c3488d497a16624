// A recorded input trace (device_trace.csv of an earlier run, trace_format.hpp) played back:
// the input of attempt N at time t is the one recorded there, so a person's teaching run
// reproduces bit for bit. Where the trace has nothing (a longer attempt), the input is still.
#include <cmath>
#include <hebbsim/files.hpp>
#include <map>

#include "backend.hpp"
#include "trace_format.hpp"

namespace hebbsim::devices {
namespace {

constexpr std::size_t kMaxTraceBytes = std::size_t(256) << 20;

class Trace : public Backend {
 public:
  explicit Trace(std::map<TraceKey, DeviceInput> inputs) : inputs_(std::move(inputs)) {}
  DeviceInput read(const AttemptInfo& a) override {
    auto it = inputs_.find({a.number, std::llround(a.time_s * 1e6)});
    return it == inputs_.end() ? DeviceInput{} : it->second;
  }
  bool scaled() const override { return false; }

 private:
  std::map<TraceKey, DeviceInput> inputs_;
};

}  // namespace

std::unique_ptr<Backend> make_trace(const Params& params) {
  const std::string path = params.get_path("trace");
  if (path.empty()) params.fail("trace", "device trace needs the trace file (device_trace.csv)");
  return std::make_unique<Trace>(parse_trace(read_file(path, kMaxTraceBytes), path));
}

}  // namespace hebbsim::devices
