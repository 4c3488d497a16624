#include "cli/replay_session.hpp"

#include <algorithm>
#include <filesystem>
#include <hebbsim/files.hpp>
#include <hebbsim/signals.hpp>
#include <sstream>

#include "record/demos.hpp"
#include "teach/person.hpp"
#include "teach/session_trace.hpp"

namespace hebbsim::cli {

namespace {

// The recorded experiment with the command line's --set and --seed.
Node with_sets(const RecordedSession& recorded, const ExperimentArgs& args) {
  if (!args.load_weights.empty())
    throw ConfigError({"<command line: --load-weights>", 0, 0},
                      "a trace replays its session as it was, and the session's networks did "
                      "not start from " +
                          args.load_weights);
  Node config = recorded.experiment;
  for (const std::string& s : args.sets) apply_override(config, s);
  if (args.seed) config["seed"] = Node::scalar(*args.seed, {"<command line: --seed>", 0, 0});
  return config;
}

std::string shown(const Node* n) {
  if (!n || n->is_null()) return "nothing";
  if (n->is_scalar()) return "'" + n->text() + "'";
  return n->is_map() ? "a map" : "a list";
}

struct Difference {
  std::string path;
  Location at;
  std::string was, now;
};

// The first place where `now` differs from `was` (maps key by key), at `was`'s location.
std::optional<Difference> first_difference(const Node& was, const Node* now,
                                           const std::string& path) {
  const auto differs = [&] { return Difference{path, was.where(), shown(&was), shown(now)}; };
  if (!now || now->type() != was.type()) return differs();
  if (was.is_scalar() && was.text() != now->text()) return differs();
  if (was.is_sequence()) {
    if (was.items().size() != now->items().size()) return differs();
    for (size_t i = 0; i < was.items().size(); ++i)
      if (auto d = first_difference(was.items()[i], &now->items()[i],
                                    path + "[" + std::to_string(i) + "]"))
        return d;
  }
  if (was.is_map()) {
    const std::string prefix = path.empty() ? "" : path + ".";
    for (const auto& [key, value] : was.entries())
      if (auto d = first_difference(value, now->find(key), prefix + key)) return d;
    for (const auto& [key, value] : now->entries())
      if (!was.find(key)) return Difference{prefix + key, was.where(), "nothing", shown(&value)};
  }
  return std::nullopt;
}

// A replay runs the session as it was: what the command line adds may repeat the recording,
// not change it. The error is where the recorded experiment has what would change.
void check_unchanged(const std::string& trace, const RecordedSession& recorded, const Node& asked) {
  const auto d = first_difference(recorded.experiment, &asked, "");
  if (!d) return;
  throw ConfigError(d->at.line > 0 ? d->at : Location{trace, recorded.experiment_line, 1},
                    "the command line changes " + d->path +
                        " of the experiment this session ran (" + d->was +
                        " here, asked for: " + d->now +
                        "): a trace replays its session as it was, so drop the EXPERIMENT, "
                        "--set and --seed that differ; to play its input into another "
                        "experiment: hebbsim teach EXPERIMENT --device trace --trace " +
                        trace);
}

}  // namespace

void refuse_input_inside(const RunDir& dir, const std::string& input) {
  // The run replaces its directory when it completes: it must not hold what the run reads.
  const auto in = std::filesystem::weakly_canonical(input);
  const auto out = std::filesystem::weakly_canonical(dir.path());
  if (std::mismatch(out.begin(), out.end(), in.begin(), in.end()).first == out.end())
    throw ConfigError({"<command line: --out>", 0, 0},
                      input + " is inside the output directory " + dir.path() +
                          ", which the run replaces: give --out another one");
}

bool is_device_trace(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
}

int replay_session(const std::string& trace, const ExperimentArgs& args, const std::string& out,
                   bool quiet) {
  const std::optional<RecordedSession> recorded =
      read_session(read_file(trace, kMaxTraceBytes), trace);
  if (!recorded)
    throw ConfigError({trace, 1, 1},
                      "this trace does not say which session recorded it (its first line is not "
                      "'# hebbsim teach session...': written before teach put that there); "
                      "replay it with hebbsim teach EXPERIMENT --device trace --trace " +
                          trace + " and the session's --set and --seed");
  // What the command line asks for: EXPERIMENT with its --set and --seed, or the recorded
  // experiment with them.
  Node asked;
  if (!args.file.empty()) {
    const auto given = args.load();
    if (!given) return kExitBadInput;
    asked = given->config;
  } else {
    asked = with_sets(*recorded, args);
  }
  check_unchanged(trace, *recorded, asked);
  LoadOptions load;
  load.plugin_paths = args.plugin_paths;
  const ExperimentSpec written = experiment_spec(recorded->experiment, load);
  Node config = written.config;
  put_a_person_in(config, written, "trace", trace, recorded->joints);
  const ExperimentSpec spec = experiment_spec(std::move(config), load);

  RunDir dir(output_dir(out, spec));
  refuse_input_inside(dir, trace);
  StopWhereTheSessionEnded stop(recorded->ended);
  const std::unique_ptr<DemoRecorder> demos = record_demos(
      dir.place(dir.path() + "/demos.h5", "--record"), spec, demonstration_fingerprint(written));
  RunOptions options;
  options.progress = !quiet;
  options.controls = {signals::kRequest};
  options.observers = {demos.get(), &stop};
  options.stop = &stop.stop();
  const TeachSession session{recorded->yaml, recorded->joints, recorded->ended};
  run_and_print(
      spec, options, dir,
      {[&] { demos->finish(); }, [&] { put_session_above_trace(dir.writes_into(), session); }});
  return 0;
}

}  // namespace hebbsim::cli
