// A recorded input trace (device_trace.csv of an earlier run) played back: the input of
// attempt N at time t is the one recorded there, so a person's teaching run reproduces bit
// for bit. Where the trace has nothing (a longer attempt), the input is still.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "backend.hpp"

namespace hebbsim::devices {
namespace {

class Trace : public Backend {
 public:
  using Key = std::pair<int, long long>;  // attempt, time in microseconds
  explicit Trace(std::map<Key, DeviceInput> inputs) : inputs_(std::move(inputs)) {}
  DeviceInput read(const AttemptInfo& a) override {
    auto it = inputs_.find({a.number, std::llround(a.time_s * 1e6)});
    return it == inputs_.end() ? DeviceInput{} : it->second;
  }
  bool scaled() const override { return false; }

 private:
  std::map<Key, DeviceInput> inputs_;
};

}  // namespace

std::unique_ptr<Backend> make_trace(const Params& params) {
  const std::string path = params.get_path("trace");
  if (path.empty()) params.fail("trace", "device trace needs the trace file (device_trace.csv)");
  std::ifstream in(path);
  if (!in) params.fail("trace", "cannot read " + path);
  std::string line;
  std::getline(in, line);
  if (line != "attempt,t,vx,vy,vz,wx,wy,wz,buttons")
    params.fail("trace", path + " is not a device trace (its first line is '" + line + "')");
  std::map<Trace::Key, DeviceInput> inputs;
  for (int row = 2; std::getline(in, line); ++row) {
    std::istringstream cells(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(cells, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() != 9)
      params.fail("trace", path + ":" + std::to_string(row) + ": expected 9 values");
    DeviceInput d;
    d.linear = {v[2], v[3], v[4]};
    d.angular = {v[5], v[6], v[7]};
    d.buttons = static_cast<std::uint32_t>(v[8]);
    inputs[{static_cast<int>(v[0]), std::llround(v[1] * 1e6)}] = d;
  }
  return std::make_unique<Trace>(std::move(inputs));
}

}  // namespace hebbsim::devices
