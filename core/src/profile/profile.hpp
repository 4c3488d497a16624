// Where a run's CPU time goes: this thread's CPU time per named part (physics, world
// queries, render, each plugin instance, bus, logging, video, scheduler), for the breakdown
// of `hebbsim bench closed-loop`. Parts nest, and each second is charged to the innermost
// part only, so the parts add up to the whole.
#pragma once

#include <hebbsim/scheduler.hpp>
#include <string>
#include <utility>
#include <vector>

namespace hebbsim {

class Profile : public Scheduler::Meter {
 public:
  // The index of a part, added on first use.
  int part(const std::string& name);
  void enter(int part) override;
  void leave() override;
  // Every part with its CPU seconds, in order of first use.
  std::vector<std::pair<std::string, double>> seconds() const;

 private:
  void charge();  // the time since the last change to the innermost part

  std::vector<std::string> names_;
  std::vector<double> seconds_;
  std::vector<int> stack_;
  double last_ = 0;
};

// A part for the scope's duration; does nothing without a profile.
class ProfileScope {
 public:
  ProfileScope(Profile* profile, int part) : profile_(profile) {
    if (profile_) profile_->enter(part);
  }
  ~ProfileScope() {
    if (profile_) profile_->leave();
  }
  ProfileScope(const ProfileScope&) = delete;
  ProfileScope& operator=(const ProfileScope&) = delete;

 private:
  Profile* profile_;
};

}  // namespace hebbsim
