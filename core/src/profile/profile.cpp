#include "profile/profile.hpp"

#include <ctime>

namespace hebbsim {
namespace {

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int Profile::part(const std::string& name) {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  names_.push_back(name);
  seconds_.push_back(0);
  return static_cast<int>(names_.size()) - 1;
}

void Profile::charge() {
  const double now = cpu_now();
  if (!stack_.empty()) seconds_[stack_.back()] += now - last_;
  last_ = now;
}

void Profile::enter(int part) {
  charge();
  stack_.push_back(part);
}

void Profile::leave() {
  charge();
  stack_.pop_back();
}

std::vector<std::pair<std::string, double>> Profile::seconds() const {
  std::vector<std::pair<std::string, double>> out;
  for (size_t i = 0; i < names_.size(); ++i) out.emplace_back(names_[i], seconds_[i]);
  return out;
}

}  // namespace hebbsim
