// runner.hpp's run_in_directory (apart from run_dir.cpp, which the fuzzing harnesses build
// without the scheduler).
#include <hebbsim/files.hpp>

#include "inspect/graph.hpp"
#include "interrupt.hpp"
#include "run_dir.hpp"
#include "runner.hpp"

namespace hebbsim {

RunResult run_in_directory(const ExperimentSpec& spec, RunOptions options, RunDir& dir,
                           const std::vector<std::function<void()>>& finish) {
  options.out_dir = dir.writes_into();
  // The output directory is taken once every check passed: a bad experiment leaves an
  // earlier run's outputs as they were.
  options.prepare_output = [&] {
    throw_if_interrupted();
    dir.take();
  };
  try {
    Session session(spec, options);
    write_file_atomically(options.out_dir + "/config.resolved.yaml", spec.config.to_yaml());
    write_file_atomically(options.out_dir + "/graph.dot", wiring_dot(spec, session));
    const RunResult result = session.run();
    throw_if_interrupted();  // what a signal cut short is never complete
    for (const auto& f : finish) f();
    dir.complete();
    return result;
  } catch (const Interrupted& e) {
    dir.interrupt(signal_name(e.signal()));
    throw;
  } catch (const std::exception& e) {
    dir.fail(e.what());
    throw;
  }
}

}  // namespace hebbsim
