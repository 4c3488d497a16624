// The delay queue: the last `capacity` samples of something (here: the sparse or dense
// code of every sensor at one step), so a network can read its input from `lag` steps ago.
// Before `lag` steps have been pushed since the last reset, the oldest sample there is
// (the attempt's first one) stands in for the missing past.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace hebbsim::networks {

template <class T>
class DelayQueue {
 public:
  explicit DelayQueue(std::size_t max_lag = 0) : slots_(max_lag + 1) {}

  std::size_t max_lag() const { return slots_.size() - 1; }
  std::size_t size() const { return count_ < slots_.size() ? count_ : slots_.size(); }
  void reset() { count_ = 0; }

  // The slot the next sample goes in; it is part of the queue once push() returns. The
  // slot keeps the storage of the sample it replaces, so steady state allocates nothing.
  T& next_slot() { return slots_[count_ % slots_.size()]; }
  void push() { ++count_; }

  // The sample pushed `lag` pushes before the newest (lag 0 = newest).
  const T& at(std::size_t lag) const {
    if (count_ == 0) throw std::logic_error("DelayQueue::at on an empty queue");
    if (lag > max_lag()) throw std::out_of_range("DelayQueue::at: lag beyond the queue");
    const std::size_t back = lag < count_ ? lag : count_ - 1;  // before that: the first sample
    return slots_[(count_ - 1 - back) % slots_.size()];
  }

 private:
  std::vector<T> slots_;
  std::size_t count_ = 0;  // pushes since the last reset
};

}  // namespace hebbsim::networks
