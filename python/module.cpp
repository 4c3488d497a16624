// hebbsim._hebbsim: the runtime as Python sees it (python/hebbsim/__init__.py builds the API
// on it). A Simulation is a Session of the experiment with its networks replaced by the
// host's policy (external_policy.hpp), stepped control tick by control tick; run() is
// `hebbsim run`. Errors keep the CLI's messages: ConfigError (FILE:LINE:COL: error: ...) and
// PluginError are ValueErrors, a failed run a RuntimeError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "external_policy.hpp"
#include "record/demos.hpp"
#include "record/world_state.hpp"
#include "run_dir.hpp"
#include "runner.hpp"

namespace py = pybind11;

namespace hebbsim {
namespace {

ExperimentSpec load(const std::string& experiment, std::optional<std::uint64_t> seed,
                    const std::vector<std::string>& sets,
                    const std::vector<std::string>& plugin_paths) {
  LoadOptions options;
  options.overrides = sets;
  options.plugin_paths = plugin_paths;
  options.seed = seed;
  return load_experiment_spec(experiment, options);
}

py::dict phase_dict(const PhaseSpec& p) {
  py::dict d;
  d["name"] = p.name;
  d["attempts"] = p.attempts;
  d["learn"] = p.learn;
  d["takeover_s"] = p.takeover_s < 0 ? py::object(py::none()) : py::float_(p.takeover_s);
  d["hypothesis"] = p.hypothesis;
  d["time_limit_s"] = p.time_limit_s;
  d["tasks"] = p.tasks;
  return d;
}

py::dict channel_dict(const Channel& c) {
  py::dict d;
  d["name"] = c.name;
  d["min"] = c.min;
  d["max"] = c.max;
  d["neurons"] = c.neurons;
  d["unit"] = c.unit;
  return d;
}

class Simulation {
 public:
  Simulation(const std::string& experiment, std::optional<std::uint64_t> seed,
             const std::vector<std::string>& sets, const std::vector<std::string>& plugin_paths,
             const std::string& out_dir)
      : command_(std::make_shared<ExternalCommand>()) {
    const ExperimentSpec whole = load(experiment, seed, sets, plugin_paths);
    RunOptions options;
    options.out_dir = out_dir;
    options.progress = false;
    {  // checked whole first, as `hebbsim validate` does: the networks' wiring too
      RunOptions check = options;
      check.blank_images = true;
      Session(whole, check);
    }
    spec_ = with_external_policy(whole, command_);
    session_ = std::make_unique<Session>(spec_, options);
  }

  void begin_attempt(int phase, int index, std::optional<double> takeover_s) {
    session_->begin_attempt(phase, index, takeover_s);
  }
  bool advance(const std::vector<double>& command) {
    command_->command = command;
    return session_->advance();
  }

  bool ending() const { return session_->attempt_ending(); }
  py::dict signals() const {
    py::dict d;
    const Bus& bus = session_->bus();
    for (const std::string& name : bus.names()) {
      const std::vector<double>& v = bus.get(name).values;
      d[py::str(name)] = py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
    }
    return d;
  }
  py::dict channels() const {
    py::dict d;
    const Bus& bus = session_->bus();
    for (const std::string& name : bus.names()) {
      py::list l;
      for (const Channel& c : bus.get(name).channels) l.append(channel_dict(c));
      d[py::str(name)] = l;
    }
    return d;
  }
  py::dict attempt() const {
    const AttemptInfo& a = session_->attempt();
    py::dict d;
    d["phase"] = a.phase;
    d["phase_index"] = a.phase_index;
    d["index"] = a.index;
    d["number"] = a.number;
    d["time_s"] = a.time_s;
    d["takeover_s"] = a.takeover_s < 0 ? py::object(py::none()) : py::float_(a.takeover_s);
    return d;
  }
  py::dict attempt_end() const {
    const AttemptEnd e = session_->attempt_end();
    py::dict d;
    d["success"] = e.success;
    d["reason"] = e.reason;
    d["duration_s"] = e.duration_s;
    d["robot_from_s"] = e.robot_from_s;
    d["stopped_at_s"] = e.stopped_at_s;
    py::dict columns;
    for (const auto& [k, v] : e.annotations) columns[py::str(k)] = v;
    d["annotations"] = columns;
    return d;
  }
  py::array_t<double> state() const {
    const std::vector<double> s = run_state(session_->attempt(), world());
    return py::array_t<double>(static_cast<py::ssize_t>(s.size()), s.data());
  }
  std::vector<std::string> state_names() const { return hebbsim::state_names(world()); }
  std::vector<std::string> cameras() const {
    std::vector<std::string> names;
    for (const CameraSpec& c : world().cameras()) names.push_back(c.name);
    return names;
  }
  py::array_t<std::uint8_t> render(const std::string& camera) const {
    const Image& image = world().render(camera);
    py::array_t<std::uint8_t> out({image.height, image.width, 3});
    std::copy(image.rgb.begin(), image.rgb.end(), out.mutable_data());
    return out;
  }
  py::list phases() const {
    py::list l;
    for (const PhaseSpec& p : spec_.phases) l.append(phase_dict(p));
    return l;
  }
  const ExperimentSpec& spec() const { return spec_; }

