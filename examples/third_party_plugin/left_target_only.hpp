// An example task from outside the hebbsim tree that reuses the SDK's object pushing whole
// and judges differently: the cube in the 'left' target is a success whatever the attempt's
// target, in any other target a failure. The cube, the start square, the markers, the goal
// the teacher follows, parking and the time limit are hebbsim::tasks::PushingTask's.
#pragma once

#include <hebbsim/pushing_task.hpp>
#include <optional>
#include <string>

class LeftTargetOnly : public hebbsim::tasks::PushingTask {
 public:
  std::optional<Verdict> judge(const Eigen::Vector3d& /*cube*/, int area) const override {
    if (area < 0) return std::nullopt;  // in no target: not decided yet
    const std::string& name = targets().name(area);
    if (name == "left") return Verdict{true, "cube in the left target"};
    return Verdict{false, "cube in target " + name + ", not the left one"};
  }
};
