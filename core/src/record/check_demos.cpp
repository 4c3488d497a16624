// Whether a dataset (record/demos.hpp) is one an experiment can learn from.
#include <fmt/format.h>

#include <cmath>

#include "record/demos.hpp"

namespace hebbsim {

void check_demos_for(const DemoFile& demos, const ExperimentSpec& spec, bool any_experiment) {
  const Location at{demos.path, 0, 0};
  if (!any_experiment) {
    const Fingerprint ours = demonstration_fingerprint(spec);
    if (!demos.fingerprint)
      throw ConfigError(at,
                        "carries no hebbsim_fingerprint (written by another tool?): which "
                        "experiment made it is unknown; --any-experiment learns from it anyway");
    if (demos.fingerprint->hash != ours.hash) {
      std::string parts;
      for (const std::string& p : demos.fingerprint->differences(ours))
        parts += (parts.empty() ? "" : ", ") + p;
      throw ConfigError(
          at, "was recorded by another experiment than " + spec.name + ": they differ in " + parts +
                  " (what shapes demonstrations; --any-experiment learns from it anyway)");
    }
  }
  int number = 0;
  for (const PhaseSpec& phase : spec.phases) {
    const std::vector<ReplayDemo>* held = phase.learn ? demos.demos(phase.name) : nullptr;
    if (phase.learn && !held) {
      std::string phases;
      for (const auto& [name, list] : demos.by_phase)
        phases += fmt::format("{}{} ({})", phases.empty() ? "" : ", ", name, list.size());
      throw ConfigError(phase.where,
                        fmt::format("the dataset {} holds no demonstrations of phase "
                                    "'{}', which learns (it holds {})",
                                    demos.path, phase.name, phases.empty() ? "none" : phases));
    }
    if (held && static_cast<int>(held->size()) != phase.attempts)
      throw ConfigError(phase.where,
                        fmt::format("the demonstrations hold {} attempts of phase "
                                    "'{}', the phase has {} (set phases.{}.attempts)",
                                    held->size(), phase.name, phase.attempts, phase.name));
    for (int i = 0; held && i < phase.attempts; ++i) {
      const ReplayDemo& d = (*held)[static_cast<size_t>(i)];
      if (d.number != number + i)
        throw ConfigError(phase.where, fmt::format("demonstration {} of phase '{}' was attempt {} "
                                                   "of its run, here it is attempt {}",
                                                   i, phase.name, d.number, number + i));
      for (size_t k = 0; k < d.times.size(); ++k) {
        const double ticks = d.times[k] * spec.control_hz;
        if (std::abs(ticks - std::round(ticks)) > 1e-6 || d.times[k] > phase.time_limit_s + 1e-9)
          throw ConfigError(
              at, fmt::format("phase '{}', demonstration {}: sample {} at {} s is not "
                              "a control tick of {} Hz within the time limit ({} s)",
                              phase.name, i, k, d.times[k], spec.control_hz, phase.time_limit_s));
      }
    }
    number += phase.attempts;
  }
}

}  // namespace hebbsim
