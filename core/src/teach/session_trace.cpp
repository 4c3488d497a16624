#include "teach/session_trace.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <hebbsim/files.hpp>
#include <sstream>

namespace hebbsim {

namespace {

const std::string kTitle = "# hebbsim teach session: replay it with `hebbsim replay THIS_FILE`";

long long microseconds(double t) { return std::llround(t * 1e6); }

// "attempt 3 at 2.35 s" or "after attempt 3".
SessionEnd parse_end(const std::string& text, const Location& at) {
  SessionEnd end;
  char unit = 0;
  int used = 0;
  double t = 0;
  if (std::sscanf(text.c_str(), "after attempt %d%n", &end.attempt, &used) == 1 &&
      used == static_cast<int>(text.size()) && end.attempt >= 0)
    return end;
  used = 0;
  if (std::sscanf(text.c_str(), "attempt %d at %lf %c%n", &end.attempt, &t, &unit, &used) == 3 &&
      unit == 's' && used == static_cast<int>(text.size()) && end.attempt >= 0 &&
      std::isfinite(t) && t >= 0) {
    end.t = t;
    return end;
  }
  throw ConfigError(
      at, "'ended:' must read 'attempt N at T s' or 'after attempt N', not '" + text + "'");
}

}  // namespace

std::string session_header(const TeachSession& session) {
  std::string out = kTitle + "\n";
  out += fmt::format("# joints: {}\n", session.joints ? "true" : "false");
  if (const auto& e = session.ended)
    out += e->t ? fmt::format("# ended: attempt {} at {:.17g} s\n", e->attempt, *e->t)
                : fmt::format("# ended: after attempt {}\n", e->attempt);
  out += "# experiment:\n";
  std::istringstream yaml(session.experiment);
  for (std::string line; std::getline(yaml, line);)
    out += line.empty() ? "#\n" : "#   " + line + "\n";
  return out;
}

void put_session_above_trace(const std::string& dir, const TeachSession& session) {
  const std::string trace = dir + "/device_trace.csv";
  if (std::filesystem::exists(trace))
    write_file_atomically(trace, session_header(session) + read_file(trace, kMaxTraceBytes));
}

std::optional<RecordedSession> read_session(const std::string& text, const std::string& path) {
  if (text.empty() || text[0] != '#') return std::nullopt;  // the rows alone
  RecordedSession session;
  bool joints = false, experiment = false;
  // The experiment's YAML, line for line and column for column where the trace has it:
  // its lines with the '#' a space, every other line empty.
  std::string yaml;
  std::istringstream lines(text);
  int n = 0;
  for (std::string line; std::getline(lines, line) && !line.empty() && line[0] == '#';) {
    const Location at{path, ++n, 1};
    if (n == 1 && line != kTitle)
      throw ConfigError(
          at,
          "a device trace's comment lines are a session's header, which begins '" + kTitle + "'");
    if (experiment) {
      yaml += " " + line.substr(1) + "\n";
      session.yaml += line.size() > 4 ? line.substr(4) + "\n" : "\n";
      if (!session.experiment_line) session.experiment_line = n;
      continue;
    }
    yaml += "\n";
    if (n == 1) continue;
    if (line == "# joints: true" || line == "# joints: false") {
      session.joints = line == "# joints: true";
      joints = true;
    } else if (line.rfind("# ended: ", 0) == 0) {
      session.ended = parse_end(line.substr(9), {path, n, 10});
    } else if (line == "# experiment:") {
      experiment = true;
    } else {
      throw ConfigError(at,
                        "expected '# joints:', '# ended:' or '# experiment:' in the header of "
                        "a teach session, not '" +
                            line + "'");
    }
  }
  if (!joints || !experiment)
    throw ConfigError({path, n + 1, 1},
                      std::string("the header of a teach session ends before its '") +
                          (joints ? "# experiment:" : "# joints:") + "' line");
  session.experiment = parse_yaml_string(yaml, path);
  if (!session.experiment.is_map())
    throw ConfigError({path, n + 1, 1}, "the header of a teach session holds no experiment");
  return session;
}

void SessionEndWatch::on_control_tick(const TickView& view) {
  if (!ended_ && stop_.load()) ended_ = SessionEnd{view.attempt.number, view.attempt.time_s};
}

void SessionEndWatch::on_attempt_end(const AttemptResult& result, SimWorld*) {
  if (!ended_ && stop_.load()) ended_ = SessionEnd{result.attempt.number, std::nullopt};
}

void StopWhereTheSessionEnded::on_control_tick(const TickView& view) {
  if (at_ && at_->t && view.attempt.number == at_->attempt &&
      microseconds(view.attempt.time_s) == microseconds(*at_->t))
    stop_ = true;
}

void StopWhereTheSessionEnded::on_attempt_end(const AttemptResult& result, SimWorld*) {
  if (at_ && !at_->t && result.attempt.number == at_->attempt) stop_ = true;
}

}  // namespace hebbsim
