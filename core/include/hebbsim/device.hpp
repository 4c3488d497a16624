// A person's input device as plugins see it: the bus signal `device` (signals::kDevice) that
// the device plugin publishes at every step — the velocity the person asks of the palm
// (root frame: x backward, y to the robot's right, z up; m/s and rad/s) and the buttons
// held. A teacher reads it (plugins/teachers/manual), its share-control button is the
// person's control.request to the arbiter, and a trace of it replays a teaching run exactly.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <hebbsim/bus.hpp>
#include <hebbsim/export.hpp>
#include <vector>

namespace hebbsim {

struct DeviceInput {
  // The buttons every device maps its own to.
  enum Button : std::uint32_t {
    kShareControl = 1u << 0,  // hands control to the robot, and back
  };

  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   // m/s
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  // rad/s
  std::uint32_t buttons = 0;                          // bit i: button i held

  bool held(Button b) const { return (buttons & b) != 0; }

  // The signal's channels: vx, vy, vz, wx, wy, wz, buttons (the bits as a number).
  HEBBSIM_API static std::vector<Channel> channels();
  HEBBSIM_API std::vector<double> values() const;
  // Throws std::invalid_argument for a signal of another layout.
  HEBBSIM_API static DeviceInput from(const Signal& signal);
};

}  // namespace hebbsim
