// runner.hpp's run_in_directory (apart from run_dir.cpp, which the fuzzing harnesses build
// without the scheduler).
#include <hebbsim/files.hpp>
#include <memory>

#include "inspect/graph.hpp"
#include "run_dir.hpp"
#include "runner.hpp"

namespace hebbsim {

RunResult run_in_directory(const ExperimentSpec& spec, RunOptions options) {
  const std::string out = options.out_dir;
  // The output directory is taken once every check passed: a bad experiment leaves an
  // earlier run's outputs as they were.
  std::unique_ptr<RunDir> dir;
  options.prepare_output = [&] { dir = std::make_unique<RunDir>(out); };
  try {
    Session session(spec, options);
    write_file_atomically(out + "/config.resolved.yaml", spec.config.to_yaml());
    write_file_atomically(out + "/graph.dot", wiring_dot(spec, session));
    const RunResult result = session.run();
    dir->complete();
    return result;
  } catch (const std::exception& e) {
    if (dir) dir->fail(e.what());
    throw;
  }
}

}  // namespace hebbsim
