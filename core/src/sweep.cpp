#include "sweep.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "bench/bench.hpp"
#include "runner.hpp"
#include "stats.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace hebbsim {

namespace {

void check_keys(const Node& map, const std::vector<std::string>& allowed, const std::string& what) {
  if (!map.is_map()) throw ConfigError(map.where(), what + " must be a map");
  for (const auto& [key, v] : map.entries()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string msg = "unknown key '" + key + "' in " + what;
    std::string near = closest_match(key, allowed);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    throw ConfigError(map.key_where(key), msg);
  }
}

std::string run_dir(const std::string& out, const std::string& study, std::uint64_t seed) {
  return out + "/runs/" + study + "/seed" + std::to_string(seed);
}

bool run_done(const std::string& dir) { return fs::exists(dir + "/summary.json"); }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Successes and attempts of one phase of a finished run.
std::pair<int, int> phase_counts(const std::string& dir, const std::string& phase) {
  auto summary = nlohmann::json::parse(read_text(dir + "/summary.json"));
  for (const auto& p : summary["phases"])
    if (p["name"] == phase) return {p["successes"].get<int>(), p["attempts"].get<int>()};
  throw std::runtime_error(dir + "/summary.json has no phase '" + phase + "'");
}

struct Job {
  const StudySpec* study;
  std::uint64_t seed;
  std::string dir;
  enum State { Pending, Running, Done, Failed } state = Pending;
  pid_t pid = 0;
  double started = 0;
};

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  int rc = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
  return pid;
}

}  // namespace

SweepSpec load_sweep(const std::string& path) {
  Node root = load_experiment(path);
  check_keys(root, {"sweep", "description", "seeds", "first_seed", "studies", "report"},
             "the sweep");
  SweepSpec spec;
  spec.name = root.at("sweep").text();
  if (const Node* n = root.find("seeds")) spec.seeds = static_cast<int>(n->as_int());
  if (const Node* n = root.find("first_seed"))
    spec.first_seed = static_cast<std::uint64_t>(n->as_int());
  const Node& studies = root.at("studies");
  if (!studies.is_map())
    throw ConfigError(studies.where(), "studies must be a map of study name to {experiment: ...}");
  for (const auto& [name, s] : studies.entries()) {
    check_keys(s, {"experiment", "set", "weights_from", "weights_file", "conditions"},
               "study '" + name + "'");
    StudySpec st;
    st.name = name;
    st.experiment = resolve_path(s.at("experiment"));
    if (!fs::is_regular_file(st.experiment))
      throw ConfigError(s.at("experiment").where(), "no experiment file '" + st.experiment + "'");
    if (const Node* set = s.find("set"))
      for (const Node& i : set->items()) st.sets.push_back(i.text());
    if (const Node* w = s.find("weights_from")) {
      st.weights_from = w->text();
      bool earlier = std::any_of(spec.studies.begin(), spec.studies.end(),
                                 [&](const StudySpec& o) { return o.name == st.weights_from; });
      if (!earlier)
        throw ConfigError(w->where(), "weights_from '" + st.weights_from +
                                          "' must name a study listed before it");
      st.weights_file = s.at("weights_file").text();
    }
    const Node& conditions = s.at("conditions");
    if (!conditions.is_map())
      throw ConfigError(conditions.where(),
                        "conditions must be a map of condition name to {phase: ...}");
    for (const auto& [cname, c] : conditions.entries()) {
      check_keys(c, {"phase", "label", "paper", "paper_note"}, "condition '" + cname + "'");
      ConditionSpec cs;
      cs.name = cname;
      cs.phase = c.at("phase").text();
      if (const Node* l = c.find("label")) cs.label = l->text();
      if (const Node* p = c.find("paper")) cs.paper = p->as_double();
      if (const Node* p = c.find("paper_note")) cs.paper_note = p->text();
      st.conditions.push_back(cs);
    }
    spec.studies.push_back(st);
  }
  if (const Node* r = root.find("report")) {
    check_keys(*r, {"trajectories", "pixel_weights", "baseline"}, "report");
    auto study = [&](const Node& n) {
      const std::string name = n.text();
      if (std::none_of(spec.studies.begin(), spec.studies.end(),
                       [&](const StudySpec& s) { return s.name == name; }))
        throw ConfigError(n.where(),
                          "report names study '" + name + "', which the sweep does not have");
      return name;
    };
    if (const Node* t = r->find("trajectories")) {
      check_keys(*t, {"study", "phase"}, "report.trajectories");
      spec.trajectory_study = study(t->at("study"));
      spec.trajectory_phase = t->at("phase").text();
    }
    if (const Node* p = r->find("pixel_weights")) spec.pixel_weight_study = study(*p);
    if (const Node* b = r->find("baseline")) spec.baseline_study = study(*b);
  }
  return spec;
}

