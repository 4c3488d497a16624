// What a device trace (device_trace.csv) says about the session that recorded it. The
// device plugin writes the input, row by row (plugins/sensors/device/trace_format.hpp);
// when a `hebbsim teach` session ends, teach puts above the rows, in comment lines, what
// `hebbsim replay TRACE` needs to run that session again and nothing else:
//
//   # hebbsim teach session: replay it with `hebbsim replay THIS_FILE`
//   # joints: false                      (teach --joints)
//   # ended: attempt 3 at 2.35 s         (Esc, or the window closed; "after attempt 3" in
//   #                                     the pause that shows an outcome; absent otherwise)
//   # experiment:                        (the experiment as written, --set and --seed applied,
//   #   experiment: condition1            every path absolute: the YAML of the lines below,
//   #   ...                               each without its leading '#')
//   attempt,t,vx,vy,vz,wx,wy,wz,buttons
#pragma once

#include <atomic>
#include <hebbsim/config.hpp>
#include <optional>
#include <string>

#include "runner.hpp"

namespace hebbsim {

// Where the person ended the session: the control tick (attempt, t) in which the stop was
// asked for, or the pause after an attempt (no t).
struct SessionEnd {
  int attempt = 0;
  std::optional<double> t;
};

struct TeachSession {
  std::string experiment;  // YAML
  bool joints = false;
  std::optional<SessionEnd> ended;
};

// A trace is at most this long (the device plugin's limit).
inline constexpr std::size_t kMaxTraceBytes = std::size_t(256) << 20;

// The comment lines above a trace's rows.
std::string session_header(const TeachSession& session);
// Puts them above the rows of DIR/device_trace.csv, when the device wrote one.
void put_session_above_trace(const std::string& dir, const TeachSession& session);

// What a trace says about its session, with the experiment parsed (its locations are the
// trace's lines and columns). Nothing for a trace without the header (written before it
// was; the rows alone). Throws ConfigError at TRACE:LINE:COL on a header it cannot read.
struct RecordedSession {
  Node experiment;
  std::string yaml;         // as the header has it (session_header's TeachSession::experiment)
  int experiment_line = 0;  // the trace's line of its first line
  bool joints = false;
  std::optional<SessionEnd> ended;
};
std::optional<RecordedSession> read_session(const std::string& text, const std::string& path);

// Notes where the person ended the session: the first callback in which `stop` (the
// window's quit) is set. Put after the window among the observers.
class SessionEndWatch : public RunObserver {
 public:
  explicit SessionEndWatch(const std::atomic<bool>& stop) : stop_(stop) {}
  void on_control_tick(const TickView& view) override;
  void on_attempt_end(const AttemptResult& result, SimWorld*) override;
  const std::optional<SessionEnd>& ended() const { return ended_; }

 private:
  const std::atomic<bool>& stop_;
  std::optional<SessionEnd> ended_;
};

// Asks for the stop where the session was ended, in the same callback: the run ends as the
// person's did.
class StopWhereTheSessionEnded : public RunObserver {
 public:
  explicit StopWhereTheSessionEnded(std::optional<SessionEnd> at) : at_(at) {}
  void on_control_tick(const TickView& view) override;
  void on_attempt_end(const AttemptResult& result, SimWorld*) override;
  const std::atomic<bool>& stop() const { return stop_; }

 private:
  std::optional<SessionEnd> at_;
  std::atomic<bool> stop_{false};
};

}  // namespace hebbsim
