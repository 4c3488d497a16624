// What `hebbsim teach` changes in an experiment to put a person in the loop: the teacher
// becomes the manual one (plugins/teachers/manual) on the device plugin, and the arbiter
// gains the share-control button (before `stop`, so that a stopped robot can be taken back).
#pragma once

#include <string>

#include "experiment.hpp"

namespace hebbsim {

// `written` is `config` as loaded (its plugins' kinds); `device` keyboard, gamepad,
// spacenav or trace (then `trace` is the file).
void put_a_person_in(Node& config, const ExperimentSpec& written, const std::string& device,
                     const std::string& trace);

}  // namespace hebbsim
