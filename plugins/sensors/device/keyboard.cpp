// The keyboard of the teach window (SDL2): the arrows (or W A S D) move the palm forward,
// back, to the robot's left and right; Page Up / Page Down (or R / F) up and down; the
// space bar is the share-control button. Directions are the robot's own, as in its eye view.
// I / K, J / L and U / O are the three rotation axes (wx, wy, wz): with the joint teacher
// (`hebbsim teach --joints`) the six pairs of keys turn the six arm joints.
#include <SDL.h>

#include "backend.hpp"

namespace hebbsim::devices {
namespace {

// A tap of the space bar shorter than a control period would fall between two readings of
// the key state: presses are latched from SDL's event queue as they arrive.
int latch_presses(void* pressed, SDL_Event* e) {
  if (e->type == SDL_KEYDOWN && !e->key.repeat && e->key.keysym.scancode == SDL_SCANCODE_SPACE)
    *static_cast<bool*>(pressed) = true;
  return 0;
}

class Keyboard : public Backend {
 public:
  Keyboard() { SDL_AddEventWatch(latch_presses, &pressed_); }
  ~Keyboard() override { SDL_DelEventWatch(latch_presses, &pressed_); }

  DeviceInput read(const AttemptInfo&) override {
    const Uint8* key = SDL_GetKeyboardState(nullptr);
    auto held = [&](SDL_Scancode a, SDL_Scancode b) { return key[a] || key[b] ? 1.0 : 0.0; };
    DeviceInput in;
    in.linear.x() = held(SDL_SCANCODE_DOWN, SDL_SCANCODE_S) - held(SDL_SCANCODE_UP, SDL_SCANCODE_W);
    in.linear.y() =
        held(SDL_SCANCODE_RIGHT, SDL_SCANCODE_D) - held(SDL_SCANCODE_LEFT, SDL_SCANCODE_A);
    in.linear.z() =
        held(SDL_SCANCODE_PAGEUP, SDL_SCANCODE_R) - held(SDL_SCANCODE_PAGEDOWN, SDL_SCANCODE_F);
    in.angular.x() = held(SDL_SCANCODE_I, SDL_SCANCODE_I) - held(SDL_SCANCODE_K, SDL_SCANCODE_K);
    in.angular.y() = held(SDL_SCANCODE_J, SDL_SCANCODE_J) - held(SDL_SCANCODE_L, SDL_SCANCODE_L);
    in.angular.z() = held(SDL_SCANCODE_U, SDL_SCANCODE_U) - held(SDL_SCANCODE_O, SDL_SCANCODE_O);
    if (key[SDL_SCANCODE_SPACE] || pressed_) in.buttons |= DeviceInput::kShareControl;
    pressed_ = false;
    return in;
  }

 private:
  bool pressed_ = false;  // set by SDL's event watch, on this thread (events are pumped here)
};

}  // namespace

std::unique_ptr<Backend> make_keyboard(const Params& params) {
  if (!SDL_WasInit(SDL_INIT_VIDEO))
    params.fail("device",
                "the keyboard device reads the keys of the teach window, and there is none: "
                "run `hebbsim teach`, or use device gamepad, spacenav or trace");
  return std::make_unique<Keyboard>();
}

}  // namespace hebbsim::devices
