// device_input.so's entry: the backends that need SDL2 or libspnav (see CMakeLists.txt).
#include "backend.hpp"

// The backend `kind` (keyboard, gamepad or spacenav); the caller owns it. The library is
// never unloaded, so the backend's code outlives it.
extern "C" __attribute__((visibility("default"))) hebbsim::devices::Backend* hebbsim_open_input(
    const std::string& kind, const hebbsim::Params& params) {
  using namespace hebbsim::devices;
  if (kind == "keyboard") return make_keyboard(params).release();
  if (kind == "gamepad") return make_gamepad(params).release();
  if (kind == "spacenav") return make_spacenav(params).release();
  params.fail("device", "'" + kind + "' is not a device of device_input.so");
}
