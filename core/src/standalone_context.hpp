// A Context that a test or a benchmark drives by hand: own bus, optional world, a seeded
// stream, an attempt it can edit. The scheduler has its own Context; this one is for
// exercising one plugin alone.
#pragma once

#include <hebbsim/plugin.hpp>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hebbsim {

class StandaloneContext : public Context {
 public:
  explicit StandaloneContext(std::string output_dir = ".", World* world = nullptr,
                             std::uint64_t seed = 1, double rate_hz = 20.0)
      : world_(world), rng_(seed), output_dir_(std::move(output_dir)), rate_hz_(rate_hz) {}

  Bus& bus() override { return bus_; }
  bool has_world() const override { return world_ != nullptr; }
  World& world() override {
    if (!world_) throw std::runtime_error("this context has no world");
    return *world_;
  }
  std::mt19937_64& rng() override { return rng_; }
  const AttemptInfo& attempt() const override { return attempt_; }
  const std::string& instance() const override { return instance_; }
  double rate_hz() const override { return rate_hz_; }
  const std::string& output_dir() const override { return output_dir_; }
  void end_attempt(bool success, const std::string& reason) override {
    ended = true;
    success_ = success;
    reason_ = reason;
  }
  void annotate(const std::string& column, const std::string& value) override {
    annotations.emplace_back(column, value);
  }
  void log(const std::string& message) override {
    if (verbose) std::cerr << instance_ << ": " << message << "\n";
  }

  AttemptInfo& mutable_attempt() { return attempt_; }
  void set_instance(std::string name) { instance_ = std::move(name); }

  bool ended = false;
  bool success_ = false;
  std::string reason_;
  std::vector<std::pair<std::string, std::string>> annotations;
  bool verbose = false;

 private:
  Bus bus_;
  World* world_;
  std::mt19937_64 rng_;
  AttemptInfo attempt_;
  std::string instance_ = "plugin";
  std::string output_dir_;
  double rate_hz_;
};

}  // namespace hebbsim