 private:
  const SimWorld& world() const {
    if (!session_->world()) throw std::invalid_argument("the experiment has no scene");
    return *session_->world();
  }
  std::shared_ptr<ExternalCommand> command_;
  ExperimentSpec spec_;  // the session refers to it
  std::unique_ptr<Session> session_;
};

// `hebbsim run [--record FILE [--record-learning]]`.
void run(const std::string& experiment, std::optional<std::uint64_t> seed,
         const std::vector<std::string>& sets, const std::vector<std::string>& plugin_paths,
         const std::string& out, bool progress, const std::string& record, bool record_learning) {
  const ExperimentSpec spec = load(experiment, seed, sets, plugin_paths);
  RunDir dir(out);  // every path checked before anything is written
  RunOptions options;
  options.progress = progress;
  std::unique_ptr<DemoRecorder> demos;
  if (!record.empty()) {
    demos = record_demos(dir.place(record, "record"), spec, demonstration_fingerprint(spec),
                         record_learning);
    options.observers.push_back(demos.get());
  }
  py::gil_scoped_release release;
  run_in_directory(spec, options, dir, {[&] {
                     if (demos) demos->finish();
                   }});
}

}  // namespace
}  // namespace hebbsim

PYBIND11_MODULE(_hebbsim, m) {
  using namespace hebbsim;
  m.doc() = "hebbsim's runtime (the API is the hebbsim package)";
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<PluginError>(m, "PluginError", PyExc_ValueError);
  m.def("run", &run, py::arg("experiment"), py::arg("seed"), py::arg("set"), py::arg("plugin_path"),
        py::arg("out"), py::arg("progress"), py::arg("record"), py::arg("record_learning"));
  m.def("experiment_name", [](const std::string& experiment, const std::vector<std::string>& sets) {
    return load(experiment, std::nullopt, sets, {}).name;
  });
  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const std::string&, std::optional<std::uint64_t>,
                    const std::vector<std::string>&, const std::vector<std::string>&,
                    const std::string&>(),
           py::arg("experiment"), py::arg("seed"), py::arg("set"), py::arg("plugin_path"),
           py::arg("out_dir"))
      .def("begin_attempt", &Simulation::begin_attempt, py::arg("phase"), py::arg("index"),
           py::arg("takeover_s") = py::none())
      .def("advance", &Simulation::advance, py::arg("command"),
           py::call_guard<py::gil_scoped_release>())
      .def("ending", &Simulation::ending)
      .def("signals", &Simulation::signals)
      .def("channels", &Simulation::channels)
      .def("attempt", &Simulation::attempt)
      .def("attempt_end", &Simulation::attempt_end)
      .def("state", &Simulation::state)
      .def("state_names", &Simulation::state_names)
      .def("cameras", &Simulation::cameras)
      .def("render", &Simulation::render, py::arg("camera"))
      .def("phases", &Simulation::phases)
      .def_property_readonly("name", [](const Simulation& s) { return s.spec().name; })
      .def_property_readonly("seed", [](const Simulation& s) { return s.spec().seed; })
      .def_property_readonly("control_hz", [](const Simulation& s) { return s.spec().control_hz; })
      .def_property_readonly("config",
                             [](const Simulation& s) { return s.spec().config.to_yaml(); });
}
