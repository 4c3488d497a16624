// task.goal: what a scripted teacher needs to know about the attempt, published by the
// active task (each task publishes its own and shares it as task.goal). Not meant for
// networks (neurons = 0 on every channel).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <hebbsim/bus.hpp>
#include <hebbsim/export.hpp>
#include <vector>

namespace hebbsim {

struct Goal {
  enum Action { kPush = 0, kPress = 1 };
  // Channel order of the signal.
  enum Index {
    kAction = 0,  // Action
    kObject,      // world object id: the cube to push, the sphere to press
    kObjectX,
    kObjectY,
    kObjectZ,     // its centre now (m)
    kObjectSize,  // cube edge or sphere diameter (m)
    kTargetX,
    kTargetY,
    kTargetZ,  // where the object's centre must go (push), or = object
    kTargetHalfX,
    kTargetHalfY,  // half extents of the success area (push), or 0
    kAvoidX,
    kAvoidY,
    kAvoidZ,  // the red button, or the nearest wrong target; NaN if none
    kCount
  };

  // The channels, every value NaN: "no goal".
  HEBBSIM_API static Signal signal();
  // Values with every entry NaN.
  static std::vector<double> none() { return std::vector<double>(kCount, std::nan("")); }
};

}  // namespace hebbsim
