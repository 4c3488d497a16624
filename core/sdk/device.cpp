#include <hebbsim/device.hpp>
#include <stdexcept>

namespace hebbsim {

std::vector<Channel> DeviceInput::channels() {
  std::vector<Channel> c;
  for (const char* axis : {"vx", "vy", "vz"}) c.push_back({axis, -0.1, 0.1, 0, "m/s"});
  for (const char* axis : {"wx", "wy", "wz"}) c.push_back({axis, -1, 1, 0, "rad/s"});
  c.push_back({"buttons", 0, 255, 0, ""});
  return c;
}

std::vector<double> DeviceInput::values() const {
  return {linear.x(),
          linear.y(),
          linear.z(),
          angular.x(),
          angular.y(),
          angular.z(),
          static_cast<double>(buttons)};
}

DeviceInput DeviceInput::from(const Signal& signal) {
  if (signal.values.size() != 7)
    throw std::invalid_argument("a device signal has 7 channels (vx vy vz wx wy wz buttons), not " +
                                std::to_string(signal.values.size()));
  const std::vector<double>& v = signal.values;
  DeviceInput in;
  in.linear = {v[0], v[1], v[2]};
  in.angular = {v[3], v[4], v[5]};
  in.buttons = static_cast<std::uint32_t>(v[6]);
  return in;
}

}  // namespace hebbsim
