// What makes an experiment's demonstrations what they are, as a fingerprint a dataset
// carries (demos.h5: data attrs hebbsim_fingerprint, hebbsim_fingerprint_parts) and replay
// compares with the experiment it trains: the scene (its contents), the physics and rates,
// every plugin but the networks (tasks, teacher, sensors, actuators, arbiter) and the
// learning phases' protocol. Not in it: the networks (replay exists to train another), the
// phases that do not learn (replay runs them live), the learning phases' hypothesis flags
// (only networks read them), the experiment's name and seed.
#pragma once

#include <hebbsim/config.hpp>
#include <map>
#include <string>

#include "experiment.hpp"

namespace hebbsim {

struct Fingerprint {
  std::string hash;                          // of every part
  std::map<std::string, std::string> parts;  // "plugins.teacher" -> its hash
  std::string parts_json() const;            // {"part": "hash", ...}
  // The parts that differ from `other`'s ("plugins.teacher", "scene", ...; "a" only here).
  std::vector<std::string> differences(const Fingerprint& other) const;
};

// The experiment with only what shapes its demonstrations left (see above).
Node demonstration_config(const ExperimentSpec& e);
Fingerprint demonstration_fingerprint(const ExperimentSpec& e);

// "xxh3:" and the 64-bit XXH3 hash of `bytes`, in hex.
std::string hash_bytes(const std::string& bytes);

}  // namespace hebbsim
