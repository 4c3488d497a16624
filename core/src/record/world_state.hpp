// A run's state at one instant as one vector: a dataset's `states` (record/demos.hpp) and
// hebbsim.Env's get_state(). The attempt (its number over the run) and the time in it, then
// the world: every joint's angle (rad), every joint's rate (rad/s), every object's position
// (m) and orientation (quaternion w, x, y, z). The attempt and time say where a run must be
// taken to come back to it; the rest is what it must find there.
#pragma once

#include <hebbsim/plugin.hpp>
#include <string>
#include <vector>

namespace hebbsim {

std::vector<std::string> state_names(const World& world);
std::vector<double> run_state(const AttemptInfo& attempt, const World& world);

}  // namespace hebbsim