void write_sweep_tables(const SweepSpec& spec, const std::string& out, int seeds) {
  std::ostringstream csv, md;
  nlohmann::ordered_json summary{
      {"sweep", spec.name},
      {"seeds", seeds},
      {"first_seed", spec.first_seed},
      {"trajectories", {{"study", spec.trajectory_study}, {"phase", spec.trajectory_phase}}},
      {"pixel_weights", spec.pixel_weight_study},
      {"baseline", spec.baseline_study},
      {"conditions", nlohmann::ordered_json::array()}};
  csv << "study,condition,phase,seed,attempts,successes,success_rate\n";
  md << "| condition | what | k/n | success | Wilson 95 % | paper |\n|---|---|---|---|---|---|\n";
  for (const StudySpec& st : spec.studies) {
    for (const ConditionSpec& c : st.conditions) {
      int k = 0, n = 0, runs = 0;
      for (int i = 0; i < seeds; ++i) {
        const std::uint64_t seed = spec.first_seed + static_cast<std::uint64_t>(i);
        const std::string dir = run_dir(out, st.name, seed);
        if (!run_done(dir)) continue;
        auto [ks, ns] = phase_counts(dir, c.phase);
        csv << st.name << "," << c.name << "," << c.phase << "," << seed << "," << ns << "," << ks
            << "," << fmt::format("{:.4f}", ns ? double(ks) / ns : 0.0) << "\n";
        k += ks;
        n += ns;
        ++runs;
      }
      auto [lo, hi] = wilson_interval(k, n);
      summary["conditions"].push_back(
          {{"study", st.name},
           {"condition", c.name},
           {"phase", c.phase},
           {"label", c.label},
           {"successes", k},
           {"attempts", n},
           {"runs", runs},
           {"wilson95", {lo, hi}},
           {"paper", c.paper >= 0 ? nlohmann::ordered_json(c.paper) : nlohmann::ordered_json()},
           {"paper_note", c.paper_note}});
      std::string paper = c.paper >= 0 ? fmt::format("{:.1f} %", 100 * c.paper) : std::string("—");
      if (!c.paper_note.empty())
        paper = c.paper >= 0 ? paper + " (" + c.paper_note + ")" : c.paper_note;
      std::string kn = fmt::format("{}/{}", k, n);
      if (runs < seeds) kn += fmt::format(" ({} of {} seeds)", runs, seeds);
      md << "| " << c.name << " | " << c.label << " | " << kn << " | "
         << (n ? fmt::format("{:.1f} %", 100.0 * k / n) : std::string("—")) << " | "
         << (n ? fmt::format("{:.1f}–{:.1f} %", 100 * lo, 100 * hi) : std::string("—")) << " | "
         << paper << " |\n";
    }
  }
  md << "\nPooled over " << seeds << " seeds per study (" << spec.first_seed << " to "
     << spec.first_seed + static_cast<std::uint64_t>(seeds) - 1 << ").\n";
  write_file_atomically(out + "/results.csv", csv.str());
  write_file_atomically(out + "/table.md", md.str());
  write_file_atomically(out + "/sweep.json", summary.dump(2) + "\n");
}

