// Where the device plugin's input comes from: one backend per kind of device.
#pragma once

#include <hebbsim/device.hpp>
#include <hebbsim/params.hpp>
#include <hebbsim/plugin.hpp>
#include <memory>
#include <string>

namespace hebbsim::devices {

class Backend {
 public:
  virtual ~Backend() = default;
  // The input now, full deflection = 1 on each axis (the plugin scales it), or, for a
  // trace, the recorded velocities themselves.
  virtual DeviceInput read(const AttemptInfo& attempt) = 0;
  virtual bool scaled() const { return true; }  // false: read() gives velocities already
};

// Each throws a ConfigError at `params.where(key)` when its device is not there, naming it
// and what was found. The first three live in device_input.so (SDL2, libspnav).
std::unique_ptr<Backend> make_keyboard(const Params& params);
std::unique_ptr<Backend> make_gamepad(const Params& params);
std::unique_ptr<Backend> make_spacenav(const Params& params);
std::unique_ptr<Backend> make_trace(const Params& params);

// keyboard, gamepad or spacenav, from device_input.so beside this plugin, which is loaded
// on first use (a ConfigError at `device` if it cannot be).
std::unique_ptr<Backend> open_input(const std::string& kind, const Params& params);

}  // namespace hebbsim::devices
