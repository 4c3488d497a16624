// The one signal policy of every command that writes outputs (run, teach, replay, sweep,
// report): SIGINT, SIGTERM and SIGHUP mean "interrupted". The first one sets a flag that
// the command checks where it can stop cleanly (a control tick, between runs, between
// figures); its outputs are marked interrupted, never complete, and the process exits
// 128 + N. A second one kills at once (its default action is back). Only a flag is set in
// the handler: nothing that could fail after memory corruption. Commands that write nothing
// whole (validate, describe, plugins, bench) keep the default action: they die, as asked.
#pragma once

#include <atomic>
#include <stdexcept>
#include <string>

namespace hebbsim {

void catch_interrupts();
bool interrupted();
int interrupt_signal();               // the signal that came, or 0
std::string signal_name(int signal);  // "SIGTERM"

// Thrown where a command stops for a signal; main exits 128 + signal() on it.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal)
      : std::runtime_error("interrupted by " + signal_name(signal)), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

void throw_if_interrupted();

}  // namespace hebbsim
