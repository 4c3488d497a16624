// A game controller (SDL2): the left stick moves the palm in the horizontal plane (up:
// forward, away from the robot), the right stick up and down; button A is the
// share-control button.
#include <SDL.h>

#include <algorithm>
#include <cmath>

#include "backend.hpp"

namespace hebbsim::devices {
namespace {

class Gamepad : public Backend {
 public:
  Gamepad(SDL_GameController* pad, double dead_zone) : pad_(pad), dead_zone_(dead_zone) {}
  ~Gamepad() override { SDL_GameControllerClose(pad_); }

  DeviceInput read(const AttemptInfo&) override {
    SDL_GameControllerUpdate();
    DeviceInput in;
    in.linear.x() = axis(SDL_CONTROLLER_AXIS_LEFTY);
    in.linear.y() = axis(SDL_CONTROLLER_AXIS_LEFTX);
    in.linear.z() = -axis(SDL_CONTROLLER_AXIS_RIGHTY);
    if (SDL_GameControllerGetButton(pad_, SDL_CONTROLLER_BUTTON_A))
      in.buttons |= DeviceInput::kShareControl;
    return in;
  }

 private:
  double axis(SDL_GameControllerAxis a) const {
    const double v = std::clamp(SDL_GameControllerGetAxis(pad_, a) / 32767.0, -1.0, 1.0);
    return std::abs(v) < dead_zone_ ? 0.0 : v;
  }
  SDL_GameController* pad_;
  double dead_zone_;
};

}  // namespace

std::unique_ptr<Backend> make_gamepad(const Params& params) {
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");  // signals are hebbsim's, not SDL's Quit
  if (SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) != 0)
    params.fail("device", std::string("SDL cannot open game controllers: ") + SDL_GetError());
  const int wanted = static_cast<int>(params.get_int("gamepad"));
  std::string seen;
  int index = 0;
  for (int i = 0; i < SDL_NumJoysticks(); ++i) {
    const char* name = SDL_JoystickNameForIndex(i);
    seen += std::string(seen.empty() ? "" : ", ") + (name ? name : "?") +
            (SDL_IsGameController(i) ? "" : " (not a game controller)");
    if (!SDL_IsGameController(i) || index++ != wanted) continue;
    if (SDL_GameController* pad = SDL_GameControllerOpen(i))
      return std::make_unique<Gamepad>(pad, params.get_double("dead_zone"));
    params.fail("device",
                std::string("cannot open game controller ") + name + ": " + SDL_GetError());
  }
  params.fail("gamepad", "no game controller #" + std::to_string(wanted) + ": SDL sees " +
                             (seen.empty() ? std::string("no joystick at all") : seen));
}

}  // namespace hebbsim::devices
