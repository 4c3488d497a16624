#include <cstdio>
#include <filesystem>
#include <hebbsim/signals.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/bench.hpp"
#include "external_policy.hpp"
#include "runner.hpp"

namespace hebbsim {

namespace {

// Condition 1's test phase, the teacher's command given back as the robot's at every control
// tick from the takeover (4 s) on: what hebbsim.Env does, without the networks.
// Attempt 0 warms up (the renderer's module and context, first frames), untimed, on both
// sides; attempts 1 to kAttempts are timed.
const std::vector<std::string> kSets = {"phases.train.attempts=0", "phases.test.attempts=9"};
constexpr int kAttempts = 9;

// Control steps and thread CPU seconds of the C++ loop over the attempts.
std::pair<long, double> cpp_loop(const std::string& experiment) {
  auto command = std::make_shared<ExternalCommand>();
  LoadOptions load;
  load.overrides = kSets;
  const ExperimentSpec spec = with_external_policy(load_experiment_spec(experiment, load), command);
  const std::string out =
      (std::filesystem::temp_directory_path() / "hebbsim_bench_python").string();
  std::filesystem::create_directories(out);
  RunOptions options;
  options.out_dir = out;
  options.progress = false;
  Session session(spec, options);
  long steps = 0;
  double cpu0 = 0;
  for (int i = 0; i < kAttempts; ++i) {
    if (i == 1) steps = 0, cpu0 = thread_cpu_seconds();
    session.begin_attempt(1, i);
    command->command.clear();
    while (session.advance()) {
      ++steps;
      command->command = session.bus().get(signals::kTeacherCommand).values;
    }
  }
  return {steps, thread_cpu_seconds() - cpu0};
}

// The same through hebbsim.Env in a python3 child (python -m hebbsim.bench).
nlohmann::json python_loop(const std::string& experiment) {
  const std::filesystem::path build_tree =
      std::filesystem::path(HEBBSIM_BUILD_LIB_DIR).parent_path() / "python";
  std::string cmd;
  if (std::filesystem::exists(build_tree / "hebbsim"))
    cmd = "PYTHONPATH=" + build_tree.string() + " ";
  cmd += (std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3");
  cmd += " -m hebbsim.bench '" + experiment + "' " + std::to_string(kAttempts);
  for (const std::string& s : kSets) cmd += " --set " + s;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((cmd + " 2>&1").c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot start " + cmd);
  std::string text;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe.get())) text.append(buf, n);
  const int status = pclose(pipe.release());
  if (status != 0) throw std::runtime_error("the Python step (" + cmd + ") failed:\n" + text);
  return nlohmann::json::parse(text.substr(text.rfind('{')));
}

}  // namespace

// Control steps per second (one core) of hebbsim.Env.step at the paper's control rate and of
// the same loop in C++, and the share the Python binding adds.
Figures bench_python() {
  const std::string experiment = data_file("configs/condition1.yaml");
  const auto [steps, cpu] = cpp_loop(experiment);
  const nlohmann::json py = python_loop(experiment);
  if (py.at("steps").get<long>() != steps)
    throw std::runtime_error("the Python loop ran " + py.at("steps").dump() + " steps, C++ " +
                             std::to_string(steps));
  const double py_cpu = py.at("cpu_s").get<double>();
  return {{"python_env_steps_per_s", steps / py_cpu},
          {"python_cpp_loop_steps_per_s", steps / cpu},
          {"python_overhead", py_cpu / cpu - 1},
          {"python_env_steps", static_cast<double>(steps)}};
}

}  // namespace hebbsim
