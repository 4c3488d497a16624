// What `hebbsim teach` changes in an experiment to put a person in the loop, as
// configs/teach.yaml says: the teacher becomes the one a person drives (steering the palm,
// or with --joints turning the joints) and an input device is added unless there is one.
// The arbiter is not changed: the person's hand-over button reaches it as control.request
// (RunOptions::controls refuses an experiment in which nothing reads it).
#pragma once

#include <string>

#include "experiment.hpp"

namespace hebbsim {

// `written` is `config` as loaded (its plugins' kinds); `device` keyboard, gamepad,
// spacenav or trace (then `trace` is the file); `joints`: the joints teacher.
void put_a_person_in(Node& config, const ExperimentSpec& written, const std::string& device,
                     const std::string& trace, bool joints = false);

}  // namespace hebbsim
