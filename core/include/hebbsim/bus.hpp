// The signal bus: plugins exchange named vectors of doubles. Each channel carries the
// metadata a network needs to encode it without knowing its source (range, neurons).
//
// Snapshot semantics: within one scheduler phase every plugin reads the values committed
// at the end of the previous phase; what it publishes becomes visible after the phase.
// So the order of plugins inside a phase never changes results.
//
// Declared access: a plugin's Bus is a handle on the experiment's signals that lets it
// publish and read only the signals it declared (Context::publishes / Context::reads).
#pragma once

#include <hebbsim/export.hpp>
#include <memory>
#include <set>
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

// What one client of the bus may do: the signals it publishes and reads.
struct BusPorts {
  std::string client;  // e.g. "plugin instance 'network'"
  std::set<std::string> publishes, reads;
};

class HEBBSIM_API Bus {
 public:
  // A bus of its own on which anything may be published and read (tools, tests).
  Bus();

  // Declare a signal (its channels) and its first values. Visible after the next commit.
  void publish(const std::string& name, Signal signal);
  // Replace the values of an already published signal (same number of channels).
  void set(const std::string& name, const std::vector<double>& values);

  // The committed snapshot.
  bool has(const std::string& name) const;
  const Signal* find(const std::string& name) const;
  const Signal& get(const std::string& name) const;  // throws, listing the signals there are
  std::vector<std::string> names() const;            // every committed signal

  // ---- The host's side ----
  // A handle on the same signals for one client: publishing or reading a signal outside
  // `ports` throws std::logic_error naming the client. `ports` must outlive the handle.
  // Only the host's (unrestricted) bus makes clients, and every client is restricted.
  Bus client(const BusPorts* ports) const;
  // Make everything published since the last commit visible (end of a phase). Only an
  // unrestricted bus commits: the host decides when a phase ends.
  void commit();

 private:
  struct Store;
  Bus(std::shared_ptr<Store> store, const BusPorts* ports);
  void check(const std::string& name, bool write) const;
  std::shared_ptr<Store> store_;
  const BusPorts* ports_ = nullptr;  // null: unrestricted
};

}  // namespace hebbsim
