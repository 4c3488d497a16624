// A 3Dconnexion SpaceNavigator (the paper's device) through spacenavd and libspnav: pushing
// the cap moves the palm, twisting it asks for a rotation, the left button is the
// share-control button. libspnav's axes (x right, y up, z towards the user) map to the
// robot's: forward = away from the user.
#include <algorithm>

#include "backend.hpp"

// After Eigen: spnav.h pulls in Xlib, whose macros (Success, None, ...) Eigen cannot bear.
#include <spnav.h>

namespace hebbsim::devices {
namespace {

constexpr double kFullScale = 350;  // the motion value at full deflection

class SpaceNavigator : public Backend {
 public:
  ~SpaceNavigator() override { spnav_close(); }

  DeviceInput read(const AttemptInfo&) override {
    spnav_event e;
    while (spnav_poll_event(&e)) {
      if (e.type == SPNAV_EVENT_MOTION) {
        motion_[0] = e.motion.x, motion_[1] = e.motion.y, motion_[2] = e.motion.z;
        motion_[3] = e.motion.rx, motion_[4] = e.motion.ry, motion_[5] = e.motion.rz;
      } else if (e.type == SPNAV_EVENT_BUTTON && e.button.bnum == 0) {
        share_ = e.button.press != 0;
      }
    }
    auto at = [&](int i) { return std::clamp(motion_[i] / kFullScale, -1.0, 1.0); };
    DeviceInput in;
    in.linear = {at(2), at(0), at(1)};  // towards the user = backward (+x), right, up
    in.angular = {at(5), at(3), at(4)};
    if (share_) in.buttons |= DeviceInput::kShareControl;
    return in;
  }

 private:
  double motion_[6] = {0, 0, 0, 0, 0, 0};
  bool share_ = false;
};

}  // namespace

std::unique_ptr<Backend> make_spacenav(const Params& params) {
  if (spnav_open() == -1)
    params.fail("device",
                "no SpaceNavigator: libspnav cannot reach spacenavd (is the device plugged in and "
                "spacenavd running? `apt-get install spacenavd`)");
  return std::make_unique<SpaceNavigator>();
}

}  // namespace hebbsim::devices
