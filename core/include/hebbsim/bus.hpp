// The signal bus: plugins exchange named vectors of doubles. Each channel carries the
// metadata a network needs to encode it without knowing its source (range, neurons).
//
// Snapshot semantics: within one scheduler phase every plugin reads the values committed
// at the end of the previous phase; what it publishes becomes visible after the phase.
// So the order of plugins inside a phase never changes results.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace hebbsim {

struct Channel {
  std::string name;  // e.g. "shoulder_pitch", "red_small_3"
  double min = 0.0;  // the range the value is expected in (Table I / II)
  double max = 1.0;
  int neurons = 0;   // population size suggested for coding it (0: not meant to be coded)
  std::string unit;  // "deg", "deg/s", "px", ...
};

struct Signal {
  std::vector<Channel> channels;
  std::vector<double> values;  // one per channel
};

class Bus {
 public:
  // Declare a signal (its channels) and its first values. Visible after the next commit.
  void publish(const std::string& name, Signal signal);
  // Replace the values of an already published signal (same number of channels).
  void set(const std::string& name, const std::vector<double>& values);

  // The committed snapshot.
  bool has(const std::string& name) const;
  const Signal* find(const std::string& name) const;
  const Signal& get(const std::string& name) const;  // throws, listing the signals there are
  std::vector<std::string> names() const;

  // Make everything published since the last commit visible (end of a phase).
  void commit();
  void clear();

 private:
  std::map<std::string, Signal> current_;
  std::map<std::string, Signal> pending_;                     // published this phase
  std::map<std::string, std::vector<double>> pending_values_;  // set() on committed signals
};

// Signal names the core and the bundled plugins agree on.
namespace signals {
inline constexpr const char* kTeacherCommand = "teacher.command";  // deg/s, 6 joints
inline constexpr const char* kNetworkCommand = "network.command";  // deg/s, 6 joints
inline constexpr const char* kNetworkStop = "network.stop";        // 1 when it wants to stop
inline constexpr const char* kNetworkRmse = "network.rmse";        // RMSE vs teacher, deg/s
inline constexpr const char* kArmCommand = "arm.command";          // what the actuators execute
inline constexpr const char* kHypotheses = "task.hypotheses";      // 0/1 per target
}  // namespace signals

}  // namespace hebbsim
