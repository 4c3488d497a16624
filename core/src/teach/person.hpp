// What `hebbsim teach` changes in an experiment to put a person in the loop: the teacher
// becomes the manual one (plugins/teachers/manual: the person steers the palm) or, with
// `teacher` joint_drag, the person turns the joints; it reads the device plugin; the arbiter
// gains the share-control button (before `stop`, so that a stopped robot can be taken back).
#pragma once

#include <string>

#include "experiment.hpp"

namespace hebbsim {

// `written` is `config` as loaded (its plugins' kinds); `device` keyboard, gamepad,
// spacenav or trace (then `trace` is the file); `teacher` manual or joint_drag.
void put_a_person_in(Node& config, const ExperimentSpec& written, const std::string& device,
                     const std::string& trace, const std::string& teacher = "manual");

}  // namespace hebbsim
