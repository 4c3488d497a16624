// The signal names the protocol and the bundled plugins agree on. Plugins take their
// signal names as parameters with these as defaults; the host reads only the control
// state (actor, stopped) and the shared task signals.
#pragma once

namespace hebbsim::signals {

inline constexpr const char* kTeacherCommand = "teacher.command";  // deg/s, 6 joints
inline constexpr const char* kNetworkCommand = "network.command";  // deg/s, 6 joints
inline constexpr const char* kNetworkStop = "network.stop";        // 1 when it wants to stop
inline constexpr const char* kNetworkRmse = "network.rmse";        // RMSE vs teacher, deg/s
inline constexpr const char* kArmCommand = "arm.command";          // what the actuators execute

// Published by the arbiter, read by networks (learn while the teacher acts), tasks (a
// stopped robot) and the host (attempts.csv, trajectories.csv, videos).
inline constexpr const char* kActor = "control.actor";      // 0 the teacher acts, 1 the robot
inline constexpr const char* kStopped = "control.stopped";  // 1 once the robot was told to stop
inline constexpr double kTeacher = 0, kRobot = 1;
// A person's request to the arbiter (hebbsim teach): 1 while the hand-over button is held;
// each press hands control to the robot, the next takes it back. Published by the device
// plugin; an arbiter that honours it reads it (takeover's share_control rule, by default).
inline constexpr const char* kRequest = "control.request";

// A person's input device (hebbsim/device.hpp), published by the device plugin.
inline constexpr const char* kDevice = "device";

// Shared task signals: every task publishes its own (e.g. pushing.goal) and declares it
// shared (Context::shares); the protocol publishes the active task's under this name.
inline constexpr const char* kHypotheses = "task.hypotheses";  // 0/1 per target
inline constexpr const char* kGoal = "task.goal";              // hebbsim/goal.hpp

}  // namespace hebbsim::signals
