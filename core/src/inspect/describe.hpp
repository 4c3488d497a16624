// `hebbsim describe`: what a plugin author needs to know of an experiment once it is set
// up — its plugins (kind, phase, rate, library), the world's joints, objects and cameras,
// and every signal with its publisher, readers and channels (range, unit, neurons).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "runner.hpp"

namespace hebbsim {

nlohmann::ordered_json describe(const ExperimentSpec& spec, Session& session);
std::string describe_text(const nlohmann::ordered_json& description);

}  // namespace hebbsim