int run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  const int seeds = options.seeds > 0 ? options.seeds : spec.seeds;
  const std::string& out = options.out_dir;
  fs::create_directories(out + "/runs");
  std::vector<Job> jobs;
  for (int i = 0; i < seeds; ++i)
    for (const StudySpec& st : spec.studies) {
      Job j{&st, spec.first_seed + static_cast<std::uint64_t>(i), ""};
      j.dir = run_dir(out, st.name, j.seed);
      if (run_done(j.dir)) j.state = Job::Done;
      jobs.push_back(j);
    }
  const size_t total = jobs.size();
  size_t finished =
      std::count_if(jobs.begin(), jobs.end(), [](const Job& j) { return j.state == Job::Done; });
  if (options.progress && finished)
    std::cerr << fmt::format("resuming: {} of {} runs already done\n", finished, total);

  auto find = [&](const std::string& study, std::uint64_t seed) -> Job* {
    for (Job& j : jobs)
      if (j.study->name == study && j.seed == seed) return &j;
    return nullptr;
  };
  int running = 0, failed = 0;
  const double t0 = seconds_now();
  double busy_s = 0;
  size_t timed = 0;
  while (true) {
    // Start what is ready.
    for (Job& j : jobs) {
      if (running >= options.jobs) break;
      if (j.state != Job::Pending) continue;
      std::string weights;
      if (!j.study->weights_from.empty()) {
        Job* dep = find(j.study->weights_from, j.seed);
        if (dep->state == Job::Failed) {
          j.state = Job::Failed;
          ++failed;
          ++finished;
          std::cerr << fmt::format("{} seed {}: skipped, {} failed\n", j.study->name, j.seed,
                                   dep->study->name);
          continue;
        }
        if (dep->state != Job::Done) continue;
        weights = dep->dir + "/" + j.study->weights_file;
      }
      fs::remove_all(j.dir);  // a half-finished run from a killed sweep starts over
      fs::create_directories(j.dir);
      std::vector<std::string> args = {options.hebbsim_exe,
                                       "run",
                                       j.study->experiment,
                                       "--quiet",
                                       "--seed",
                                       std::to_string(j.seed),
                                       "--out",
                                       j.dir};
      for (const auto& s : j.study->sets) args.insert(args.end(), {"--set", s});
      for (const auto& p : options.plugin_paths) args.insert(args.end(), {"--plugin-path", p});
      if (!weights.empty()) args.insert(args.end(), {"--load-weights", weights});
      j.pid = spawn(args, j.dir + "/log.txt");
      j.state = Job::Running;
      j.started = seconds_now();
      ++running;
    }
    if (running == 0) break;
    int status = 0;
    pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    for (Job& j : jobs) {
      if (j.state != Job::Running || j.pid != pid) continue;
      --running;
      ++finished;
      const double took = seconds_now() - j.started;
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && run_done(j.dir);
      j.state = ok ? Job::Done : Job::Failed;
      if (!ok) ++failed;
      busy_s += took;
      ++timed;
      std::string counts;
      if (ok)
        for (const ConditionSpec& c : j.study->conditions) {
          auto [k, n] = phase_counts(j.dir, c.phase);
          counts += fmt::format(" {} {}/{}", c.name, k, n);
        }
      if (options.progress) {
        const double elapsed = seconds_now() - t0;
        const double eta =
            timed ? busy_s / timed * static_cast<double>(total - finished) / options.jobs : 0;
        std::cerr << fmt::format(
            "[{}/{}] {} seed {} {} in {:.0f} s{}  (elapsed {:.0f} s, about {:.0f} s left)\n",
            finished, total, j.study->name, j.seed, ok ? "done" : "FAILED (see log.txt)", took,
            counts, elapsed, eta);
      }
    }
  }
  write_sweep_tables(spec, out, seeds);
  return failed;
}

}  // namespace hebbsim
